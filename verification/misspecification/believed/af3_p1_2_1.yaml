# believed model of af3/p1, σ = 2, draw 1, seed 0
facts:
  (machine_is_maintained m1): {appear: 0.012918054635815935, disappear: 0.023572320010989054}
  (machine_is_maintained m2): {appear: 0.28911668560007053, disappear: 0.0018779265711628879}
  (machine_is_maintained m3): {appear: 0.02408052697132719, disappear: 0.03977118754546491}
  (machine_is_working m1): {appear: 0.0, disappear: 0.003408493044922779}
  (machine_is_working m2): {appear: 0.0, disappear: 0.4767649476576694}
  (machine_is_working m3): {appear: 0.0, disappear: 0.002829281231879663}
  (robot_at m1): {appear: 0.0, disappear: 0.0007840723882323619}
  (robot_at m2): {appear: 0.0, disappear: 0.0006848452374698672}
  (robot_at m3): {appear: 0.0, disappear: 0.00021857425871810033}
actions:
  (go_to_machine m1 m1):
    success: 1.0
    effects: {(robot_at m1): 1.0}
  (go_to_machine m1 m2):
    success: 0.8392440887950624
    effects: {(robot_at m1): 0.9303242791793279, (robot_at m2): 0.6093570767848365}
  (go_to_machine m1 m3):
    success: 0.2207609206265482
    effects: {(robot_at m1): 0.03615504520542904, (robot_at m3): 0.980205181030146}
  (go_to_machine m2 m1):
    success: 0.8677792207342778
    effects: {(robot_at m2): 0.1800082697074187, (robot_at m1): 0.8836852185099047}
  (go_to_machine m2 m2):
    success: 1.0
    effects: {(robot_at m2): 1.0}
  (go_to_machine m2 m3):
    success: 0.21682167048158554
    effects: {(robot_at m2): 0.8946430520428518, (robot_at m3): 0.45903268908869704}
  (go_to_machine m3 m1):
    success: 0.8065468174470085
    effects: {(robot_at m3): 0.26826138135206695, (robot_at m1): 0.984678205924255}
  (go_to_machine m3 m2):
    success: 0.016545813221159812
    effects: {(robot_at m3): 0.7960308416080808, (robot_at m2): 0.9574978472970153}
  (go_to_machine m3 m3):
    success: 1.0
    effects: {(robot_at m3): 1.0}
  (maintain_machine m1):
    success: 0.7305536871923357
    effects: {(machine_is_maintained m1): 0.3617853506411248}
  (maintain_machine m2):
    success: 0.3676479790678844
    effects: {(machine_is_maintained m2): 0.5780643157121811}
  (maintain_machine m3):
    success: 0.9922386688082393
    effects: {(machine_is_maintained m3): 0.9956982270847895}
