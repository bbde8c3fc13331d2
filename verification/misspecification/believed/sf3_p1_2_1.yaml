# believed model of sf3/p1, σ = 2, draw 1, seed 0
facts:
  (machine_is_maintained m1): {appear: 0.009882353875287865, disappear: 0.002912334553441851}
  (machine_is_maintained m2): {appear: 0.031420080468019446, disappear: 0.023129468329361965}
  (machine_is_maintained m3): {appear: 0.00789078944348615, disappear: 0.006780169270512937}
  (machine_is_working m1): {appear: 0.0, disappear: 0.022109943142581207}
  (machine_is_working m2): {appear: 0.0, disappear: 0.009059787695448636}
  (machine_is_working m3): {appear: 0.0, disappear: 0.016832439397534246}
actions:
  (go_maintain_machine m1):
    success: 0.870569012221741
    effects: {(machine_is_maintained m1): 0.9498176561747236}
  (go_maintain_machine m2):
    success: 0.8152996569733338
    effects: {(machine_is_maintained m2): 0.9893936586717693}
  (go_maintain_machine m3):
    success: 0.2318032921850123
    effects: {(machine_is_maintained m3): 0.9761988182008325}
