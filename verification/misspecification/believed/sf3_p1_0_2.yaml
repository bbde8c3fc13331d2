# believed model of sf3/p1, σ = 0, draw 2, seed 0
facts:
  (machine_is_maintained m1): {appear: 0.01, disappear: 0.01}
  (machine_is_maintained m2): {appear: 0.02, disappear: 0.02}
  (machine_is_maintained m3): {appear: 0.03, disappear: 0.03}
  (machine_is_working m1): {disappear: 0.02}
  (machine_is_working m2): {disappear: 0.06}
  (machine_is_working m3): {disappear: 0.08}
actions:
  (go_maintain_machine m1):
    success: 0.75
    effects: {(machine_is_maintained m1): 0.85}
  (go_maintain_machine m2):
    success: 0.75
    effects: {(machine_is_maintained m2): 0.85}
  (go_maintain_machine m3):
    success: 0.75
    effects: {(machine_is_maintained m3): 0.85}
