# believed model of sf3/p1, σ = 0.5, draw 0, seed 0
facts:
  (machine_is_maintained m1): {appear: 0.01463115864869009, disappear: 0.00677179052393521}
  (machine_is_maintained m2): {appear: 0.04284234024921591, disappear: 0.017319263799483155}
  (machine_is_maintained m3): {appear: 0.038797442811484194, disappear: 0.043691460596563286}
  (machine_is_working m1): {appear: 0.0, disappear: 0.013018905470006788}
  (machine_is_working m2): {appear: 0.0, disappear: 0.07821497005396655}
  (machine_is_working m3): {appear: 0.0, disappear: 0.1652322969683296}
actions:
  (go_maintain_machine m1):
    success: 0.7929686226698233
    effects: {(machine_is_maintained m1): 0.9289849836287157}
  (go_maintain_machine m2):
    success: 0.757797366821733
    effects: {(machine_is_maintained m2): 0.9353259322803481}
  (go_maintain_machine m3):
    success: 0.9019211682931437
    effects: {(machine_is_maintained m3): 0.8776250341109542}
