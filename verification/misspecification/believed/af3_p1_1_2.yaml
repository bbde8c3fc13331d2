# believed model of af3/p1, σ = 1, draw 2, seed 0
facts:
  (machine_is_maintained m1): {appear: 0.1465769690294628, disappear: 0.03746084165683362}
  (machine_is_maintained m2): {appear: 0.039967253054919404, disappear: 0.011488471105734428}
  (machine_is_maintained m3): {appear: 0.007878328921826048, disappear: 0.02830674064512028}
  (machine_is_working m1): {appear: 0.0, disappear: 0.035828648559243705}
  (machine_is_working m2): {appear: 0.0, disappear: 0.023057944465148316}
  (machine_is_working m3): {appear: 0.0, disappear: 0.004649870815555259}
  (robot_at m1): {appear: 0.0, disappear: 0.015697392181486504}
  (robot_at m2): {appear: 0.0, disappear: 0.005191657891522559}
  (robot_at m3): {appear: 0.0, disappear: 0.024536602785772944}
actions:
  (go_to_machine m1 m1):
    success: 1.0
    effects: {(robot_at m1): 1.0}
  (go_to_machine m1 m2):
    success: 0.542589850804799
    effects: {(robot_at m1): 0.7248409850972192, (robot_at m2): 0.8435676931848586}
  (go_to_machine m1 m3):
    success: 0.8204938038568308
    effects: {(robot_at m1): 0.9145172733982144, (robot_at m3): 0.7110390762014073}
  (go_to_machine m2 m1):
    success: 0.6535264978492961
    effects: {(robot_at m2): 0.738111250990663, (robot_at m1): 0.31452379330748154}
  (go_to_machine m2 m2):
    success: 1.0
    effects: {(robot_at m2): 1.0}
  (go_to_machine m2 m3):
    success: 0.3315114065724532
    effects: {(robot_at m2): 0.7060975795423804, (robot_at m3): 0.9566764073207906}
  (go_to_machine m3 m1):
    success: 0.5522782384717029
    effects: {(robot_at m3): 0.9163395719077753, (robot_at m1): 0.3560718944298139}
  (go_to_machine m3 m2):
    success: 0.35544785887440766
    effects: {(robot_at m3): 0.8421262921524891, (robot_at m2): 0.671823697051093}
  (go_to_machine m3 m3):
    success: 1.0
    effects: {(robot_at m3): 1.0}
  (maintain_machine m1):
    success: 0.3095295359105037
    effects: {(machine_is_maintained m1): 0.7041070079617407}
  (maintain_machine m2):
    success: 0.7002911630363221
    effects: {(machine_is_maintained m2): 0.8150812015895184}
  (maintain_machine m3):
    success: 0.6893696533078214
    effects: {(machine_is_maintained m3): 0.7768795919768671}
