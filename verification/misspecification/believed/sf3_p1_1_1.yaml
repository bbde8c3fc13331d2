# believed model of sf3/p1, σ = 1, draw 1, seed 0
facts:
  (machine_is_maintained m1): {appear: 0.025989638510755357, disappear: 0.0035899723666157133}
  (machine_is_maintained m2): {appear: 0.12802880661874433, disappear: 0.10012144415917729}
  (machine_is_maintained m3): {appear: 0.018192954519212077, disappear: 0.0688580253853295}
  (machine_is_working m1): {appear: 0.0, disappear: 0.022225017343234853}
  (machine_is_working m2): {appear: 0.0, disappear: 0.017518666331121254}
  (machine_is_working m3): {appear: 0.0, disappear: 0.09535796181572538}
actions:
  (go_maintain_machine m1):
    success: 0.8622488529324883
    effects: {(machine_is_maintained m1): 0.8098988139764167}
  (go_maintain_machine m2):
    success: 0.9114406142067657
    effects: {(machine_is_maintained m2): 0.8102265688999597}
  (go_maintain_machine m3):
    success: 0.8902045717727197
    effects: {(machine_is_maintained m3): 0.9492880176011652}
