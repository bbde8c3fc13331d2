# believed model of af3/p1, σ = 2, draw 2, seed 0
facts:
  (machine_is_maintained m1): {appear: 0.0026093087330284043, disappear: 0.34855097319024997}
  (machine_is_maintained m2): {appear: 0.1085572864078577, disappear: 0.3925163459990096}
  (machine_is_maintained m3): {appear: 0.04864523355822992, disappear: 0.0001485994687431687}
  (machine_is_working m1): {appear: 0.0, disappear: 0.12994447853839303}
  (machine_is_working m2): {appear: 0.0, disappear: 0.4545531564835031}
  (machine_is_working m3): {appear: 0.0, disappear: 0.011667697395074152}
  (robot_at m1): {appear: 0.0, disappear: 0.001375314428498353}
  (robot_at m2): {appear: 0.0, disappear: 0.0003455743577505168}
  (robot_at m3): {appear: 0.0, disappear: 0.054529779331079956}
actions:
  (go_to_machine m1 m1):
    success: 1.0
    effects: {(robot_at m1): 1.0}
  (go_to_machine m1 m2):
    success: 0.9326664799614145
    effects: {(robot_at m1): 0.5669782646404193, (robot_at m2): 0.8103895894428624}
  (go_to_machine m1 m3):
    success: 0.8368315249470284
    effects: {(robot_at m1): 0.1943363725980324, (robot_at m3): 0.5653043000456337}
  (go_to_machine m2 m1):
    success: 0.5765306005345734
    effects: {(robot_at m2): 0.01666594580719434, (robot_at m1): 0.49957409309034767}
  (go_to_machine m2 m2):
    success: 1.0
    effects: {(robot_at m2): 1.0}
  (go_to_machine m2 m3):
    success: 0.45544443642964483
    effects: {(robot_at m2): 0.008351990815552747, (robot_at m3): 0.47423944656896466}
  (go_to_machine m3 m1):
    success: 0.9729518886494863
    effects: {(robot_at m3): 0.21726957143493783, (robot_at m1): 0.1982155561857737}
  (go_to_machine m3 m2):
    success: 0.621785815003786
    effects: {(robot_at m3): 0.9499965938942517, (robot_at m2): 0.8045220574515228}
  (go_to_machine m3 m3):
    success: 1.0
    effects: {(robot_at m3): 1.0}
  (maintain_machine m1):
    success: 0.926051376151293
    effects: {(machine_is_maintained m1): 0.24365848403384155}
  (maintain_machine m2):
    success: 0.6267848157708872
    effects: {(machine_is_maintained m2): 0.9387117698899995}
  (maintain_machine m3):
    success: 0.7043836422122071
    effects: {(machine_is_maintained m3): 0.6041205925793453}
