# believed model of af3/p1, σ = 1, draw 1, seed 0
facts:
  (machine_is_maintained m1): {appear: 0.03926084337174895, disappear: 0.7028943989678202}
  (machine_is_maintained m2): {appear: 0.13691647743766922, disappear: 0.0032720807554624315}
  (machine_is_maintained m3): {appear: 0.022307956130311956, disappear: 0.009041463254964872}
  (machine_is_working m1): {appear: 0.0, disappear: 0.0481799854943952}
  (machine_is_working m2): {appear: 0.0, disappear: 0.014883317024012027}
  (machine_is_working m3): {appear: 0.0, disappear: 0.027977062466775823}
  (robot_at m1): {appear: 0.0, disappear: 0.013225233597551582}
  (robot_at m2): {appear: 0.0, disappear: 0.004953829593560348}
  (robot_at m3): {appear: 0.0, disappear: 0.014204907763958111}
actions:
  (go_to_machine m1 m1):
    success: 1.0
    effects: {(robot_at m1): 1.0}
  (go_to_machine m1 m2):
    success: 0.7994539216243567
    effects: {(robot_at m1): 0.6308920277450045, (robot_at m2): 0.579115621007653}
  (go_to_machine m1 m3):
    success: 0.8748857782842094
    effects: {(robot_at m1): 0.5409808807955295, (robot_at m3): 0.7098256279939168}
  (go_to_machine m2 m1):
    success: 0.47449709948154456
    effects: {(robot_at m2): 0.6020764069551745, (robot_at m1): 0.9360514058949092}
  (go_to_machine m2 m2):
    success: 1.0
    effects: {(robot_at m2): 1.0}
  (go_to_machine m2 m3):
    success: 0.571623642892647
    effects: {(robot_at m2): 0.8001253379516837, (robot_at m3): 0.5481663726266915}
  (go_to_machine m3 m1):
    success: 0.5314955726740531
    effects: {(robot_at m3): 0.6530756984388313, (robot_at m1): 0.7251636156557978}
  (go_to_machine m3 m2):
    success: 0.4025795929875444
    effects: {(robot_at m3): 0.8286804373944977, (robot_at m2): 0.7613347854302803}
  (go_to_machine m3 m3):
    success: 1.0
    effects: {(robot_at m3): 1.0}
  (maintain_machine m1):
    success: 0.5557106236173299
    effects: {(machine_is_maintained m1): 0.860614419136282}
  (maintain_machine m2):
    success: 0.7842708013776845
    effects: {(machine_is_maintained m2): 0.7099250253581162}
  (maintain_machine m3):
    success: 0.22408705404509524
    effects: {(machine_is_maintained m3): 0.3632121236550137}
