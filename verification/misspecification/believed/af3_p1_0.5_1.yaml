# believed model of af3/p1, σ = 0.5, draw 1, seed 0
facts:
  (machine_is_maintained m1): {appear: 0.015584070833212114, disappear: 0.04314831672530708}
  (machine_is_maintained m2): {appear: 0.0617966002233241, disappear: 0.008433827818312308}
  (machine_is_maintained m3): {appear: 0.027313827493451785, disappear: 0.024730702937230124}
  (machine_is_working m1): {appear: 0.0, disappear: 0.0061560011338742514}
  (machine_is_working m2): {appear: 0.0, disappear: 0.03733111590668231}
  (machine_is_working m3): {appear: 0.0, disappear: 0.05493156723919828}
  (robot_at m1): {appear: 0.0, disappear: 0.00891887945708545}
  (robot_at m2): {appear: 0.0, disappear: 0.011998822254787146}
  (robot_at m3): {appear: 0.0, disappear: 0.015731609076694263}
actions:
  (go_to_machine m1 m1):
    success: 1.0
    effects: {(robot_at m1): 1.0}
  (go_to_machine m1 m2):
    success: 0.8188555448399243
    effects: {(robot_at m1): 0.8906608179620759, (robot_at m2): 0.8671372018826136}
  (go_to_machine m1 m3):
    success: 0.7972200034164698
    effects: {(robot_at m1): 0.8236181625599618, (robot_at m3): 0.6433366911259257}
  (go_to_machine m2 m1):
    success: 0.6151806282915968
    effects: {(robot_at m2): 0.8304159632457866, (robot_at m1): 0.8136816956478576}
  (go_to_machine m2 m2):
    success: 1.0
    effects: {(robot_at m2): 1.0}
  (go_to_machine m2 m3):
    success: 0.6417714344682689
    effects: {(robot_at m2): 0.792741564317911, (robot_at m3): 0.671432594380492}
  (go_to_machine m3 m1):
    success: 0.7225149183833803
    effects: {(robot_at m3): 0.8235209746712584, (robot_at m1): 0.8703232530156402}
  (go_to_machine m3 m2):
    success: 0.55588277601236
    effects: {(robot_at m3): 0.7071543624590361, (robot_at m2): 0.8209348953673496}
  (go_to_machine m3 m3):
    success: 1.0
    effects: {(robot_at m3): 1.0}
  (maintain_machine m1):
    success: 0.6621633332099627
    effects: {(machine_is_maintained m1): 0.7540709771572978}
  (maintain_machine m2):
    success: 0.5809952984525705
    effects: {(machine_is_maintained m2): 0.7039545296201243}
  (maintain_machine m3):
    success: 0.809730642581072
    effects: {(machine_is_maintained m3): 0.7829102227678161}
