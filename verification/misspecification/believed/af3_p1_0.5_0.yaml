# believed model of af3/p1, σ = 0.5, draw 0, seed 0
facts:
  (machine_is_maintained m1): {appear: 0.018708649123626502, disappear: 0.05387977315630411}
  (machine_is_maintained m2): {appear: 0.10283621558458558, disappear: 0.04553445413241276}
  (machine_is_maintained m3): {appear: 0.013142435051162065, disappear: 0.03670504381028483}
  (machine_is_working m1): {appear: 0.0, disappear: 0.018789361296971244}
  (machine_is_working m2): {appear: 0.0, disappear: 0.019393127243607627}
  (machine_is_working m3): {appear: 0.0, disappear: 0.03339680113131254}
  (robot_at m1): {appear: 0.0, disappear: 0.012530538264363534}
  (robot_at m2): {appear: 0.0, disappear: 0.018988565837806344}
  (robot_at m3): {appear: 0.0, disappear: 0.017510424125161014}
actions:
  (go_to_machine m1 m1):
    success: 1.0
    effects: {(robot_at m1): 1.0}
  (go_to_machine m1 m2):
    success: 0.7198614967585704
    effects: {(robot_at m1): 0.8515603008659764, (robot_at m2): 0.6724192009850215}
  (go_to_machine m1 m3):
    success: 0.7797409951051404
    effects: {(robot_at m1): 0.8548762240895346, (robot_at m3): 0.7132337427605547}
  (go_to_machine m2 m1):
    success: 0.777696945414176
    effects: {(robot_at m2): 0.6879384442931422, (robot_at m1): 0.7200510107189662}
  (go_to_machine m2 m2):
    success: 1.0
    effects: {(robot_at m2): 1.0}
  (go_to_machine m2 m3):
    success: 0.7427456487631796
    effects: {(robot_at m2): 0.7193468590503963, (robot_at m3): 0.8592195989184878}
  (go_to_machine m3 m1):
    success: 0.5239831253600175
    effects: {(robot_at m3): 0.6842195851358499, (robot_at m1): 0.7277627324264231}
  (go_to_machine m3 m2):
    success: 0.7639977150586875
    effects: {(robot_at m3): 0.8291089032106439, (robot_at m2): 0.7425912767625795}
  (go_to_machine m3 m3):
    success: 1.0
    effects: {(robot_at m3): 1.0}
  (maintain_machine m1):
    success: 0.7346816745308061
    effects: {(machine_is_maintained m1): 0.6149063718016923}
  (maintain_machine m2):
    success: 0.6042480278005028
    effects: {(machine_is_maintained m2): 0.6847153852656646}
  (maintain_machine m3):
    success: 0.5816369265937147
    effects: {(machine_is_maintained m3): 0.4309777930417904}
