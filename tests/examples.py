"""Fixed inputs shared by several test modules."""

#: A valid AF3 plan (the bundled af3 problem), in the POPF/OPTIC/LPG format.
AF3_PLAN = """\
0.000: (maintain_machine m1) [1.000]
1.010: (go_to_machine m1 m2) [1.000]
2.020: (maintain_machine m2) [1.000]
3.030: (go_to_machine m2 m3) [1.000]
4.040: (maintain_machine m3) [1.000]
"""
