# believed model of af3/p1, σ = 2, draw 0, seed 0
facts:
  (machine_is_maintained m1): {appear: 0.016776109334644188, disappear: 0.18677378965085598}
  (machine_is_maintained m2): {appear: 0.11282086051895128, disappear: 0.22513978652040786}
  (machine_is_maintained m3): {appear: 0.05405409884836863, disappear: 0.01993393689077563}
  (machine_is_working m1): {appear: 0.0, disappear: 0.05852137242203677}
  (machine_is_working m2): {appear: 0.0, disappear: 0.000760737665047371}
  (machine_is_working m3): {appear: 0.0, disappear: 0.35979837376110413}
  (robot_at m1): {appear: 0.0, disappear: 0.4677743205287308}
  (robot_at m2): {appear: 0.0, disappear: 0.035289496804822386}
  (robot_at m3): {appear: 0.0, disappear: 0.0007392668218871395}
actions:
  (go_to_machine m1 m1):
    success: 1.0
    effects: {(robot_at m1): 1.0}
  (go_to_machine m1 m2):
    success: 0.47571943616242607
    effects: {(robot_at m1): 0.8288856826583786, (robot_at m2): 0.9325689201492182}
  (go_to_machine m1 m3):
    success: 0.8044377917806965
    effects: {(robot_at m1): 0.8858011764520488, (robot_at m3): 0.06367395409965762}
  (go_to_machine m2 m1):
    success: 0.997287434381579
    effects: {(robot_at m2): 0.46958756543635843, (robot_at m1): 0.9736131588791477}
  (go_to_machine m2 m2):
    success: 1.0
    effects: {(robot_at m2): 1.0}
  (go_to_machine m2 m3):
    success: 0.5114772829908943
    effects: {(robot_at m2): 0.11392109399322295, (robot_at m3): 0.9902469620944471}
  (go_to_machine m3 m1):
    success: 0.3948904186400727
    effects: {(robot_at m3): 0.8321155112141353, (robot_at m1): 0.24153554754633444}
  (go_to_machine m3 m2):
    success: 0.8240349707336521
    effects: {(robot_at m3): 0.9591034574474089, (robot_at m2): 0.04757500024207883}
  (go_to_machine m3 m3):
    success: 1.0
    effects: {(robot_at m3): 1.0}
  (maintain_machine m1):
    success: 0.7365841498738801
    effects: {(machine_is_maintained m1): 0.8604033553976056}
  (maintain_machine m2):
    success: 0.2112239054437664
    effects: {(machine_is_maintained m2): 0.7399118889241162}
  (maintain_machine m3):
    success: 0.15709296692014116
    effects: {(machine_is_maintained m3): 0.875592426101657}
