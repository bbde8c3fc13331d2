# believed model of af3/p1, σ = 1, draw 0, seed 0
facts:
  (machine_is_maintained m1): {appear: 0.03073860524363143, disappear: 0.11915055198067752}
  (machine_is_maintained m2): {appear: 0.018442741275827314, disappear: 0.023814870562495583}
  (machine_is_maintained m3): {appear: 0.020373155344247704, disappear: 0.003064660695524242}
  (machine_is_working m1): {appear: 0.0, disappear: 0.0479298520846276}
  (machine_is_working m2): {appear: 0.0, disappear: 0.028268929678084476}
  (machine_is_working m3): {appear: 0.0, disappear: 0.02056436183837962}
  (robot_at m1): {appear: 0.0, disappear: 0.005478628615270709}
  (robot_at m2): {appear: 0.0, disappear: 0.004001027917126541}
  (robot_at m3): {appear: 0.0, disappear: 0.03450827090188711}
actions:
  (go_to_machine m1 m1):
    success: 1.0
    effects: {(robot_at m1): 1.0}
  (go_to_machine m1 m2):
    success: 0.4453773510771956
    effects: {(robot_at m1): 0.8160842777809495, (robot_at m2): 0.23983720841335454}
  (go_to_machine m1 m3):
    success: 0.9222158760487873
    effects: {(robot_at m1): 0.6437833469554562, (robot_at m3): 0.6906575835062801}
  (go_to_machine m2 m1):
    success: 0.8984957279072651
    effects: {(robot_at m2): 0.48599315266168075, (robot_at m1): 0.5072788664693635}
  (go_to_machine m2 m2):
    success: 1.0
    effects: {(robot_at m2): 1.0}
  (go_to_machine m2 m3):
    success: 0.6819939747052928
    effects: {(robot_at m2): 0.8100237932264116, (robot_at m3): 0.8877926378655697}
  (go_to_machine m3 m1):
    success: 0.7063735543757739
    effects: {(robot_at m3): 0.886296523899409, (robot_at m1): 0.8250973728163344}
  (go_to_machine m3 m2):
    success: 0.5131180363240785
    effects: {(robot_at m3): 0.6646873838922485, (robot_at m2): 0.9234990436892363}
  (go_to_machine m3 m3):
    success: 1.0
    effects: {(robot_at m3): 1.0}
  (maintain_machine m1):
    success: 0.7716329697232881
    effects: {(machine_is_maintained m1): 0.5025954193384264}
  (maintain_machine m2):
    success: 0.8100885611625817
    effects: {(machine_is_maintained m2): 0.7181529104991907}
  (maintain_machine m3):
    success: 0.8225100512334989
    effects: {(machine_is_maintained m3): 0.810078878553079}
