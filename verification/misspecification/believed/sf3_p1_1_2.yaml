# believed model of sf3/p1, σ = 1, draw 2, seed 0
facts:
  (machine_is_maintained m1): {appear: 0.014449530296547114, disappear: 0.010858931662086943}
  (machine_is_maintained m2): {appear: 0.035477357236540295, disappear: 0.09041633880692915}
  (machine_is_maintained m3): {appear: 0.012865966457718158, disappear: 0.01196464944495822}
  (machine_is_working m1): {appear: 0.0, disappear: 0.027748472193539927}
  (machine_is_working m2): {appear: 0.0, disappear: 0.011837679954769857}
  (machine_is_working m3): {appear: 0.0, disappear: 0.07411725082113405}
actions:
  (go_maintain_machine m1):
    success: 0.8358785971973415
    effects: {(machine_is_maintained m1): 0.8617060180598675}
  (go_maintain_machine m2):
    success: 0.490166731783365
    effects: {(machine_is_maintained m2): 0.6654313714636196}
  (go_maintain_machine m3):
    success: 0.5075071453729384
    effects: {(machine_is_maintained m3): 0.5343561681630473}
