# believed model of af3/p1, σ = 0.5, draw 2, seed 0
facts:
  (machine_is_maintained m1): {appear: 0.010277739829752908, disappear: 0.06109380177677426}
  (machine_is_maintained m2): {appear: 0.10694767778674913, disappear: 0.07660696403944454}
  (machine_is_maintained m3): {appear: 0.023386256689841765, disappear: 0.016731524256710165}
  (machine_is_working m1): {appear: 0.0, disappear: 0.036391128707787164}
  (machine_is_working m2): {appear: 0.0, disappear: 0.019400137044023942}
  (machine_is_working m3): {appear: 0.0, disappear: 0.047368214400369466}
  (robot_at m1): {appear: 0.0, disappear: 0.0060636345655890695}
  (robot_at m2): {appear: 0.0, disappear: 0.013502446806889138}
  (robot_at m3): {appear: 0.0, disappear: 0.005634109649177366}
actions:
  (go_to_machine m1 m1):
    success: 1.0
    effects: {(robot_at m1): 1.0}
  (go_to_machine m1 m2):
    success: 0.5655222531602861
    effects: {(robot_at m1): 0.6422862907173292, (robot_at m2): 0.8181928729942762}
  (go_to_machine m1 m3):
    success: 0.8513418950710212
    effects: {(robot_at m1): 0.8711338688399363, (robot_at m3): 0.7873987806775892}
  (go_to_machine m2 m1):
    success: 0.7065457892997835
    effects: {(robot_at m2): 0.614727496701467, (robot_at m1): 0.7154323442749855}
  (go_to_machine m2 m2):
    success: 1.0
    effects: {(robot_at m2): 1.0}
  (go_to_machine m2 m3):
    success: 0.6477867751424992
    effects: {(robot_at m2): 0.865675190317909, (robot_at m3): 0.7008320460867681}
  (go_to_machine m3 m1):
    success: 0.8660892329236427
    effects: {(robot_at m3): 0.8162524991427864, (robot_at m1): 0.7549013784389708}
  (go_to_machine m3 m2):
    success: 0.7885123731171635
    effects: {(robot_at m3): 0.8486207986181017, (robot_at m2): 0.8091522058014514}
  (go_to_machine m3 m3):
    success: 1.0
    effects: {(robot_at m3): 1.0}
  (maintain_machine m1):
    success: 0.7253076708371076
    effects: {(machine_is_maintained m1): 0.607517527135883}
  (maintain_machine m2):
    success: 0.7735997953362974
    effects: {(machine_is_maintained m2): 0.587439204594984}
  (maintain_machine m3):
    success: 0.5789767546610878
    effects: {(machine_is_maintained m3): 0.86522791964812}
