facts:
  (at person1 city0): {appear: 0.002, disappear: 0.013}
  (at person1 city1): {appear: 0.002, disappear: 0.019}
  (at person1 city2): {appear: 0.008, disappear: 0.019}
  (at person2 city0): {appear: 0.004, disappear: 0.012}
  (at person2 city1): {appear: 0.009, disappear: 0.002}
  (at person2 city2): {appear: 0.001, disappear: 0.014}
  (at person3 city0): {appear: 0.002, disappear: 0.001}
  (at person3 city1): {appear: 0.004, disappear: 0.005}
  (at person3 city2): {disappear: 0.004}
  (at plane1 city0): {appear: 0.009, disappear: 0.019}
  (at plane1 city1): {appear: 0.001, disappear: 0.006}
  (at plane1 city2): {disappear: 0.01}
  (fuel-level plane1 fl0): {appear: 0.006, disappear: 0.004}
  (fuel-level plane1 fl1): {appear: 0.003}
  (fuel-level plane1 fl3): {appear: 0.003, disappear: 0.003}
  (fuel-level plane1 fl4): {appear: 0.005, disappear: 0.014}
  (fuel-level plane1 fl5): {appear: 0.002, disappear: 0.01}
  (fuel-level plane1 fl6): {appear: 0.008, disappear: 0.017}
  (in person1 plane1): {appear: 0.005, disappear: 0.003}
  (in person2 plane1): {appear: 0.003, disappear: 0.018}
  (in person3 plane1): {appear: 0.004, disappear: 0.006}
actions:
  (board person1 plane1 city0):
    success: 0.986
    effects: {(at person1 city0): 0.956, (in person1 plane1): 0.972}
  (board person1 plane1 city1):
    success: 0.974
    effects: {(at person1 city1): 0.97, (in person1 plane1): 0.958}
  (board person1 plane1 city2):
    success: 0.945
    effects: {(at person1 city2): 0.97, (in person1 plane1): 0.961}
  (board person2 plane1 city0):
    success: 0.989
    effects: {(at person2 city0): 0.979, (in person2 plane1): 0.981}
  (board person2 plane1 city1):
    success: 0.906
    effects: {(at person2 city1): 0.963, (in person2 plane1): 0.969}
  (board person2 plane1 city2):
    success: 0.949
    effects: {(at person2 city2): 0.951, (in person2 plane1): 0.959}
  (board person3 plane1 city0):
    success: 0.963
    effects: {(at person3 city0): 0.989, (in person3 plane1): 0.989}
  (board person3 plane1 city1):
    success: 0.946
    effects: {(at person3 city1): 0.982, (in person3 plane1): 0.973}
  (board person3 plane1 city2):
    success: 0.921
    effects: {(at person3 city2): 0.997, (in person3 plane1): 0.957}
  (debark person1 plane1 city0):
    success: 0.915
    effects: {(at person1 city0): 0.961, (in person1 plane1): 0.979}
  (debark person1 plane1 city1):
    success: 0.907
    effects: {(at person1 city1): 0.975, (in person1 plane1): 0.953}
  (debark person1 plane1 city2):
    success: 0.907
    effects: {(at person1 city2): 0.968, (in person1 plane1): 0.957}
  (debark person2 plane1 city0):
    success: 0.959
    effects: {(at person2 city0): 0.973, (in person2 plane1): 0.975}
  (debark person2 plane1 city1):
    success: 0.946
    effects: {(at person2 city1): 0.99, (in person2 plane1): 0.951}
  (debark person2 plane1 city2):
    success: 0.928
    effects: {(at person2 city2): 0.986, (in person2 plane1): 0.994}
  (debark person3 plane1 city0):
    success: 0.951
    effects: {(at person3 city0): 0.974, (in person3 plane1): 0.952}
  (debark person3 plane1 city1):
    success: 0.99
    effects: {(at person3 city1): 0.958, (in person3 plane1): 0.978}
  (debark person3 plane1 city2):
    success: 0.974
    effects: {(in person3 plane1): 0.997}
  (fly plane1 city0 city0 fl0 fl0):
    success: 0.906
    effects: {(at plane1 city0): 0.984, (fuel-level plane1 fl0): 0.992}
  (fly plane1 city0 city0 fl0 fl1):
    success: 0.94
    effects: {(at plane1 city0): 0.967, (fuel-level plane1 fl0): 0.968, (fuel-level plane1 fl1): 0.968}
  (fly plane1 city0 city0 fl0 fl2):
    success: 0.929
    effects: {(at plane1 city0): 0.957, (fuel-level plane1 fl0): 0.97, (fuel-level plane1 fl2): 0.97}
  (fly plane1 city0 city0 fl0 fl3):
    success: 0.907
    effects: {(at plane1 city0): 0.998, (fuel-level plane1 fl0): 0.991, (fuel-level plane1 fl3): 0.991}
  (fly plane1 city0 city0 fl0 fl4):
    success: 0.922
    effects: {(at plane1 city0): 0.955, (fuel-level plane1 fl0): 0.984, (fuel-level plane1 fl4): 0.984}
  (fly plane1 city0 city0 fl0 fl5):
    success: 0.926
    effects: {(at plane1 city0): 0.987, (fuel-level plane1 fl0): 0.974, (fuel-level plane1 fl5): 0.974}
  (fly plane1 city0 city0 fl0 fl6):
    success: 0.91
    effects: {(at plane1 city0): 0.994, (fuel-level plane1 fl0): 0.992, (fuel-level plane1 fl6): 0.992}
  (fly plane1 city0 city0 fl1 fl0):
    success: 0.907
    effects: {(at plane1 city0): 0.989, (fuel-level plane1 fl1): 0.97, (fuel-level plane1 fl0): 0.97}
  (fly plane1 city0 city0 fl1 fl1):
    success: 0.987
    effects: {(at plane1 city0): 0.977, (fuel-level plane1 fl1): 0.999}
  (fly plane1 city0 city0 fl1 fl2):
    success: 0.933
    effects: {(at plane1 city0): 0.96, (fuel-level plane1 fl1): 0.971, (fuel-level plane1 fl2): 0.971}
  (fly plane1 city0 city0 fl1 fl3):
    success: 0.939
    effects: {(at plane1 city0): 0.951, (fuel-level plane1 fl1): 0.994, (fuel-level plane1 fl3): 0.994}
  (fly plane1 city0 city0 fl1 fl4):
    success: 0.903
    effects: {(at plane1 city0): 0.952, (fuel-level plane1 fl1): 0.971, (fuel-level plane1 fl4): 0.971}
  (fly plane1 city0 city0 fl1 fl5):
    success: 0.974
    effects: {(at plane1 city0): 0.994, (fuel-level plane1 fl1): 0.96, (fuel-level plane1 fl5): 0.96}
  (fly plane1 city0 city0 fl1 fl6):
    success: 0.95
    effects: {(at plane1 city0): 0.996, (fuel-level plane1 fl1): 0.972, (fuel-level plane1 fl6): 0.972}
  (fly plane1 city0 city0 fl2 fl0):
    success: 0.904
    effects: {(at plane1 city0): 0.989, (fuel-level plane1 fl2): 0.996, (fuel-level plane1 fl0): 0.996}
  (fly plane1 city0 city0 fl2 fl1):
    success: 0.988
    effects: {(at plane1 city0): 0.974, (fuel-level plane1 fl2): 0.966, (fuel-level plane1 fl1): 0.966}
  (fly plane1 city0 city0 fl2 fl2):
    success: 0.97
    effects: {(at plane1 city0): 0.987, (fuel-level plane1 fl2): 0.999}
  (fly plane1 city0 city0 fl2 fl3):
    success: 0.984
    effects: {(at plane1 city0): 0.996, (fuel-level plane1 fl2): 0.953, (fuel-level plane1 fl3): 0.953}
  (fly plane1 city0 city0 fl2 fl4):
    success: 0.934
    effects: {(at plane1 city0): 0.985, (fuel-level plane1 fl2): 0.953, (fuel-level plane1 fl4): 0.953}
  (fly plane1 city0 city0 fl2 fl5):
    success: 0.943
    effects: {(at plane1 city0): 0.977, (fuel-level plane1 fl2): 0.987, (fuel-level plane1 fl5): 0.987}
  (fly plane1 city0 city0 fl2 fl6):
    success: 0.91
    effects: {(at plane1 city0): 0.987, (fuel-level plane1 fl2): 0.992, (fuel-level plane1 fl6): 0.992}
  (fly plane1 city0 city0 fl3 fl0):
    success: 0.959
    effects: {(at plane1 city0): 0.974, (fuel-level plane1 fl3): 0.99, (fuel-level plane1 fl0): 0.99}
  (fly plane1 city0 city0 fl3 fl1):
    success: 0.924
    effects: {(at plane1 city0): 0.976, (fuel-level plane1 fl3): 0.968, (fuel-level plane1 fl1): 0.968}
  (fly plane1 city0 city0 fl3 fl2):
    success: 0.938
    effects: {(at plane1 city0): 0.975, (fuel-level plane1 fl3): 0.989, (fuel-level plane1 fl2): 0.989}
  (fly plane1 city0 city0 fl3 fl3):
    success: 0.91
    effects: {(at plane1 city0): 0.989, (fuel-level plane1 fl3): 0.974}
  (fly plane1 city0 city0 fl3 fl4):
    success: 0.987
    effects: {(at plane1 city0): 0.951, (fuel-level plane1 fl3): 0.998, (fuel-level plane1 fl4): 0.998}
  (fly plane1 city0 city0 fl3 fl5):
    success: 0.949
    effects: {(at plane1 city0): 0.958, (fuel-level plane1 fl3): 0.982, (fuel-level plane1 fl5): 0.982}
  (fly plane1 city0 city0 fl3 fl6):
    success: 0.969
    effects: {(at plane1 city0): 0.984, (fuel-level plane1 fl3): 0.953, (fuel-level plane1 fl6): 0.953}
  (fly plane1 city0 city0 fl4 fl0):
    success: 0.968
    effects: {(at plane1 city0): 0.976, (fuel-level plane1 fl4): 0.971, (fuel-level plane1 fl0): 0.971}
  (fly plane1 city0 city0 fl4 fl1):
    success: 0.916
    effects: {(at plane1 city0): 0.984, (fuel-level plane1 fl4): 0.997, (fuel-level plane1 fl1): 0.997}
  (fly plane1 city0 city0 fl4 fl2):
    success: 0.908
    effects: {(at plane1 city0): 0.997, (fuel-level plane1 fl4): 0.978, (fuel-level plane1 fl2): 0.978}
  (fly plane1 city0 city0 fl4 fl3):
    success: 0.935
    effects: {(at plane1 city0): 0.985, (fuel-level plane1 fl4): 0.992, (fuel-level plane1 fl3): 0.992}
  (fly plane1 city0 city0 fl4 fl4):
    success: 0.949
    effects: {(at plane1 city0): 0.965, (fuel-level plane1 fl4): 0.951}
  (fly plane1 city0 city0 fl4 fl5):
    success: 0.974
    effects: {(at plane1 city0): 0.95, (fuel-level plane1 fl4): 0.979, (fuel-level plane1 fl5): 0.979}
  (fly plane1 city0 city0 fl4 fl6):
    success: 0.933
    effects: {(at plane1 city0): 0.953, (fuel-level plane1 fl4): 0.954, (fuel-level plane1 fl6): 0.954}
  (fly plane1 city0 city0 fl5 fl0):
    success: 0.915
    effects: {(at plane1 city0): 0.997, (fuel-level plane1 fl5): 0.984, (fuel-level plane1 fl0): 0.984}
  (fly plane1 city0 city0 fl5 fl1):
    success: 0.941
    effects: {(at plane1 city0): 0.965, (fuel-level plane1 fl5): 0.983, (fuel-level plane1 fl1): 0.983}
  (fly plane1 city0 city0 fl5 fl2):
    success: 0.911
    effects: {(at plane1 city0): 0.978, (fuel-level plane1 fl5): 0.995, (fuel-level plane1 fl2): 0.995}
  (fly plane1 city0 city0 fl5 fl3):
    success: 0.959
    effects: {(at plane1 city0): 0.97, (fuel-level plane1 fl5): 0.956, (fuel-level plane1 fl3): 0.956}
  (fly plane1 city0 city0 fl5 fl4):
    success: 0.906
    effects: {(at plane1 city0): 0.982, (fuel-level plane1 fl5): 0.993, (fuel-level plane1 fl4): 0.993}
  (fly plane1 city0 city0 fl5 fl5):
    success: 0.968
    effects: {(at plane1 city0): 0.95, (fuel-level plane1 fl5): 0.986}
  (fly plane1 city0 city0 fl5 fl6):
    success: 0.927
    effects: {(at plane1 city0): 0.988, (fuel-level plane1 fl5): 0.985, (fuel-level plane1 fl6): 0.985}
  (fly plane1 city0 city0 fl6 fl0):
    success: 0.972
    effects: {(at plane1 city0): 0.97, (fuel-level plane1 fl6): 0.99, (fuel-level plane1 fl0): 0.99}
  (fly plane1 city0 city0 fl6 fl1):
    success: 0.97
    effects: {(at plane1 city0): 0.994, (fuel-level plane1 fl6): 0.961, (fuel-level plane1 fl1): 0.961}
  (fly plane1 city0 city0 fl6 fl2):
    success: 0.958
    effects: {(at plane1 city0): 0.99, (fuel-level plane1 fl6): 0.999, (fuel-level plane1 fl2): 0.999}
  (fly plane1 city0 city0 fl6 fl3):
    success: 0.918
    effects: {(at plane1 city0): 0.965, (fuel-level plane1 fl6): 0.974, (fuel-level plane1 fl3): 0.974}
  (fly plane1 city0 city0 fl6 fl4):
    success: 0.922
    effects: {(at plane1 city0): 0.985, (fuel-level plane1 fl6): 0.97, (fuel-level plane1 fl4): 0.97}
  (fly plane1 city0 city0 fl6 fl5):
    success: 0.947
    effects: {(at plane1 city0): 0.992, (fuel-level plane1 fl6): 0.961, (fuel-level plane1 fl5): 0.961}
  (fly plane1 city0 city0 fl6 fl6):
    success: 0.924
    effects: {(at plane1 city0): 0.952, (fuel-level plane1 fl6): 0.991}
  (fly plane1 city0 city1 fl0 fl0):
    success: 0.945
    effects: {(at plane1 city0): 0.964, (at plane1 city1): 0.964, (fuel-level plane1 fl0): 0.963}
  (fly plane1 city0 city1 fl0 fl1):
    success: 0.946
    effects: {(at plane1 city0): 0.988, (at plane1 city1): 0.988, (fuel-level plane1 fl0): 0.999,
      (fuel-level plane1 fl1): 0.999}
  (fly plane1 city0 city1 fl0 fl2):
    success: 0.916
    effects: {(at plane1 city0): 0.977, (at plane1 city1): 0.977, (fuel-level plane1 fl0): 0.951,
      (fuel-level plane1 fl2): 0.951}
  (fly plane1 city0 city1 fl0 fl3):
    success: 0.966
    effects: {(at plane1 city0): 0.986, (at plane1 city1): 0.986, (fuel-level plane1 fl0): 0.988,
      (fuel-level plane1 fl3): 0.988}
  (fly plane1 city0 city1 fl0 fl4):
    success: 0.944
    effects: {(at plane1 city0): 0.972, (at plane1 city1): 0.972, (fuel-level plane1 fl0): 0.958,
      (fuel-level plane1 fl4): 0.958}
  (fly plane1 city0 city1 fl0 fl5):
    success: 0.924
    effects: {(at plane1 city0): 0.959, (at plane1 city1): 0.959, (fuel-level plane1 fl0): 0.99,
      (fuel-level plane1 fl5): 0.99}
  (fly plane1 city0 city1 fl0 fl6):
    success: 0.935
    effects: {(at plane1 city0): 0.958, (at plane1 city1): 0.958, (fuel-level plane1 fl0): 0.961,
      (fuel-level plane1 fl6): 0.961}
  (fly plane1 city0 city1 fl1 fl0):
    success: 0.967
    effects: {(at plane1 city0): 0.988, (at plane1 city1): 0.988, (fuel-level plane1 fl1): 0.954,
      (fuel-level plane1 fl0): 0.954}
  (fly plane1 city0 city1 fl1 fl1):
    success: 0.971
    effects: {(at plane1 city0): 0.972, (at plane1 city1): 0.972, (fuel-level plane1 fl1): 0.969}
  (fly plane1 city0 city1 fl1 fl2):
    success: 0.915
    effects: {(at plane1 city0): 0.989, (at plane1 city1): 0.989, (fuel-level plane1 fl1): 0.988,
      (fuel-level plane1 fl2): 0.988}
  (fly plane1 city0 city1 fl1 fl3):
    success: 0.986
    effects: {(at plane1 city0): 0.967, (at plane1 city1): 0.967, (fuel-level plane1 fl1): 0.975,
      (fuel-level plane1 fl3): 0.975}
  (fly plane1 city0 city1 fl1 fl4):
    success: 0.935
    effects: {(at plane1 city0): 0.983, (at plane1 city1): 0.983, (fuel-level plane1 fl1): 0.97,
      (fuel-level plane1 fl4): 0.97}
  (fly plane1 city0 city1 fl1 fl5):
    success: 0.949
    effects: {(at plane1 city0): 0.96, (at plane1 city1): 0.96, (fuel-level plane1 fl1): 0.981,
      (fuel-level plane1 fl5): 0.981}
  (fly plane1 city0 city1 fl1 fl6):
    success: 0.914
    effects: {(at plane1 city0): 0.952, (at plane1 city1): 0.952, (fuel-level plane1 fl1): 0.995,
      (fuel-level plane1 fl6): 0.995}
  (fly plane1 city0 city1 fl2 fl0):
    success: 0.937
    effects: {(at plane1 city0): 0.956, (at plane1 city1): 0.956, (fuel-level plane1 fl2): 0.978,
      (fuel-level plane1 fl0): 0.978}
  (fly plane1 city0 city1 fl2 fl1):
    success: 0.919
    effects: {(at plane1 city0): 0.975, (at plane1 city1): 0.975, (fuel-level plane1 fl2): 0.971,
      (fuel-level plane1 fl1): 0.971}
  (fly plane1 city0 city1 fl2 fl2):
    success: 0.958
    effects: {(at plane1 city0): 0.964, (at plane1 city1): 0.964, (fuel-level plane1 fl2): 0.967}
  (fly plane1 city0 city1 fl2 fl3):
    success: 0.902
    effects: {(at plane1 city0): 0.99, (at plane1 city1): 0.99, (fuel-level plane1 fl2): 0.967,
      (fuel-level plane1 fl3): 0.967}
  (fly plane1 city0 city1 fl2 fl4):
    success: 0.917
    effects: {(at plane1 city0): 0.983, (at plane1 city1): 0.983, (fuel-level plane1 fl2): 0.98,
      (fuel-level plane1 fl4): 0.98}
  (fly plane1 city0 city1 fl2 fl5):
    success: 0.933
    effects: {(at plane1 city0): 0.975, (at plane1 city1): 0.975, (fuel-level plane1 fl2): 0.983,
      (fuel-level plane1 fl5): 0.983}
  (fly plane1 city0 city1 fl2 fl6):
    success: 0.969
    effects: {(at plane1 city0): 0.975, (at plane1 city1): 0.975, (fuel-level plane1 fl2): 0.953,
      (fuel-level plane1 fl6): 0.953}
  (fly plane1 city0 city1 fl3 fl0):
    success: 0.974
    effects: {(at plane1 city0): 0.984, (at plane1 city1): 0.984, (fuel-level plane1 fl3): 0.97,
      (fuel-level plane1 fl0): 0.97}
  (fly plane1 city0 city1 fl3 fl1):
    success: 0.984
    effects: {(at plane1 city0): 0.966, (at plane1 city1): 0.966, (fuel-level plane1 fl3): 0.981,
      (fuel-level plane1 fl1): 0.981}
  (fly plane1 city0 city1 fl3 fl2):
    success: 0.936
    effects: {(at plane1 city0): 0.952, (at plane1 city1): 0.952, (fuel-level plane1 fl3): 0.97,
      (fuel-level plane1 fl2): 0.97}
  (fly plane1 city0 city1 fl3 fl3):
    success: 0.983
    effects: {(at plane1 city0): 0.991, (at plane1 city1): 0.991, (fuel-level plane1 fl3): 0.973}
  (fly plane1 city0 city1 fl3 fl4):
    success: 0.951
    effects: {(at plane1 city0): 0.998, (at plane1 city1): 0.998, (fuel-level plane1 fl3): 0.961,
      (fuel-level plane1 fl4): 0.961}
  (fly plane1 city0 city1 fl3 fl5):
    success: 0.958
    effects: {(at plane1 city0): 0.98, (at plane1 city1): 0.98, (fuel-level plane1 fl3): 0.991,
      (fuel-level plane1 fl5): 0.991}
  (fly plane1 city0 city1 fl3 fl6):
    success: 0.952
    effects: {(at plane1 city0): 0.999, (at plane1 city1): 0.999, (fuel-level plane1 fl3): 0.983,
      (fuel-level plane1 fl6): 0.983}
  (fly plane1 city0 city1 fl4 fl0):
    success: 0.943
    effects: {(at plane1 city0): 0.999, (at plane1 city1): 0.999, (fuel-level plane1 fl4): 0.953,
      (fuel-level plane1 fl0): 0.953}
  (fly plane1 city0 city1 fl4 fl1):
    success: 0.918
    effects: {(at plane1 city0): 0.98, (at plane1 city1): 0.98, (fuel-level plane1 fl4): 0.967,
      (fuel-level plane1 fl1): 0.967}
  (fly plane1 city0 city1 fl4 fl2):
    success: 0.931
    effects: {(at plane1 city0): 0.981, (at plane1 city1): 0.981, (fuel-level plane1 fl4): 0.981,
      (fuel-level plane1 fl2): 0.981}
  (fly plane1 city0 city1 fl4 fl3):
    success: 0.929
    effects: {(at plane1 city0): 0.993, (at plane1 city1): 0.993, (fuel-level plane1 fl4): 0.991,
      (fuel-level plane1 fl3): 0.991}
  (fly plane1 city0 city1 fl4 fl4):
    success: 0.96
    effects: {(at plane1 city0): 0.961, (at plane1 city1): 0.961, (fuel-level plane1 fl4): 0.984}
  (fly plane1 city0 city1 fl4 fl5):
    success: 0.97
    effects: {(at plane1 city0): 0.995, (at plane1 city1): 0.995, (fuel-level plane1 fl4): 0.97,
      (fuel-level plane1 fl5): 0.97}
  (fly plane1 city0 city1 fl4 fl6):
    success: 0.912
    effects: {(at plane1 city0): 0.962, (at plane1 city1): 0.962, (fuel-level plane1 fl4): 0.988,
      (fuel-level plane1 fl6): 0.988}
  (fly plane1 city0 city1 fl5 fl0):
    success: 0.936
    effects: {(at plane1 city0): 0.964, (at plane1 city1): 0.964, (fuel-level plane1 fl5): 0.956,
      (fuel-level plane1 fl0): 0.956}
  (fly plane1 city0 city1 fl5 fl1):
    success: 0.981
    effects: {(at plane1 city0): 0.987, (at plane1 city1): 0.987, (fuel-level plane1 fl5): 0.968,
      (fuel-level plane1 fl1): 0.968}
  (fly plane1 city0 city1 fl5 fl2):
    success: 0.904
    effects: {(at plane1 city0): 0.964, (at plane1 city1): 0.964, (fuel-level plane1 fl5): 0.968,
      (fuel-level plane1 fl2): 0.968}
  (fly plane1 city0 city1 fl5 fl3):
    success: 0.924
    effects: {(at plane1 city0): 0.951, (at plane1 city1): 0.951, (fuel-level plane1 fl5): 0.991,
      (fuel-level plane1 fl3): 0.991}
  (fly plane1 city0 city1 fl5 fl4):
    success: 0.936
    effects: {(at plane1 city0): 0.956, (at plane1 city1): 0.956}
  (fly plane1 city0 city1 fl5 fl5):
    success: 0.949
    effects: {(at plane1 city0): 0.989, (at plane1 city1): 0.989, (fuel-level plane1 fl5): 0.951}
  (fly plane1 city0 city1 fl5 fl6):
    success: 0.941
    effects: {(at plane1 city0): 0.98, (at plane1 city1): 0.98, (fuel-level plane1 fl5): 0.954,
      (fuel-level plane1 fl6): 0.954}
  (fly plane1 city0 city1 fl6 fl0):
    success: 0.915
    effects: {(at plane1 city0): 0.985, (at plane1 city1): 0.985, (fuel-level plane1 fl6): 0.97,
      (fuel-level plane1 fl0): 0.97}
  (fly plane1 city0 city1 fl6 fl1):
    success: 0.922
    effects: {(at plane1 city0): 0.971, (at plane1 city1): 0.971, (fuel-level plane1 fl6): 0.971,
      (fuel-level plane1 fl1): 0.971}
  (fly plane1 city0 city1 fl6 fl2):
    success: 0.952
    effects: {(at plane1 city0): 0.971, (at plane1 city1): 0.971, (fuel-level plane1 fl6): 0.975,
      (fuel-level plane1 fl2): 0.975}
  (fly plane1 city0 city1 fl6 fl3):
    success: 0.922
    effects: {(at plane1 city0): 0.994, (at plane1 city1): 0.994, (fuel-level plane1 fl6): 0.963,
      (fuel-level plane1 fl3): 0.963}
  (fly plane1 city0 city1 fl6 fl4):
    success: 0.96
    effects: {(at plane1 city0): 0.959, (at plane1 city1): 0.959, (fuel-level plane1 fl6): 0.963,
      (fuel-level plane1 fl4): 0.963}
  (fly plane1 city0 city1 fl6 fl5):
    success: 0.928
    effects: {(at plane1 city0): 0.954, (at plane1 city1): 0.954, (fuel-level plane1 fl6): 0.997,
      (fuel-level plane1 fl5): 0.997}
  (fly plane1 city0 city1 fl6 fl6):
    success: 0.966
    effects: {(at plane1 city0): 0.954, (at plane1 city1): 0.954, (fuel-level plane1 fl6): 0.992}
  (fly plane1 city0 city2 fl0 fl0):
    success: 0.943
    effects: {(at plane1 city0): 0.952, (at plane1 city2): 0.952, (fuel-level plane1 fl0): 0.955}
  (fly plane1 city0 city2 fl0 fl1):
    success: 0.956
    effects: {(at plane1 city0): 0.971, (at plane1 city2): 0.971, (fuel-level plane1 fl0): 0.975,
      (fuel-level plane1 fl1): 0.975}
  (fly plane1 city0 city2 fl0 fl2):
    success: 0.96
    effects: {(at plane1 city0): 0.998, (at plane1 city2): 0.998, (fuel-level plane1 fl0): 0.962,
      (fuel-level plane1 fl2): 0.962}
  (fly plane1 city0 city2 fl0 fl3):
    success: 0.982
    effects: {(at plane1 city0): 0.983, (at plane1 city2): 0.983, (fuel-level plane1 fl0): 0.975,
      (fuel-level plane1 fl3): 0.975}
  (fly plane1 city0 city2 fl0 fl4):
    success: 0.93
    effects: {(at plane1 city0): 0.991, (at plane1 city2): 0.991, (fuel-level plane1 fl0): 0.997,
      (fuel-level plane1 fl4): 0.997}
  (fly plane1 city0 city2 fl0 fl5):
    success: 0.916
    effects: {(at plane1 city0): 0.961, (at plane1 city2): 0.961, (fuel-level plane1 fl0): 0.994,
      (fuel-level plane1 fl5): 0.994}
  (fly plane1 city0 city2 fl0 fl6):
    success: 0.92
    effects: {(at plane1 city0): 0.998, (at plane1 city2): 0.998, (fuel-level plane1 fl0): 0.952,
      (fuel-level plane1 fl6): 0.952}
  (fly plane1 city0 city2 fl1 fl0):
    success: 0.943
    effects: {(at plane1 city0): 0.985, (at plane1 city2): 0.985, (fuel-level plane1 fl1): 0.956,
      (fuel-level plane1 fl0): 0.956}
  (fly plane1 city0 city2 fl1 fl1):
    success: 0.973
    effects: {(at plane1 city0): 0.996, (at plane1 city2): 0.996, (fuel-level plane1 fl1): 0.951}
  (fly plane1 city0 city2 fl1 fl2):
    success: 0.941
    effects: {(at plane1 city0): 0.967, (at plane1 city2): 0.967, (fuel-level plane1 fl1): 0.977,
      (fuel-level plane1 fl2): 0.977}
  (fly plane1 city0 city2 fl1 fl3):
    success: 0.971
    effects: {(at plane1 city0): 0.978, (at plane1 city2): 0.978, (fuel-level plane1 fl1): 0.993,
      (fuel-level plane1 fl3): 0.993}
  (fly plane1 city0 city2 fl1 fl4):
    success: 0.971
    effects: {(at plane1 city0): 0.954, (at plane1 city2): 0.954, (fuel-level plane1 fl1): 0.996,
      (fuel-level plane1 fl4): 0.996}
  (fly plane1 city0 city2 fl1 fl5):
    success: 0.901
    effects: {(at plane1 city0): 0.987, (at plane1 city2): 0.987, (fuel-level plane1 fl1): 0.95,
      (fuel-level plane1 fl5): 0.95}
  (fly plane1 city0 city2 fl1 fl6):
    success: 0.914
    effects: {(at plane1 city0): 0.96, (at plane1 city2): 0.96, (fuel-level plane1 fl1): 0.95,
      (fuel-level plane1 fl6): 0.95}
  (fly plane1 city0 city2 fl2 fl0):
    success: 0.987
    effects: {(at plane1 city0): 0.995, (at plane1 city2): 0.995, (fuel-level plane1 fl2): 0.992,
      (fuel-level plane1 fl0): 0.992}
  (fly plane1 city0 city2 fl2 fl1):
    success: 0.938
    effects: {(at plane1 city0): 0.98, (at plane1 city2): 0.98, (fuel-level plane1 fl2): 0.987,
      (fuel-level plane1 fl1): 0.987}
  (fly plane1 city0 city2 fl2 fl2):
    success: 0.917
    effects: {(at plane1 city0): 0.978, (at plane1 city2): 0.978, (fuel-level plane1 fl2): 0.968}
  (fly plane1 city0 city2 fl2 fl3):
    success: 0.908
    effects: {(at plane1 city0): 0.979, (at plane1 city2): 0.979, (fuel-level plane1 fl2): 0.975,
      (fuel-level plane1 fl3): 0.975}
  (fly plane1 city0 city2 fl2 fl4):
    success: 0.962
    effects: {(at plane1 city0): 0.955, (at plane1 city2): 0.955, (fuel-level plane1 fl2): 0.964,
      (fuel-level plane1 fl4): 0.964}
  (fly plane1 city0 city2 fl2 fl5):
    success: 0.944
    effects: {(at plane1 city0): 0.951, (at plane1 city2): 0.951, (fuel-level plane1 fl2): 0.964,
      (fuel-level plane1 fl5): 0.964}
  (fly plane1 city0 city2 fl2 fl6):
    success: 0.911
    effects: {(at plane1 city0): 0.985, (at plane1 city2): 0.985, (fuel-level plane1 fl2): 0.958,
      (fuel-level plane1 fl6): 0.958}
  (fly plane1 city0 city2 fl3 fl0):
    success: 0.921
    effects: {(at plane1 city0): 0.972, (at plane1 city2): 0.972, (fuel-level plane1 fl3): 0.963,
      (fuel-level plane1 fl0): 0.963}
  (fly plane1 city0 city2 fl3 fl1):
    success: 0.919
    effects: {(at plane1 city0): 0.959, (at plane1 city2): 0.959, (fuel-level plane1 fl3): 0.992,
      (fuel-level plane1 fl1): 0.992}
  (fly plane1 city0 city2 fl3 fl2):
    success: 0.968
    effects: {(at plane1 city0): 0.994, (at plane1 city2): 0.994, (fuel-level plane1 fl3): 0.979,
      (fuel-level plane1 fl2): 0.979}
  (fly plane1 city0 city2 fl3 fl3):
    success: 0.911
    effects: {(at plane1 city0): 0.971, (at plane1 city2): 0.971, (fuel-level plane1 fl3): 0.966}
  (fly plane1 city0 city2 fl3 fl4):
    success: 0.966
    effects: {(at plane1 city0): 0.99, (at plane1 city2): 0.99, (fuel-level plane1 fl3): 0.979,
      (fuel-level plane1 fl4): 0.979}
  (fly plane1 city0 city2 fl3 fl5):
    success: 0.917
    effects: {(at plane1 city0): 0.963, (at plane1 city2): 0.963, (fuel-level plane1 fl3): 0.999,
      (fuel-level plane1 fl5): 0.999}
  (fly plane1 city0 city2 fl3 fl6):
    success: 0.95
    effects: {(at plane1 city0): 0.967, (at plane1 city2): 0.967, (fuel-level plane1 fl3): 0.956,
      (fuel-level plane1 fl6): 0.956}
  (fly plane1 city0 city2 fl4 fl0):
    success: 0.901
    effects: {(at plane1 city0): 0.966, (at plane1 city2): 0.966, (fuel-level plane1 fl4): 0.97,
      (fuel-level plane1 fl0): 0.97}
  (fly plane1 city0 city2 fl4 fl1):
    success: 0.921
    effects: {(at plane1 city0): 0.964, (at plane1 city2): 0.964, (fuel-level plane1 fl4): 0.994,
      (fuel-level plane1 fl1): 0.994}
  (fly plane1 city0 city2 fl4 fl2):
    success: 0.989
    effects: {(at plane1 city0): 0.978, (at plane1 city2): 0.978, (fuel-level plane1 fl4): 0.984,
      (fuel-level plane1 fl2): 0.984}
  (fly plane1 city0 city2 fl4 fl3):
    success: 0.988
    effects: {(at plane1 city0): 0.989, (at plane1 city2): 0.989, (fuel-level plane1 fl4): 0.952,
      (fuel-level plane1 fl3): 0.952}
  (fly plane1 city0 city2 fl4 fl4):
    success: 0.951
    effects: {(at plane1 city0): 0.988, (at plane1 city2): 0.988, (fuel-level plane1 fl4): 0.953}
  (fly plane1 city0 city2 fl4 fl5):
    success: 0.97
    effects: {(at plane1 city0): 0.96, (at plane1 city2): 0.96, (fuel-level plane1 fl4): 0.986,
      (fuel-level plane1 fl5): 0.986}
  (fly plane1 city0 city2 fl4 fl6):
    success: 0.936
    effects: {(at plane1 city0): 0.986, (at plane1 city2): 0.986, (fuel-level plane1 fl4): 0.998,
      (fuel-level plane1 fl6): 0.998}
  (fly plane1 city0 city2 fl5 fl0):
    success: 0.922
    effects: {(at plane1 city0): 0.988, (at plane1 city2): 0.988, (fuel-level plane1 fl5): 0.973,
      (fuel-level plane1 fl0): 0.973}
  (fly plane1 city0 city2 fl5 fl1):
    success: 0.967
    effects: {(at plane1 city0): 0.976, (at plane1 city2): 0.976, (fuel-level plane1 fl5): 0.976,
      (fuel-level plane1 fl1): 0.976}
  (fly plane1 city0 city2 fl5 fl2):
    success: 0.969
    effects: {(at plane1 city0): 0.956, (at plane1 city2): 0.956, (fuel-level plane1 fl5): 0.965,
      (fuel-level plane1 fl2): 0.965}
  (fly plane1 city0 city2 fl5 fl3):
    success: 0.92
    effects: {(at plane1 city0): 0.966, (at plane1 city2): 0.966, (fuel-level plane1 fl5): 0.956,
      (fuel-level plane1 fl3): 0.956}
  (fly plane1 city0 city2 fl5 fl4):
    success: 0.92
    effects: {(at plane1 city0): 0.978, (at plane1 city2): 0.978, (fuel-level plane1 fl5): 0.966,
      (fuel-level plane1 fl4): 0.966}
  (fly plane1 city0 city2 fl5 fl5):
    success: 0.979
    effects: {(at plane1 city0): 0.982, (at plane1 city2): 0.982, (fuel-level plane1 fl5): 0.994}
  (fly plane1 city0 city2 fl5 fl6):
    success: 0.968
    effects: {(at plane1 city0): 0.991, (at plane1 city2): 0.991, (fuel-level plane1 fl5): 0.956,
      (fuel-level plane1 fl6): 0.956}
  (fly plane1 city0 city2 fl6 fl0):
    success: 0.978
    effects: {(at plane1 city0): 0.968, (at plane1 city2): 0.968, (fuel-level plane1 fl6): 0.985,
      (fuel-level plane1 fl0): 0.985}
  (fly plane1 city0 city2 fl6 fl1):
    success: 0.971
    effects: {(at plane1 city0): 0.951, (at plane1 city2): 0.951, (fuel-level plane1 fl6): 0.966,
      (fuel-level plane1 fl1): 0.966}
  (fly plane1 city0 city2 fl6 fl2):
    success: 0.949
    effects: {(at plane1 city0): 0.967, (at plane1 city2): 0.967, (fuel-level plane1 fl6): 0.971,
      (fuel-level plane1 fl2): 0.971}
  (fly plane1 city0 city2 fl6 fl3):
    success: 0.971
    effects: {(at plane1 city0): 0.958, (at plane1 city2): 0.958, (fuel-level plane1 fl6): 0.996,
      (fuel-level plane1 fl3): 0.996}
  (fly plane1 city0 city2 fl6 fl4):
    success: 0.988
    effects: {(at plane1 city0): 0.962, (at plane1 city2): 0.962, (fuel-level plane1 fl6): 0.989,
      (fuel-level plane1 fl4): 0.989}
  (fly plane1 city0 city2 fl6 fl5):
    success: 0.971
    effects: {(at plane1 city0): 0.968, (at plane1 city2): 0.968, (fuel-level plane1 fl6): 0.991,
      (fuel-level plane1 fl5): 0.991}
  (fly plane1 city0 city2 fl6 fl6):
    success: 0.913
    effects: {(at plane1 city0): 0.988, (at plane1 city2): 0.988, (fuel-level plane1 fl6): 0.975}
  (fly plane1 city1 city0 fl0 fl0):
    success: 0.91
    effects: {(at plane1 city1): 0.975, (at plane1 city0): 0.975, (fuel-level plane1 fl0): 0.968}
  (fly plane1 city1 city0 fl0 fl1):
    success: 0.961
    effects: {(at plane1 city1): 0.975, (at plane1 city0): 0.975, (fuel-level plane1 fl0): 0.996,
      (fuel-level plane1 fl1): 0.996}
  (fly plane1 city1 city0 fl0 fl2):
    success: 0.93
    effects: {(fuel-level plane1 fl0): 0.955, (fuel-level plane1 fl2): 0.955}
  (fly plane1 city1 city0 fl0 fl3):
    success: 0.96
    effects: {(at plane1 city1): 0.967, (at plane1 city0): 0.967, (fuel-level plane1 fl0): 0.992,
      (fuel-level plane1 fl3): 0.992}
  (fly plane1 city1 city0 fl0 fl4):
    success: 0.9
    effects: {(at plane1 city1): 0.958, (at plane1 city0): 0.958, (fuel-level plane1 fl0): 0.966,
      (fuel-level plane1 fl4): 0.966}
  (fly plane1 city1 city0 fl0 fl5):
    success: 0.912
    effects: {(at plane1 city1): 0.964, (at plane1 city0): 0.964, (fuel-level plane1 fl0): 0.97,
      (fuel-level plane1 fl5): 0.97}
  (fly plane1 city1 city0 fl0 fl6):
    success: 0.968
    effects: {(at plane1 city1): 0.968, (at plane1 city0): 0.968, (fuel-level plane1 fl0): 0.968,
      (fuel-level plane1 fl6): 0.968}
  (fly plane1 city1 city0 fl1 fl0):
    success: 0.94
    effects: {(at plane1 city1): 0.962, (at plane1 city0): 0.962, (fuel-level plane1 fl1): 0.992,
      (fuel-level plane1 fl0): 0.992}
  (fly plane1 city1 city0 fl1 fl1):
    success: 0.933
    effects: {(at plane1 city1): 0.971, (at plane1 city0): 0.971, (fuel-level plane1 fl1): 0.967}
  (fly plane1 city1 city0 fl1 fl2):
    success: 0.959
    effects: {(at plane1 city1): 0.965, (at plane1 city0): 0.965, (fuel-level plane1 fl1): 0.969,
      (fuel-level plane1 fl2): 0.969}
  (fly plane1 city1 city0 fl1 fl3):
    success: 0.984
    effects: {(at plane1 city1): 0.963, (at plane1 city0): 0.963, (fuel-level plane1 fl1): 0.969,
      (fuel-level plane1 fl3): 0.969}
  (fly plane1 city1 city0 fl1 fl4):
    success: 0.916
    effects: {(at plane1 city1): 0.965, (at plane1 city0): 0.965, (fuel-level plane1 fl1): 0.984,
      (fuel-level plane1 fl4): 0.984}
  (fly plane1 city1 city0 fl1 fl5):
    success: 0.976
    effects: {(at plane1 city1): 0.987, (at plane1 city0): 0.987, (fuel-level plane1 fl1): 0.986,
      (fuel-level plane1 fl5): 0.986}
  (fly plane1 city1 city0 fl1 fl6):
    success: 0.988
    effects: {(at plane1 city1): 0.985, (at plane1 city0): 0.985, (fuel-level plane1 fl1): 0.963,
      (fuel-level plane1 fl6): 0.963}
  (fly plane1 city1 city0 fl2 fl0):
    success: 0.902
    effects: {(at plane1 city1): 0.994, (at plane1 city0): 0.994, (fuel-level plane1 fl2): 0.99,
      (fuel-level plane1 fl0): 0.99}
  (fly plane1 city1 city0 fl2 fl1):
    success: 0.9
    effects: {(at plane1 city1): 0.977, (at plane1 city0): 0.977, (fuel-level plane1 fl2): 0.952,
      (fuel-level plane1 fl1): 0.952}
  (fly plane1 city1 city0 fl2 fl2):
    success: 0.937
    effects: {(at plane1 city1): 0.976, (at plane1 city0): 0.976, (fuel-level plane1 fl2): 0.955}
  (fly plane1 city1 city0 fl2 fl3):
    success: 0.958
    effects: {(at plane1 city1): 0.995, (at plane1 city0): 0.995, (fuel-level plane1 fl2): 0.969,
      (fuel-level plane1 fl3): 0.969}
  (fly plane1 city1 city0 fl2 fl4):
    success: 0.917
    effects: {(at plane1 city1): 0.998, (at plane1 city0): 0.998, (fuel-level plane1 fl2): 0.963,
      (fuel-level plane1 fl4): 0.963}
  (fly plane1 city1 city0 fl2 fl5):
    success: 0.907
    effects: {(at plane1 city1): 0.953, (at plane1 city0): 0.953, (fuel-level plane1 fl2): 0.971,
      (fuel-level plane1 fl5): 0.971}
  (fly plane1 city1 city0 fl2 fl6):
    success: 0.935
    effects: {(at plane1 city1): 0.97, (at plane1 city0): 0.97, (fuel-level plane1 fl2): 0.95,
      (fuel-level plane1 fl6): 0.95}
  (fly plane1 city1 city0 fl3 fl0):
    success: 0.938
    effects: {(at plane1 city1): 0.989, (at plane1 city0): 0.989, (fuel-level plane1 fl3): 0.995,
      (fuel-level plane1 fl0): 0.995}
  (fly plane1 city1 city0 fl3 fl1):
    success: 0.967
    effects: {(at plane1 city1): 0.951, (at plane1 city0): 0.951, (fuel-level plane1 fl3): 0.995,
      (fuel-level plane1 fl1): 0.995}
  (fly plane1 city1 city0 fl3 fl2):
    success: 0.961
    effects: {(at plane1 city1): 0.985, (at plane1 city0): 0.985, (fuel-level plane1 fl3): 0.985,
      (fuel-level plane1 fl2): 0.985}
  (fly plane1 city1 city0 fl3 fl3):
    success: 0.903
    effects: {(at plane1 city1): 0.993, (at plane1 city0): 0.993, (fuel-level plane1 fl3): 0.989}
  (fly plane1 city1 city0 fl3 fl4):
    success: 0.972
    effects: {(at plane1 city1): 0.974, (at plane1 city0): 0.974, (fuel-level plane1 fl3): 0.995,
      (fuel-level plane1 fl4): 0.995}
  (fly plane1 city1 city0 fl3 fl5):
    success: 0.926
    effects: {(at plane1 city1): 0.99, (at plane1 city0): 0.99, (fuel-level plane1 fl3): 0.998,
      (fuel-level plane1 fl5): 0.998}
  (fly plane1 city1 city0 fl3 fl6):
    success: 0.974
    effects: {(at plane1 city1): 0.981, (at plane1 city0): 0.981, (fuel-level plane1 fl3): 0.99,
      (fuel-level plane1 fl6): 0.99}
  (fly plane1 city1 city0 fl4 fl0):
    success: 0.923
    effects: {(at plane1 city1): 0.971, (at plane1 city0): 0.971, (fuel-level plane1 fl4): 0.956,
      (fuel-level plane1 fl0): 0.956}
  (fly plane1 city1 city0 fl4 fl1):
    success: 0.931
    effects: {(at plane1 city1): 0.991, (at plane1 city0): 0.991, (fuel-level plane1 fl4): 0.978,
      (fuel-level plane1 fl1): 0.978}
  (fly plane1 city1 city0 fl4 fl2):
    success: 0.985
    effects: {(at plane1 city1): 0.995, (at plane1 city0): 0.995, (fuel-level plane1 fl4): 0.98,
      (fuel-level plane1 fl2): 0.98}
  (fly plane1 city1 city0 fl4 fl3):
    success: 0.968
    effects: {(at plane1 city1): 0.95, (at plane1 city0): 0.95, (fuel-level plane1 fl4): 0.985,
      (fuel-level plane1 fl3): 0.985}
  (fly plane1 city1 city0 fl4 fl4):
    success: 0.943
    effects: {(at plane1 city1): 0.981, (at plane1 city0): 0.981, (fuel-level plane1 fl4): 0.954}
  (fly plane1 city1 city0 fl4 fl5):
    success: 0.913
    effects: {(at plane1 city1): 0.962, (at plane1 city0): 0.962, (fuel-level plane1 fl4): 0.975,
      (fuel-level plane1 fl5): 0.975}
  (fly plane1 city1 city0 fl4 fl6):
    success: 0.945
    effects: {(at plane1 city1): 0.974, (at plane1 city0): 0.974, (fuel-level plane1 fl4): 0.966,
      (fuel-level plane1 fl6): 0.966}
  (fly plane1 city1 city0 fl5 fl0):
    success: 0.978
    effects: {(at plane1 city1): 0.954, (at plane1 city0): 0.954, (fuel-level plane1 fl5): 0.968,
      (fuel-level plane1 fl0): 0.968}
  (fly plane1 city1 city0 fl5 fl1):
    success: 0.952
    effects: {(at plane1 city1): 0.981, (at plane1 city0): 0.981, (fuel-level plane1 fl5): 0.998,
      (fuel-level plane1 fl1): 0.998}
  (fly plane1 city1 city0 fl5 fl2):
    success: 0.963
    effects: {(at plane1 city1): 0.971, (at plane1 city0): 0.971, (fuel-level plane1 fl5): 0.997,
      (fuel-level plane1 fl2): 0.997}
  (fly plane1 city1 city0 fl5 fl3):
    success: 0.92
    effects: {(at plane1 city1): 0.996, (at plane1 city0): 0.996, (fuel-level plane1 fl5): 0.989,
      (fuel-level plane1 fl3): 0.989}
  (fly plane1 city1 city0 fl5 fl4):
    success: 0.917
    effects: {(at plane1 city1): 0.992, (at plane1 city0): 0.992, (fuel-level plane1 fl5): 0.993,
      (fuel-level plane1 fl4): 0.993}
  (fly plane1 city1 city0 fl5 fl5):
    success: 0.957
    effects: {(at plane1 city1): 0.963, (at plane1 city0): 0.963, (fuel-level plane1 fl5): 0.973}
  (fly plane1 city1 city0 fl5 fl6):
    success: 0.97
    effects: {(at plane1 city1): 0.974, (at plane1 city0): 0.974, (fuel-level plane1 fl5): 0.984,
      (fuel-level plane1 fl6): 0.984}
  (fly plane1 city1 city0 fl6 fl0):
    success: 0.937
    effects: {(at plane1 city1): 0.982, (at plane1 city0): 0.982, (fuel-level plane1 fl6): 0.954,
      (fuel-level plane1 fl0): 0.954}
  (fly plane1 city1 city0 fl6 fl1):
    success: 0.903
    effects: {(at plane1 city1): 0.982, (at plane1 city0): 0.982, (fuel-level plane1 fl6): 0.961,
      (fuel-level plane1 fl1): 0.961}
  (fly plane1 city1 city0 fl6 fl2):
    success: 0.902
    effects: {(at plane1 city1): 0.989, (at plane1 city0): 0.989, (fuel-level plane1 fl6): 0.978,
      (fuel-level plane1 fl2): 0.978}
  (fly plane1 city1 city0 fl6 fl3):
    success: 0.972
    effects: {(at plane1 city1): 0.99, (at plane1 city0): 0.99, (fuel-level plane1 fl6): 0.96,
      (fuel-level plane1 fl3): 0.96}
  (fly plane1 city1 city0 fl6 fl4):
    success: 0.956
    effects: {(at plane1 city1): 0.984, (at plane1 city0): 0.984, (fuel-level plane1 fl6): 0.992,
      (fuel-level plane1 fl4): 0.992}
  (fly plane1 city1 city0 fl6 fl5):
    success: 0.972
    effects: {(at plane1 city1): 0.988, (at plane1 city0): 0.988, (fuel-level plane1 fl6): 0.993,
      (fuel-level plane1 fl5): 0.993}
  (fly plane1 city1 city0 fl6 fl6):
    success: 0.975
    effects: {(at plane1 city1): 0.982, (at plane1 city0): 0.982, (fuel-level plane1 fl6): 0.971}
  (fly plane1 city1 city1 fl0 fl0):
    success: 0.926
    effects: {(at plane1 city1): 0.956, (fuel-level plane1 fl0): 0.954}
  (fly plane1 city1 city1 fl0 fl1):
    success: 0.902
    effects: {(at plane1 city1): 0.971, (fuel-level plane1 fl0): 0.99, (fuel-level plane1 fl1): 0.99}
  (fly plane1 city1 city1 fl0 fl2):
    success: 0.986
    effects: {(at plane1 city1): 0.955, (fuel-level plane1 fl0): 0.998, (fuel-level plane1 fl2): 0.998}
  (fly plane1 city1 city1 fl0 fl3):
    success: 0.928
    effects: {(at plane1 city1): 0.998, (fuel-level plane1 fl0): 0.975, (fuel-level plane1 fl3): 0.975}
  (fly plane1 city1 city1 fl0 fl4):
    success: 0.964
    effects: {(at plane1 city1): 0.959, (fuel-level plane1 fl0): 0.962, (fuel-level plane1 fl4): 0.962}
  (fly plane1 city1 city1 fl0 fl5):
    success: 0.903
    effects: {(at plane1 city1): 0.977, (fuel-level plane1 fl0): 0.998, (fuel-level plane1 fl5): 0.998}
  (fly plane1 city1 city1 fl0 fl6):
    success: 0.947
    effects: {(at plane1 city1): 0.996, (fuel-level plane1 fl0): 0.989, (fuel-level plane1 fl6): 0.989}
  (fly plane1 city1 city1 fl1 fl0):
    success: 0.975
    effects: {(at plane1 city1): 0.997, (fuel-level plane1 fl1): 0.99, (fuel-level plane1 fl0): 0.99}
  (fly plane1 city1 city1 fl1 fl1):
    success: 0.939
    effects: {(at plane1 city1): 0.955, (fuel-level plane1 fl1): 0.983}
  (fly plane1 city1 city1 fl1 fl2):
    success: 0.943
    effects: {(at plane1 city1): 0.963, (fuel-level plane1 fl1): 0.995, (fuel-level plane1 fl2): 0.995}
  (fly plane1 city1 city1 fl1 fl3):
    success: 0.914
    effects: {(at plane1 city1): 0.975, (fuel-level plane1 fl1): 0.964, (fuel-level plane1 fl3): 0.964}
  (fly plane1 city1 city1 fl1 fl4):
    success: 0.935
    effects: {(at plane1 city1): 0.967, (fuel-level plane1 fl1): 0.993, (fuel-level plane1 fl4): 0.993}
  (fly plane1 city1 city1 fl1 fl5):
    success: 0.901
    effects: {(fuel-level plane1 fl1): 0.953, (fuel-level plane1 fl5): 0.953}
  (fly plane1 city1 city1 fl1 fl6):
    success: 0.98
    effects: {(at plane1 city1): 0.96, (fuel-level plane1 fl1): 0.966, (fuel-level plane1 fl6): 0.966}
  (fly plane1 city1 city1 fl2 fl0):
    success: 0.958
    effects: {(at plane1 city1): 0.984}
  (fly plane1 city1 city1 fl2 fl1):
    success: 0.937
    effects: {(at plane1 city1): 0.987, (fuel-level plane1 fl2): 0.953, (fuel-level plane1 fl1): 0.953}
  (fly plane1 city1 city1 fl2 fl2):
    success: 0.91
    effects: {(at plane1 city1): 0.951, (fuel-level plane1 fl2): 0.995}
  (fly plane1 city1 city1 fl2 fl3):
    success: 0.981
    effects: {(at plane1 city1): 0.985, (fuel-level plane1 fl2): 0.996, (fuel-level plane1 fl3): 0.996}
  (fly plane1 city1 city1 fl2 fl4):
    success: 0.964
    effects: {(at plane1 city1): 0.985, (fuel-level plane1 fl2): 0.976, (fuel-level plane1 fl4): 0.976}
  (fly plane1 city1 city1 fl2 fl5):
    success: 0.976
    effects: {(at plane1 city1): 0.978, (fuel-level plane1 fl2): 0.958, (fuel-level plane1 fl5): 0.958}
  (fly plane1 city1 city1 fl2 fl6):
    success: 0.927
    effects: {(at plane1 city1): 0.978, (fuel-level plane1 fl2): 0.976, (fuel-level plane1 fl6): 0.976}
  (fly plane1 city1 city1 fl3 fl0):
    success: 0.972
    effects: {(at plane1 city1): 0.994, (fuel-level plane1 fl3): 0.959, (fuel-level plane1 fl0): 0.959}
  (fly plane1 city1 city1 fl3 fl1):
    success: 0.945
    effects: {(at plane1 city1): 0.975, (fuel-level plane1 fl3): 0.952, (fuel-level plane1 fl1): 0.952}
  (fly plane1 city1 city1 fl3 fl2):
    success: 0.986
    effects: {(at plane1 city1): 0.966, (fuel-level plane1 fl3): 0.998, (fuel-level plane1 fl2): 0.998}
  (fly plane1 city1 city1 fl3 fl3):
    success: 0.961
    effects: {(at plane1 city1): 0.995, (fuel-level plane1 fl3): 0.976}
  (fly plane1 city1 city1 fl3 fl4):
    success: 0.977
    effects: {(at plane1 city1): 0.956, (fuel-level plane1 fl3): 0.984, (fuel-level plane1 fl4): 0.984}
  (fly plane1 city1 city1 fl3 fl5):
    success: 0.951
    effects: {(at plane1 city1): 0.966, (fuel-level plane1 fl3): 0.976, (fuel-level plane1 fl5): 0.976}
  (fly plane1 city1 city1 fl3 fl6):
    success: 0.925
    effects: {(at plane1 city1): 0.988, (fuel-level plane1 fl3): 0.991, (fuel-level plane1 fl6): 0.991}
  (fly plane1 city1 city1 fl4 fl0):
    success: 0.91
    effects: {(at plane1 city1): 0.987, (fuel-level plane1 fl4): 0.976, (fuel-level plane1 fl0): 0.976}
  (fly plane1 city1 city1 fl4 fl1):
    success: 0.924
    effects: {(at plane1 city1): 0.976, (fuel-level plane1 fl4): 0.958, (fuel-level plane1 fl1): 0.958}
  (fly plane1 city1 city1 fl4 fl2):
    success: 0.956
    effects: {(at plane1 city1): 0.973, (fuel-level plane1 fl4): 0.99, (fuel-level plane1 fl2): 0.99}
  (fly plane1 city1 city1 fl4 fl3):
    success: 0.96
    effects: {(at plane1 city1): 0.974, (fuel-level plane1 fl4): 0.992, (fuel-level plane1 fl3): 0.992}
  (fly plane1 city1 city1 fl4 fl4):
    success: 0.978
    effects: {(at plane1 city1): 0.975, (fuel-level plane1 fl4): 0.967}
  (fly plane1 city1 city1 fl4 fl5):
    success: 0.944
    effects: {(at plane1 city1): 0.975, (fuel-level plane1 fl4): 0.953, (fuel-level plane1 fl5): 0.953}
  (fly plane1 city1 city1 fl4 fl6):
    success: 0.951
    effects: {(at plane1 city1): 0.976, (fuel-level plane1 fl4): 0.951, (fuel-level plane1 fl6): 0.951}
  (fly plane1 city1 city1 fl5 fl0):
    success: 0.918
    effects: {(at plane1 city1): 0.978, (fuel-level plane1 fl5): 0.996, (fuel-level plane1 fl0): 0.996}
  (fly plane1 city1 city1 fl5 fl1):
    success: 0.914
    effects: {(at plane1 city1): 0.96, (fuel-level plane1 fl5): 0.985, (fuel-level plane1 fl1): 0.985}
  (fly plane1 city1 city1 fl5 fl2):
    success: 0.94
    effects: {(at plane1 city1): 0.97, (fuel-level plane1 fl5): 0.982, (fuel-level plane1 fl2): 0.982}
  (fly plane1 city1 city1 fl5 fl3):
    success: 0.973
    effects: {(at plane1 city1): 0.975, (fuel-level plane1 fl5): 0.986, (fuel-level plane1 fl3): 0.986}
  (fly plane1 city1 city1 fl5 fl4):
    success: 0.976
    effects: {(at plane1 city1): 0.999, (fuel-level plane1 fl5): 0.979, (fuel-level plane1 fl4): 0.979}
  (fly plane1 city1 city1 fl5 fl5):
    success: 0.927
    effects: {(at plane1 city1): 0.983, (fuel-level plane1 fl5): 0.978}
  (fly plane1 city1 city1 fl5 fl6):
    success: 0.959
    effects: {(at plane1 city1): 0.999, (fuel-level plane1 fl5): 0.954, (fuel-level plane1 fl6): 0.954}
  (fly plane1 city1 city1 fl6 fl0):
    success: 0.982
    effects: {(at plane1 city1): 0.984, (fuel-level plane1 fl6): 0.952, (fuel-level plane1 fl0): 0.952}
  (fly plane1 city1 city1 fl6 fl1):
    success: 0.963
    effects: {(at plane1 city1): 0.956, (fuel-level plane1 fl6): 0.951, (fuel-level plane1 fl1): 0.951}
  (fly plane1 city1 city1 fl6 fl2):
    success: 0.947
    effects: {(at plane1 city1): 0.985, (fuel-level plane1 fl6): 0.95, (fuel-level plane1 fl2): 0.95}
  (fly plane1 city1 city1 fl6 fl3):
    success: 0.921
    effects: {(at plane1 city1): 0.97, (fuel-level plane1 fl6): 0.979, (fuel-level plane1 fl3): 0.979}
  (fly plane1 city1 city1 fl6 fl4):
    success: 0.929
    effects: {(at plane1 city1): 0.974, (fuel-level plane1 fl6): 0.973, (fuel-level plane1 fl4): 0.973}
  (fly plane1 city1 city1 fl6 fl5):
    success: 0.941
    effects: {(at plane1 city1): 0.985, (fuel-level plane1 fl6): 0.992, (fuel-level plane1 fl5): 0.992}
  (fly plane1 city1 city1 fl6 fl6):
    success: 0.98
    effects: {(at plane1 city1): 0.984, (fuel-level plane1 fl6): 0.988}
  (fly plane1 city1 city2 fl0 fl0):
    success: 0.982
    effects: {(at plane1 city1): 0.971, (at plane1 city2): 0.971, (fuel-level plane1 fl0): 0.977}
  (fly plane1 city1 city2 fl0 fl1):
    success: 0.939
    effects: {(at plane1 city1): 0.996, (at plane1 city2): 0.996, (fuel-level plane1 fl0): 0.958,
      (fuel-level plane1 fl1): 0.958}
  (fly plane1 city1 city2 fl0 fl2):
    success: 0.971
    effects: {(at plane1 city1): 0.963, (at plane1 city2): 0.963, (fuel-level plane1 fl0): 0.97,
      (fuel-level plane1 fl2): 0.97}
  (fly plane1 city1 city2 fl0 fl3):
    success: 0.921
    effects: {(at plane1 city1): 0.955, (at plane1 city2): 0.955, (fuel-level plane1 fl0): 0.953,
      (fuel-level plane1 fl3): 0.953}
  (fly plane1 city1 city2 fl0 fl4):
    success: 0.966
    effects: {(at plane1 city1): 0.984, (at plane1 city2): 0.984, (fuel-level plane1 fl0): 0.975,
      (fuel-level plane1 fl4): 0.975}
  (fly plane1 city1 city2 fl0 fl5):
    success: 0.942
    effects: {(at plane1 city1): 0.979, (at plane1 city2): 0.979, (fuel-level plane1 fl0): 0.998,
      (fuel-level plane1 fl5): 0.998}
  (fly plane1 city1 city2 fl0 fl6):
    success: 0.94
    effects: {(at plane1 city1): 0.963, (at plane1 city2): 0.963, (fuel-level plane1 fl0): 0.984,
      (fuel-level plane1 fl6): 0.984}
  (fly plane1 city1 city2 fl1 fl0):
    success: 0.988
    effects: {(at plane1 city1): 0.991, (at plane1 city2): 0.991, (fuel-level plane1 fl1): 0.976,
      (fuel-level plane1 fl0): 0.976}
  (fly plane1 city1 city2 fl1 fl1):
    success: 0.924
    effects: {(at plane1 city1): 0.968, (at plane1 city2): 0.968, (fuel-level plane1 fl1): 0.992}
  (fly plane1 city1 city2 fl1 fl2):
    success: 0.938
    effects: {(at plane1 city1): 0.974, (at plane1 city2): 0.974, (fuel-level plane1 fl1): 0.977,
      (fuel-level plane1 fl2): 0.977}
  (fly plane1 city1 city2 fl1 fl3):
    success: 0.915
    effects: {(at plane1 city1): 0.986, (at plane1 city2): 0.986, (fuel-level plane1 fl1): 0.982,
      (fuel-level plane1 fl3): 0.982}
  (fly plane1 city1 city2 fl1 fl4):
    success: 0.917
    effects: {(at plane1 city1): 0.999, (at plane1 city2): 0.999, (fuel-level plane1 fl1): 0.983,
      (fuel-level plane1 fl4): 0.983}
  (fly plane1 city1 city2 fl1 fl5):
    success: 0.93
    effects: {(at plane1 city1): 0.987, (at plane1 city2): 0.987, (fuel-level plane1 fl1): 0.954,
      (fuel-level plane1 fl5): 0.954}
  (fly plane1 city1 city2 fl1 fl6):
    success: 0.905
    effects: {(at plane1 city1): 0.972, (at plane1 city2): 0.972, (fuel-level plane1 fl1): 0.991,
      (fuel-level plane1 fl6): 0.991}
  (fly plane1 city1 city2 fl2 fl0):
    success: 0.983
    effects: {(at plane1 city1): 0.994, (at plane1 city2): 0.994, (fuel-level plane1 fl2): 0.963,
      (fuel-level plane1 fl0): 0.963}
  (fly plane1 city1 city2 fl2 fl1):
    success: 0.986
    effects: {(at plane1 city1): 0.986, (at plane1 city2): 0.986, (fuel-level plane1 fl2): 0.979,
      (fuel-level plane1 fl1): 0.979}
  (fly plane1 city1 city2 fl2 fl2):
    success: 0.907
    effects: {(at plane1 city1): 0.986, (at plane1 city2): 0.986, (fuel-level plane1 fl2): 0.999}
  (fly plane1 city1 city2 fl2 fl3):
    success: 0.98
    effects: {(at plane1 city1): 0.997, (at plane1 city2): 0.997, (fuel-level plane1 fl2): 0.982,
      (fuel-level plane1 fl3): 0.982}
  (fly plane1 city1 city2 fl2 fl4):
    success: 0.902
    effects: {(at plane1 city1): 0.966, (at plane1 city2): 0.966, (fuel-level plane1 fl2): 0.977,
      (fuel-level plane1 fl4): 0.977}
  (fly plane1 city1 city2 fl2 fl5):
    success: 0.951
    effects: {(at plane1 city1): 0.981, (at plane1 city2): 0.981, (fuel-level plane1 fl2): 0.962,
      (fuel-level plane1 fl5): 0.962}
  (fly plane1 city1 city2 fl2 fl6):
    success: 0.939
    effects: {(at plane1 city1): 0.962, (at plane1 city2): 0.962, (fuel-level plane1 fl2): 0.984,
      (fuel-level plane1 fl6): 0.984}
  (fly plane1 city1 city2 fl3 fl0):
    success: 0.904
    effects: {(at plane1 city1): 0.983, (at plane1 city2): 0.983, (fuel-level plane1 fl3): 0.972,
      (fuel-level plane1 fl0): 0.972}
  (fly plane1 city1 city2 fl3 fl1):
    success: 0.949
    effects: {(at plane1 city1): 0.961, (at plane1 city2): 0.961, (fuel-level plane1 fl3): 0.99,
      (fuel-level plane1 fl1): 0.99}
  (fly plane1 city1 city2 fl3 fl2):
    success: 0.938
    effects: {(at plane1 city1): 0.955, (at plane1 city2): 0.955, (fuel-level plane1 fl3): 0.959,
      (fuel-level plane1 fl2): 0.959}
  (fly plane1 city1 city2 fl3 fl3):
    success: 0.933
    effects: {(at plane1 city1): 0.965, (at plane1 city2): 0.965, (fuel-level plane1 fl3): 0.99}
  (fly plane1 city1 city2 fl3 fl4):
    success: 0.944
    effects: {(at plane1 city1): 0.968, (at plane1 city2): 0.968, (fuel-level plane1 fl3): 0.965,
      (fuel-level plane1 fl4): 0.965}
  (fly plane1 city1 city2 fl3 fl5):
    success: 0.974
    effects: {(at plane1 city1): 0.981, (at plane1 city2): 0.981, (fuel-level plane1 fl3): 0.995,
      (fuel-level plane1 fl5): 0.995}
  (fly plane1 city1 city2 fl3 fl6):
    success: 0.94
    effects: {(at plane1 city1): 0.993, (at plane1 city2): 0.993, (fuel-level plane1 fl3): 0.989,
      (fuel-level plane1 fl6): 0.989}
  (fly plane1 city1 city2 fl4 fl0):
    success: 0.967
    effects: {(at plane1 city1): 0.962, (at plane1 city2): 0.962, (fuel-level plane1 fl4): 0.951,
      (fuel-level plane1 fl0): 0.951}
  (fly plane1 city1 city2 fl4 fl1):
    success: 0.951
    effects: {(at plane1 city1): 0.97, (at plane1 city2): 0.97, (fuel-level plane1 fl4): 0.999,
      (fuel-level plane1 fl1): 0.999}
  (fly plane1 city1 city2 fl4 fl2):
    success: 0.93
    effects: {(fuel-level plane1 fl4): 0.985, (fuel-level plane1 fl2): 0.985}
  (fly plane1 city1 city2 fl4 fl3):
    success: 0.983
    effects: {(at plane1 city1): 0.966, (at plane1 city2): 0.966, (fuel-level plane1 fl4): 0.999,
      (fuel-level plane1 fl3): 0.999}
  (fly plane1 city1 city2 fl4 fl4):
    success: 0.948
    effects: {(at plane1 city1): 0.953, (at plane1 city2): 0.953, (fuel-level plane1 fl4): 0.984}
  (fly plane1 city1 city2 fl4 fl5):
    success: 0.929
    effects: {(at plane1 city1): 0.994, (at plane1 city2): 0.994, (fuel-level plane1 fl4): 0.975,
      (fuel-level plane1 fl5): 0.975}
  (fly plane1 city1 city2 fl4 fl6):
    success: 0.938
    effects: {(at plane1 city1): 0.97, (at plane1 city2): 0.97, (fuel-level plane1 fl4): 0.964,
      (fuel-level plane1 fl6): 0.964}
  (fly plane1 city1 city2 fl5 fl0):
    success: 0.983
    effects: {(at plane1 city1): 0.98, (at plane1 city2): 0.98, (fuel-level plane1 fl5): 0.98,
      (fuel-level plane1 fl0): 0.98}
  (fly plane1 city1 city2 fl5 fl1):
    success: 0.97
    effects: {(at plane1 city1): 0.951, (at plane1 city2): 0.951, (fuel-level plane1 fl5): 0.952,
      (fuel-level plane1 fl1): 0.952}
  (fly plane1 city1 city2 fl5 fl2):
    success: 0.915
    effects: {(at plane1 city1): 0.957, (at plane1 city2): 0.957, (fuel-level plane1 fl5): 0.957,
      (fuel-level plane1 fl2): 0.957}
  (fly plane1 city1 city2 fl5 fl3):
    success: 0.933
    effects: {(at plane1 city1): 0.985, (at plane1 city2): 0.985, (fuel-level plane1 fl5): 0.962,
      (fuel-level plane1 fl3): 0.962}
  (fly plane1 city1 city2 fl5 fl4):
    success: 0.914
    effects: {(at plane1 city1): 0.979, (at plane1 city2): 0.979, (fuel-level plane1 fl5): 0.992,
      (fuel-level plane1 fl4): 0.992}
  (fly plane1 city1 city2 fl5 fl5):
    success: 0.946
    effects: {(at plane1 city1): 0.957, (at plane1 city2): 0.957, (fuel-level plane1 fl5): 0.996}
  (fly plane1 city1 city2 fl5 fl6):
    success: 0.988
    effects: {(at plane1 city1): 0.963, (at plane1 city2): 0.963, (fuel-level plane1 fl5): 0.972,
      (fuel-level plane1 fl6): 0.972}
  (fly plane1 city1 city2 fl6 fl0):
    success: 0.916
    effects: {(at plane1 city1): 0.951, (at plane1 city2): 0.951, (fuel-level plane1 fl6): 0.973,
      (fuel-level plane1 fl0): 0.973}
  (fly plane1 city1 city2 fl6 fl1):
    success: 0.99
    effects: {(at plane1 city1): 0.976, (at plane1 city2): 0.976, (fuel-level plane1 fl6): 0.954,
      (fuel-level plane1 fl1): 0.954}
  (fly plane1 city1 city2 fl6 fl2):
    success: 0.937
    effects: {(at plane1 city1): 0.984, (at plane1 city2): 0.984, (fuel-level plane1 fl6): 0.959,
      (fuel-level plane1 fl2): 0.959}
  (fly plane1 city1 city2 fl6 fl3):
    success: 0.979
    effects: {(at plane1 city1): 0.988, (at plane1 city2): 0.988, (fuel-level plane1 fl6): 0.984,
      (fuel-level plane1 fl3): 0.984}
  (fly plane1 city1 city2 fl6 fl4):
    success: 0.971
    effects: {(at plane1 city1): 0.979, (at plane1 city2): 0.979, (fuel-level plane1 fl6): 0.99,
      (fuel-level plane1 fl4): 0.99}
  (fly plane1 city1 city2 fl6 fl5):
    success: 0.989
    effects: {(at plane1 city1): 0.994, (at plane1 city2): 0.994, (fuel-level plane1 fl6): 0.962,
      (fuel-level plane1 fl5): 0.962}
  (fly plane1 city1 city2 fl6 fl6):
    success: 0.948
    effects: {(at plane1 city1): 0.998, (at plane1 city2): 0.998, (fuel-level plane1 fl6): 0.973}
  (fly plane1 city2 city0 fl0 fl0):
    success: 0.959
    effects: {(at plane1 city2): 0.96, (at plane1 city0): 0.96, (fuel-level plane1 fl0): 0.971}
  (fly plane1 city2 city0 fl0 fl1):
    success: 0.925
    effects: {(at plane1 city2): 0.96, (at plane1 city0): 0.96, (fuel-level plane1 fl0): 0.972,
      (fuel-level plane1 fl1): 0.972}
  (fly plane1 city2 city0 fl0 fl2):
    success: 0.931
    effects: {(at plane1 city2): 0.975, (at plane1 city0): 0.975, (fuel-level plane1 fl0): 0.974,
      (fuel-level plane1 fl2): 0.974}
  (fly plane1 city2 city0 fl0 fl3):
    success: 0.98
    effects: {(at plane1 city2): 0.969, (at plane1 city0): 0.969, (fuel-level plane1 fl0): 0.959,
      (fuel-level plane1 fl3): 0.959}
  (fly plane1 city2 city0 fl0 fl4):
    success: 0.92
    effects: {(at plane1 city2): 0.955, (at plane1 city0): 0.955, (fuel-level plane1 fl0): 0.969,
      (fuel-level plane1 fl4): 0.969}
  (fly plane1 city2 city0 fl0 fl5):
    success: 0.917
    effects: {(at plane1 city2): 0.998, (at plane1 city0): 0.998, (fuel-level plane1 fl0): 0.964,
      (fuel-level plane1 fl5): 0.964}
  (fly plane1 city2 city0 fl0 fl6):
    success: 0.932
    effects: {(at plane1 city2): 0.994, (at plane1 city0): 0.994, (fuel-level plane1 fl0): 0.991,
      (fuel-level plane1 fl6): 0.991}
  (fly plane1 city2 city0 fl1 fl0):
    success: 0.934
    effects: {(at plane1 city2): 0.955, (at plane1 city0): 0.955, (fuel-level plane1 fl1): 0.981,
      (fuel-level plane1 fl0): 0.981}
  (fly plane1 city2 city0 fl1 fl1):
    success: 0.911
    effects: {(at plane1 city2): 0.982, (at plane1 city0): 0.982, (fuel-level plane1 fl1): 0.998}
  (fly plane1 city2 city0 fl1 fl2):
    success: 0.915
    effects: {(at plane1 city2): 0.973, (at plane1 city0): 0.973, (fuel-level plane1 fl1): 0.955,
      (fuel-level plane1 fl2): 0.955}
  (fly plane1 city2 city0 fl1 fl3):
    success: 0.938
    effects: {(at plane1 city2): 0.965, (at plane1 city0): 0.965, (fuel-level plane1 fl1): 0.966,
      (fuel-level plane1 fl3): 0.966}
  (fly plane1 city2 city0 fl1 fl4):
    success: 0.933
    effects: {(at plane1 city2): 0.991, (at plane1 city0): 0.991, (fuel-level plane1 fl1): 0.952,
      (fuel-level plane1 fl4): 0.952}
  (fly plane1 city2 city0 fl1 fl5):
    success: 0.982
    effects: {(at plane1 city2): 0.983, (at plane1 city0): 0.983, (fuel-level plane1 fl1): 0.953,
      (fuel-level plane1 fl5): 0.953}
  (fly plane1 city2 city0 fl1 fl6):
    success: 0.937
    effects: {(at plane1 city2): 0.976, (at plane1 city0): 0.976, (fuel-level plane1 fl1): 0.983,
      (fuel-level plane1 fl6): 0.983}
  (fly plane1 city2 city0 fl2 fl0):
    success: 0.955
    effects: {(at plane1 city2): 0.958, (at plane1 city0): 0.958, (fuel-level plane1 fl2): 0.97,
      (fuel-level plane1 fl0): 0.97}
  (fly plane1 city2 city0 fl2 fl1):
    success: 0.989
    effects: {(at plane1 city2): 0.961, (at plane1 city0): 0.961, (fuel-level plane1 fl2): 0.98,
      (fuel-level plane1 fl1): 0.98}
  (fly plane1 city2 city0 fl2 fl2):
    success: 0.973
    effects: {(at plane1 city2): 0.996, (at plane1 city0): 0.996, (fuel-level plane1 fl2): 0.972}
  (fly plane1 city2 city0 fl2 fl3):
    success: 0.969
    effects: {(at plane1 city2): 0.956, (at plane1 city0): 0.956, (fuel-level plane1 fl2): 0.963,
      (fuel-level plane1 fl3): 0.963}
  (fly plane1 city2 city0 fl2 fl4):
    success: 0.903
    effects: {(at plane1 city2): 0.961, (at plane1 city0): 0.961, (fuel-level plane1 fl2): 0.972,
      (fuel-level plane1 fl4): 0.972}
  (fly plane1 city2 city0 fl2 fl5):
    success: 0.96
    effects: {(at plane1 city2): 0.993, (at plane1 city0): 0.993, (fuel-level plane1 fl2): 0.961,
      (fuel-level plane1 fl5): 0.961}
  (fly plane1 city2 city0 fl2 fl6):
    success: 0.913
    effects: {(at plane1 city2): 0.973, (at plane1 city0): 0.973, (fuel-level plane1 fl2): 0.964,
      (fuel-level plane1 fl6): 0.964}
  (fly plane1 city2 city0 fl3 fl0):
    success: 0.984
    effects: {(at plane1 city2): 0.987, (at plane1 city0): 0.987, (fuel-level plane1 fl3): 0.97,
      (fuel-level plane1 fl0): 0.97}
  (fly plane1 city2 city0 fl3 fl1):
    success: 0.937
    effects: {(at plane1 city2): 0.989, (at plane1 city0): 0.989, (fuel-level plane1 fl3): 0.996,
      (fuel-level plane1 fl1): 0.996}
  (fly plane1 city2 city0 fl3 fl2):
    success: 0.949
    effects: {(at plane1 city2): 0.962, (at plane1 city0): 0.962, (fuel-level plane1 fl3): 0.955,
      (fuel-level plane1 fl2): 0.955}
  (fly plane1 city2 city0 fl3 fl3):
    success: 0.966
    effects: {(at plane1 city2): 0.994, (at plane1 city0): 0.994, (fuel-level plane1 fl3): 0.962}
  (fly plane1 city2 city0 fl3 fl4):
    success: 0.931
    effects: {(at plane1 city2): 0.985, (at plane1 city0): 0.985, (fuel-level plane1 fl3): 0.989,
      (fuel-level plane1 fl4): 0.989}
  (fly plane1 city2 city0 fl3 fl5):
    success: 0.949
    effects: {(at plane1 city2): 0.989, (at plane1 city0): 0.989, (fuel-level plane1 fl3): 0.979,
      (fuel-level plane1 fl5): 0.979}
  (fly plane1 city2 city0 fl3 fl6):
    success: 0.91
    effects: {(at plane1 city2): 0.966, (at plane1 city0): 0.966, (fuel-level plane1 fl3): 0.956,
      (fuel-level plane1 fl6): 0.956}
  (fly plane1 city2 city0 fl4 fl0):
    success: 0.937
    effects: {(at plane1 city2): 0.999, (at plane1 city0): 0.999, (fuel-level plane1 fl4): 0.959,
      (fuel-level plane1 fl0): 0.959}
  (fly plane1 city2 city0 fl4 fl1):
    success: 0.98
    effects: {(at plane1 city2): 0.961, (at plane1 city0): 0.961, (fuel-level plane1 fl4): 0.976,
      (fuel-level plane1 fl1): 0.976}
  (fly plane1 city2 city0 fl4 fl2):
    success: 0.922
    effects: {(at plane1 city2): 0.991, (at plane1 city0): 0.991, (fuel-level plane1 fl4): 0.992,
      (fuel-level plane1 fl2): 0.992}
  (fly plane1 city2 city0 fl4 fl3):
    success: 0.911
    effects: {(at plane1 city2): 0.995, (at plane1 city0): 0.995, (fuel-level plane1 fl4): 0.997,
      (fuel-level plane1 fl3): 0.997}
  (fly plane1 city2 city0 fl4 fl4):
    success: 0.979
    effects: {(at plane1 city2): 0.958, (at plane1 city0): 0.958, (fuel-level plane1 fl4): 0.994}
  (fly plane1 city2 city0 fl4 fl5):
    success: 0.95
    effects: {(at plane1 city2): 0.976, (at plane1 city0): 0.976, (fuel-level plane1 fl4): 0.954,
      (fuel-level plane1 fl5): 0.954}
  (fly plane1 city2 city0 fl4 fl6):
    success: 0.921
    effects: {(at plane1 city2): 0.982, (at plane1 city0): 0.982, (fuel-level plane1 fl4): 0.954,
      (fuel-level plane1 fl6): 0.954}
  (fly plane1 city2 city0 fl5 fl0):
    success: 0.932
    effects: {(at plane1 city2): 0.99, (at plane1 city0): 0.99, (fuel-level plane1 fl5): 0.975,
      (fuel-level plane1 fl0): 0.975}
  (fly plane1 city2 city0 fl5 fl1):
    success: 0.961
    effects: {(at plane1 city2): 0.993, (at plane1 city0): 0.993, (fuel-level plane1 fl5): 0.972,
      (fuel-level plane1 fl1): 0.972}
  (fly plane1 city2 city0 fl5 fl2):
    success: 0.946
    effects: {(at plane1 city2): 0.979, (at plane1 city0): 0.979, (fuel-level plane1 fl5): 0.966,
      (fuel-level plane1 fl2): 0.966}
  (fly plane1 city2 city0 fl5 fl3):
    success: 0.957
    effects: {(at plane1 city2): 0.981, (at plane1 city0): 0.981, (fuel-level plane1 fl5): 0.962,
      (fuel-level plane1 fl3): 0.962}
  (fly plane1 city2 city0 fl5 fl4):
    success: 0.942
    effects: {(at plane1 city2): 0.955, (at plane1 city0): 0.955, (fuel-level plane1 fl5): 0.984,
      (fuel-level plane1 fl4): 0.984}
  (fly plane1 city2 city0 fl5 fl5):
    success: 0.967
    effects: {(at plane1 city2): 0.952, (at plane1 city0): 0.952, (fuel-level plane1 fl5): 0.982}
  (fly plane1 city2 city0 fl5 fl6):
    success: 0.965
    effects: {(at plane1 city2): 0.962, (at plane1 city0): 0.962, (fuel-level plane1 fl5): 0.968,
      (fuel-level plane1 fl6): 0.968}
  (fly plane1 city2 city0 fl6 fl0):
    success: 0.97
    effects: {(at plane1 city2): 0.992, (at plane1 city0): 0.992, (fuel-level plane1 fl6): 0.965,
      (fuel-level plane1 fl0): 0.965}
  (fly plane1 city2 city0 fl6 fl1):
    success: 0.987
    effects: {(at plane1 city2): 0.973, (at plane1 city0): 0.973, (fuel-level plane1 fl6): 0.952,
      (fuel-level plane1 fl1): 0.952}
  (fly plane1 city2 city0 fl6 fl2):
    success: 0.972
    effects: {(at plane1 city2): 0.956, (at plane1 city0): 0.956, (fuel-level plane1 fl6): 0.952,
      (fuel-level plane1 fl2): 0.952}
  (fly plane1 city2 city0 fl6 fl3):
    success: 0.988
    effects: {(at plane1 city2): 0.992, (at plane1 city0): 0.992, (fuel-level plane1 fl6): 0.974,
      (fuel-level plane1 fl3): 0.974}
  (fly plane1 city2 city0 fl6 fl4):
    success: 0.974
    effects: {(at plane1 city2): 0.961, (at plane1 city0): 0.961, (fuel-level plane1 fl6): 0.964,
      (fuel-level plane1 fl4): 0.964}
  (fly plane1 city2 city0 fl6 fl5):
    success: 0.935
    effects: {(at plane1 city2): 0.962, (at plane1 city0): 0.962, (fuel-level plane1 fl6): 0.956,
      (fuel-level plane1 fl5): 0.956}
  (fly plane1 city2 city0 fl6 fl6):
    success: 0.957
    effects: {(at plane1 city2): 0.999, (at plane1 city0): 0.999, (fuel-level plane1 fl6): 0.953}
  (fly plane1 city2 city1 fl0 fl0):
    success: 0.939
    effects: {(at plane1 city2): 0.961, (at plane1 city1): 0.961, (fuel-level plane1 fl0): 0.978}
  (fly plane1 city2 city1 fl0 fl1):
    success: 0.932
    effects: {(at plane1 city2): 0.967, (at plane1 city1): 0.967, (fuel-level plane1 fl0): 0.972,
      (fuel-level plane1 fl1): 0.972}
  (fly plane1 city2 city1 fl0 fl2):
    success: 0.923
    effects: {(at plane1 city2): 0.976, (at plane1 city1): 0.976, (fuel-level plane1 fl0): 0.989,
      (fuel-level plane1 fl2): 0.989}
  (fly plane1 city2 city1 fl0 fl3):
    success: 0.911
    effects: {(at plane1 city2): 0.95, (at plane1 city1): 0.95, (fuel-level plane1 fl0): 0.979,
      (fuel-level plane1 fl3): 0.979}
  (fly plane1 city2 city1 fl0 fl4):
    success: 0.938
    effects: {(at plane1 city2): 0.969, (at plane1 city1): 0.969, (fuel-level plane1 fl0): 0.99,
      (fuel-level plane1 fl4): 0.99}
  (fly plane1 city2 city1 fl0 fl5):
    success: 0.929
    effects: {(at plane1 city2): 0.964, (at plane1 city1): 0.964, (fuel-level plane1 fl0): 0.999,
      (fuel-level plane1 fl5): 0.999}
  (fly plane1 city2 city1 fl0 fl6):
    success: 0.988
    effects: {(at plane1 city2): 0.958, (at plane1 city1): 0.958, (fuel-level plane1 fl0): 0.993,
      (fuel-level plane1 fl6): 0.993}
  (fly plane1 city2 city1 fl1 fl0):
    success: 0.911
    effects: {(at plane1 city2): 0.981, (at plane1 city1): 0.981, (fuel-level plane1 fl1): 0.953,
      (fuel-level plane1 fl0): 0.953}
  (fly plane1 city2 city1 fl1 fl1):
    success: 0.923
    effects: {(at plane1 city2): 0.989, (at plane1 city1): 0.989, (fuel-level plane1 fl1): 0.951}
  (fly plane1 city2 city1 fl1 fl2):
    success: 0.957
    effects: {(at plane1 city2): 0.976, (at plane1 city1): 0.976, (fuel-level plane1 fl1): 0.973,
      (fuel-level plane1 fl2): 0.973}
  (fly plane1 city2 city1 fl1 fl3):
    success: 0.912
    effects: {(at plane1 city2): 0.969, (at plane1 city1): 0.969, (fuel-level plane1 fl1): 0.984,
      (fuel-level plane1 fl3): 0.984}
  (fly plane1 city2 city1 fl1 fl4):
    success: 0.912
    effects: {(at plane1 city2): 0.956, (at plane1 city1): 0.956, (fuel-level plane1 fl1): 0.955,
      (fuel-level plane1 fl4): 0.955}
  (fly plane1 city2 city1 fl1 fl5):
    success: 0.94
    effects: {(at plane1 city2): 0.966, (at plane1 city1): 0.966, (fuel-level plane1 fl1): 0.972,
      (fuel-level plane1 fl5): 0.972}
  (fly plane1 city2 city1 fl1 fl6):
    success: 0.966
    effects: {(at plane1 city2): 0.96, (at plane1 city1): 0.96, (fuel-level plane1 fl1): 0.967,
      (fuel-level plane1 fl6): 0.967}
  (fly plane1 city2 city1 fl2 fl0):
    success: 0.976
    effects: {(at plane1 city2): 0.987, (at plane1 city1): 0.987, (fuel-level plane1 fl2): 0.97,
      (fuel-level plane1 fl0): 0.97}
  (fly plane1 city2 city1 fl2 fl1):
    success: 0.979
    effects: {(at plane1 city2): 0.982, (at plane1 city1): 0.982, (fuel-level plane1 fl2): 0.978,
      (fuel-level plane1 fl1): 0.978}
  (fly plane1 city2 city1 fl2 fl2):
    success: 0.942
    effects: {(at plane1 city2): 0.975, (at plane1 city1): 0.975, (fuel-level plane1 fl2): 0.996}
  (fly plane1 city2 city1 fl2 fl3):
    success: 0.932
    effects: {(fuel-level plane1 fl2): 0.996, (fuel-level plane1 fl3): 0.996}
  (fly plane1 city2 city1 fl2 fl4):
    success: 0.92
    effects: {(at plane1 city2): 0.991, (at plane1 city1): 0.991, (fuel-level plane1 fl2): 0.974,
      (fuel-level plane1 fl4): 0.974}
  (fly plane1 city2 city1 fl2 fl5):
    success: 0.915
    effects: {(at plane1 city2): 0.966, (at plane1 city1): 0.966, (fuel-level plane1 fl2): 0.974,
      (fuel-level plane1 fl5): 0.974}
  (fly plane1 city2 city1 fl2 fl6):
    success: 0.95
    effects: {(at plane1 city2): 0.997, (at plane1 city1): 0.997, (fuel-level plane1 fl2): 0.981,
      (fuel-level plane1 fl6): 0.981}
  (fly plane1 city2 city1 fl3 fl0):
    success: 0.96
    effects: {(at plane1 city2): 0.994, (at plane1 city1): 0.994, (fuel-level plane1 fl3): 0.992,
      (fuel-level plane1 fl0): 0.992}
  (fly plane1 city2 city1 fl3 fl1):
    success: 0.951
    effects: {(at plane1 city2): 0.979, (at plane1 city1): 0.979, (fuel-level plane1 fl3): 0.974,
      (fuel-level plane1 fl1): 0.974}
  (fly plane1 city2 city1 fl3 fl2):
    success: 0.987
    effects: {(at plane1 city2): 0.976, (at plane1 city1): 0.976, (fuel-level plane1 fl3): 0.966,
      (fuel-level plane1 fl2): 0.966}
  (fly plane1 city2 city1 fl3 fl3):
    success: 0.968
    effects: {(at plane1 city2): 0.977, (at plane1 city1): 0.977, (fuel-level plane1 fl3): 0.969}
  (fly plane1 city2 city1 fl3 fl4):
    success: 0.932
    effects: {(at plane1 city2): 0.97, (at plane1 city1): 0.97, (fuel-level plane1 fl3): 0.985,
      (fuel-level plane1 fl4): 0.985}
  (fly plane1 city2 city1 fl3 fl5):
    success: 0.92
    effects: {(at plane1 city2): 0.97, (at plane1 city1): 0.97, (fuel-level plane1 fl3): 0.997,
      (fuel-level plane1 fl5): 0.997}
  (fly plane1 city2 city1 fl3 fl6):
    success: 0.981
    effects: {(at plane1 city2): 0.968, (at plane1 city1): 0.968, (fuel-level plane1 fl3): 0.99,
      (fuel-level plane1 fl6): 0.99}
  (fly plane1 city2 city1 fl4 fl0):
    success: 0.961
    effects: {(at plane1 city2): 0.959, (at plane1 city1): 0.959, (fuel-level plane1 fl4): 0.982,
      (fuel-level plane1 fl0): 0.982}
  (fly plane1 city2 city1 fl4 fl1):
    success: 0.98
    effects: {(at plane1 city2): 0.999, (at plane1 city1): 0.999, (fuel-level plane1 fl4): 0.965,
      (fuel-level plane1 fl1): 0.965}
  (fly plane1 city2 city1 fl4 fl2):
    success: 0.984
    effects: {(at plane1 city2): 0.982, (at plane1 city1): 0.982, (fuel-level plane1 fl4): 0.977,
      (fuel-level plane1 fl2): 0.977}
  (fly plane1 city2 city1 fl4 fl3):
    success: 0.953
    effects: {(at plane1 city2): 0.955, (at plane1 city1): 0.955, (fuel-level plane1 fl4): 0.989,
      (fuel-level plane1 fl3): 0.989}
  (fly plane1 city2 city1 fl4 fl4):
    success: 0.933
    effects: {(at plane1 city2): 0.954, (at plane1 city1): 0.954, (fuel-level plane1 fl4): 0.972}
  (fly plane1 city2 city1 fl4 fl5):
    success: 0.982
    effects: {(at plane1 city2): 0.961, (at plane1 city1): 0.961, (fuel-level plane1 fl4): 0.963,
      (fuel-level plane1 fl5): 0.963}
  (fly plane1 city2 city1 fl4 fl6):
    success: 0.917
    effects: {(at plane1 city2): 0.975, (at plane1 city1): 0.975, (fuel-level plane1 fl4): 0.994,
      (fuel-level plane1 fl6): 0.994}
  (fly plane1 city2 city1 fl5 fl0):
    success: 0.954
    effects: {(at plane1 city2): 0.999, (at plane1 city1): 0.999, (fuel-level plane1 fl5): 0.991,
      (fuel-level plane1 fl0): 0.991}
  (fly plane1 city2 city1 fl5 fl1):
    success: 0.978
    effects: {(at plane1 city2): 0.951, (at plane1 city1): 0.951, (fuel-level plane1 fl5): 0.971,
      (fuel-level plane1 fl1): 0.971}
  (fly plane1 city2 city1 fl5 fl2):
    success: 0.926
    effects: {(at plane1 city2): 0.965, (at plane1 city1): 0.965, (fuel-level plane1 fl5): 0.955,
      (fuel-level plane1 fl2): 0.955}
  (fly plane1 city2 city1 fl5 fl3):
    success: 0.951
    effects: {(at plane1 city2): 0.96, (at plane1 city1): 0.96, (fuel-level plane1 fl5): 0.97,
      (fuel-level plane1 fl3): 0.97}
  (fly plane1 city2 city1 fl5 fl4):
    success: 0.964
    effects: {(at plane1 city2): 0.995, (at plane1 city1): 0.995, (fuel-level plane1 fl5): 0.986,
      (fuel-level plane1 fl4): 0.986}
  (fly plane1 city2 city1 fl5 fl5):
    success: 0.988
    effects: {(at plane1 city2): 0.965, (at plane1 city1): 0.965, (fuel-level plane1 fl5): 0.985}
  (fly plane1 city2 city1 fl5 fl6):
    success: 0.952
    effects: {(at plane1 city2): 0.955, (at plane1 city1): 0.955, (fuel-level plane1 fl5): 0.977,
      (fuel-level plane1 fl6): 0.977}
  (fly plane1 city2 city1 fl6 fl0):
    success: 0.95
    effects: {(at plane1 city2): 0.971, (at plane1 city1): 0.971, (fuel-level plane1 fl6): 0.994,
      (fuel-level plane1 fl0): 0.994}
  (fly plane1 city2 city1 fl6 fl1):
    success: 0.981
    effects: {(at plane1 city2): 0.952, (at plane1 city1): 0.952}
  (fly plane1 city2 city1 fl6 fl2):
    success: 0.955
    effects: {(at plane1 city2): 0.959, (at plane1 city1): 0.959, (fuel-level plane1 fl6): 0.963,
      (fuel-level plane1 fl2): 0.963}
  (fly plane1 city2 city1 fl6 fl3):
    success: 0.947
    effects: {(at plane1 city2): 0.952, (at plane1 city1): 0.952, (fuel-level plane1 fl6): 0.978,
      (fuel-level plane1 fl3): 0.978}
  (fly plane1 city2 city1 fl6 fl4):
    success: 0.919
    effects: {(at plane1 city2): 0.993, (at plane1 city1): 0.993, (fuel-level plane1 fl6): 0.985,
      (fuel-level plane1 fl4): 0.985}
  (fly plane1 city2 city1 fl6 fl5):
    success: 0.909
    effects: {(at plane1 city2): 0.986, (at plane1 city1): 0.986, (fuel-level plane1 fl6): 0.999,
      (fuel-level plane1 fl5): 0.999}
  (fly plane1 city2 city1 fl6 fl6):
    success: 0.955
    effects: {(at plane1 city2): 0.957, (at plane1 city1): 0.957, (fuel-level plane1 fl6): 0.954}
  (fly plane1 city2 city2 fl0 fl0):
    success: 0.936
    effects: {(at plane1 city2): 0.998, (fuel-level plane1 fl0): 0.981}
  (fly plane1 city2 city2 fl0 fl1):
    success: 0.944
    effects: {(at plane1 city2): 0.966, (fuel-level plane1 fl0): 0.986, (fuel-level plane1 fl1): 0.986}
  (fly plane1 city2 city2 fl0 fl2):
    success: 0.952
    effects: {(at plane1 city2): 0.997, (fuel-level plane1 fl0): 0.963, (fuel-level plane1 fl2): 0.963}
  (fly plane1 city2 city2 fl0 fl3):
    success: 0.957
    effects: {(at plane1 city2): 0.979, (fuel-level plane1 fl0): 0.965, (fuel-level plane1 fl3): 0.965}
  (fly plane1 city2 city2 fl0 fl4):
    success: 0.955
    effects: {(at plane1 city2): 0.962, (fuel-level plane1 fl0): 0.955, (fuel-level plane1 fl4): 0.955}
  (fly plane1 city2 city2 fl0 fl5):
    success: 0.958
    effects: {(at plane1 city2): 0.964, (fuel-level plane1 fl0): 0.999, (fuel-level plane1 fl5): 0.999}
  (fly plane1 city2 city2 fl0 fl6):
    success: 0.917
    effects: {(at plane1 city2): 0.956, (fuel-level plane1 fl0): 0.968, (fuel-level plane1 fl6): 0.968}
  (fly plane1 city2 city2 fl1 fl0):
    success: 0.924
    effects: {(at plane1 city2): 0.971, (fuel-level plane1 fl1): 0.979, (fuel-level plane1 fl0): 0.979}
  (fly plane1 city2 city2 fl1 fl1):
    success: 0.971
    effects: {(at plane1 city2): 0.964, (fuel-level plane1 fl1): 0.951}
  (fly plane1 city2 city2 fl1 fl2):
    success: 0.951
    effects: {(at plane1 city2): 0.955, (fuel-level plane1 fl1): 0.984, (fuel-level plane1 fl2): 0.984}
  (fly plane1 city2 city2 fl1 fl3):
    success: 0.916
    effects: {(at plane1 city2): 0.984, (fuel-level plane1 fl1): 0.98, (fuel-level plane1 fl3): 0.98}
  (fly plane1 city2 city2 fl1 fl4):
    success: 0.951
    effects: {(at plane1 city2): 0.993, (fuel-level plane1 fl1): 0.98, (fuel-level plane1 fl4): 0.98}
  (fly plane1 city2 city2 fl1 fl5):
    success: 0.939
    effects: {(at plane1 city2): 0.979, (fuel-level plane1 fl1): 0.978, (fuel-level plane1 fl5): 0.978}
  (fly plane1 city2 city2 fl1 fl6):
    success: 0.914
    effects: {(at plane1 city2): 0.953, (fuel-level plane1 fl1): 0.992, (fuel-level plane1 fl6): 0.992}
  (fly plane1 city2 city2 fl2 fl0):
    success: 0.907
    effects: {(at plane1 city2): 0.998, (fuel-level plane1 fl2): 0.97, (fuel-level plane1 fl0): 0.97}
  (fly plane1 city2 city2 fl2 fl1):
    success: 0.944
    effects: {(at plane1 city2): 0.98, (fuel-level plane1 fl2): 0.988, (fuel-level plane1 fl1): 0.988}
  (fly plane1 city2 city2 fl2 fl2):
    success: 0.986
    effects: {(at plane1 city2): 0.988, (fuel-level plane1 fl2): 0.97}
  (fly plane1 city2 city2 fl2 fl3):
    success: 0.952
    effects: {(at plane1 city2): 0.969, (fuel-level plane1 fl2): 0.998, (fuel-level plane1 fl3): 0.998}
  (fly plane1 city2 city2 fl2 fl4):
    success: 0.957
    effects: {(at plane1 city2): 0.997, (fuel-level plane1 fl2): 0.966, (fuel-level plane1 fl4): 0.966}
  (fly plane1 city2 city2 fl2 fl5):
    success: 0.977
    effects: {(at plane1 city2): 0.964}
  (fly plane1 city2 city2 fl2 fl6):
    success: 0.956
    effects: {(at plane1 city2): 0.992, (fuel-level plane1 fl2): 0.981, (fuel-level plane1 fl6): 0.981}
  (fly plane1 city2 city2 fl3 fl0):
    success: 0.915
    effects: {(at plane1 city2): 0.981, (fuel-level plane1 fl3): 0.988, (fuel-level plane1 fl0): 0.988}
  (fly plane1 city2 city2 fl3 fl1):
    success: 0.987
    effects: {(at plane1 city2): 0.994, (fuel-level plane1 fl3): 0.963, (fuel-level plane1 fl1): 0.963}
  (fly plane1 city2 city2 fl3 fl2):
    success: 0.916
    effects: {(at plane1 city2): 0.979, (fuel-level plane1 fl3): 0.971, (fuel-level plane1 fl2): 0.971}
  (fly plane1 city2 city2 fl3 fl3):
    success: 0.969
    effects: {(at plane1 city2): 0.958, (fuel-level plane1 fl3): 0.956}
  (fly plane1 city2 city2 fl3 fl4):
    success: 0.919
    effects: {(at plane1 city2): 0.951, (fuel-level plane1 fl3): 0.988, (fuel-level plane1 fl4): 0.988}
  (fly plane1 city2 city2 fl3 fl5):
    success: 0.978
    effects: {(at plane1 city2): 0.977, (fuel-level plane1 fl3): 0.989, (fuel-level plane1 fl5): 0.989}
  (fly plane1 city2 city2 fl3 fl6):
    success: 0.989
    effects: {(at plane1 city2): 0.998, (fuel-level plane1 fl3): 0.951, (fuel-level plane1 fl6): 0.951}
  (fly plane1 city2 city2 fl4 fl0):
    success: 0.905
    effects: {(at plane1 city2): 0.982, (fuel-level plane1 fl4): 0.975, (fuel-level plane1 fl0): 0.975}
  (fly plane1 city2 city2 fl4 fl1):
    success: 0.977
    effects: {(at plane1 city2): 0.964, (fuel-level plane1 fl4): 0.95, (fuel-level plane1 fl1): 0.95}
  (fly plane1 city2 city2 fl4 fl2):
    success: 0.918
    effects: {(at plane1 city2): 0.99, (fuel-level plane1 fl4): 0.991, (fuel-level plane1 fl2): 0.991}
  (fly plane1 city2 city2 fl4 fl3):
    success: 0.987
    effects: {(at plane1 city2): 0.995, (fuel-level plane1 fl4): 0.999, (fuel-level plane1 fl3): 0.999}
  (fly plane1 city2 city2 fl4 fl4):
    success: 0.939
    effects: {(at plane1 city2): 0.964, (fuel-level plane1 fl4): 0.997}
  (fly plane1 city2 city2 fl4 fl5):
    success: 0.905
    effects: {(at plane1 city2): 0.982, (fuel-level plane1 fl4): 0.974, (fuel-level plane1 fl5): 0.974}
  (fly plane1 city2 city2 fl4 fl6):
    success: 0.958
    effects: {(at plane1 city2): 0.954, (fuel-level plane1 fl4): 0.973, (fuel-level plane1 fl6): 0.973}
  (fly plane1 city2 city2 fl5 fl0):
    success: 0.969
    effects: {(at plane1 city2): 0.973, (fuel-level plane1 fl5): 0.97, (fuel-level plane1 fl0): 0.97}
  (fly plane1 city2 city2 fl5 fl1):
    success: 0.908
    effects: {(at plane1 city2): 0.98, (fuel-level plane1 fl5): 0.998, (fuel-level plane1 fl1): 0.998}
  (fly plane1 city2 city2 fl5 fl2):
    success: 0.906
    effects: {(at plane1 city2): 0.978, (fuel-level plane1 fl5): 0.983, (fuel-level plane1 fl2): 0.983}
  (fly plane1 city2 city2 fl5 fl3):
    success: 0.92
    effects: {(at plane1 city2): 0.964, (fuel-level plane1 fl5): 0.982, (fuel-level plane1 fl3): 0.982}
  (fly plane1 city2 city2 fl5 fl4):
    success: 0.965
    effects: {(at plane1 city2): 0.957, (fuel-level plane1 fl5): 0.97, (fuel-level plane1 fl4): 0.97}
  (fly plane1 city2 city2 fl5 fl5):
    success: 0.961
    effects: {(at plane1 city2): 0.952, (fuel-level plane1 fl5): 0.967}
  (fly plane1 city2 city2 fl5 fl6):
    success: 0.964
    effects: {(at plane1 city2): 0.994, (fuel-level plane1 fl5): 0.998, (fuel-level plane1 fl6): 0.998}
  (fly plane1 city2 city2 fl6 fl0):
    success: 0.98
    effects: {(at plane1 city2): 0.989, (fuel-level plane1 fl6): 0.971, (fuel-level plane1 fl0): 0.971}
  (fly plane1 city2 city2 fl6 fl1):
    success: 0.92
    effects: {(at plane1 city2): 0.994, (fuel-level plane1 fl6): 0.959, (fuel-level plane1 fl1): 0.959}
  (fly plane1 city2 city2 fl6 fl2):
    success: 0.962
    effects: {(at plane1 city2): 0.969, (fuel-level plane1 fl6): 0.986, (fuel-level plane1 fl2): 0.986}
  (fly plane1 city2 city2 fl6 fl3):
    success: 0.924
    effects: {(at plane1 city2): 0.966, (fuel-level plane1 fl6): 0.993, (fuel-level plane1 fl3): 0.993}
  (fly plane1 city2 city2 fl6 fl4):
    success: 0.92
    effects: {(at plane1 city2): 0.998, (fuel-level plane1 fl6): 0.977, (fuel-level plane1 fl4): 0.977}
  (fly plane1 city2 city2 fl6 fl5):
    success: 0.969
    effects: {(at plane1 city2): 0.987, (fuel-level plane1 fl6): 0.954, (fuel-level plane1 fl5): 0.954}
  (fly plane1 city2 city2 fl6 fl6):
    success: 0.943
    effects: {(at plane1 city2): 0.984, (fuel-level plane1 fl6): 0.999}
  (refuel plane1 city0 fl0 fl0):
    success: 0.93
    effects: {(fuel-level plane1 fl0): 0.985}
  (refuel plane1 city0 fl0 fl1):
    success: 0.96
    effects: {(fuel-level plane1 fl1): 0.986, (fuel-level plane1 fl0): 0.986}
  (refuel plane1 city0 fl0 fl2):
    success: 0.926
    effects: {(fuel-level plane1 fl2): 0.998, (fuel-level plane1 fl0): 0.998}
  (refuel plane1 city0 fl0 fl3):
    success: 0.973
    effects: {(fuel-level plane1 fl3): 0.987, (fuel-level plane1 fl0): 0.987}
  (refuel plane1 city0 fl0 fl4):
    success: 0.908
    effects: {(fuel-level plane1 fl4): 0.978, (fuel-level plane1 fl0): 0.978}
  (refuel plane1 city0 fl0 fl5):
    success: 0.902
    effects: {(fuel-level plane1 fl5): 0.963, (fuel-level plane1 fl0): 0.963}
  (refuel plane1 city0 fl0 fl6):
    success: 0.934
    effects: {(fuel-level plane1 fl6): 0.96, (fuel-level plane1 fl0): 0.96}
  (refuel plane1 city0 fl1 fl0):
    success: 0.98
    effects: {(fuel-level plane1 fl0): 0.958, (fuel-level plane1 fl1): 0.958}
  (refuel plane1 city0 fl1 fl1):
    success: 0.961
    effects: {(fuel-level plane1 fl1): 0.993}
  (refuel plane1 city0 fl1 fl2):
    success: 0.929
    effects: {(fuel-level plane1 fl2): 0.977, (fuel-level plane1 fl1): 0.977}
  (refuel plane1 city0 fl1 fl3):
    success: 0.913
    effects: {(fuel-level plane1 fl3): 0.959, (fuel-level plane1 fl1): 0.959}
  (refuel plane1 city0 fl1 fl4):
    success: 0.989
    effects: {(fuel-level plane1 fl4): 0.964, (fuel-level plane1 fl1): 0.964}
  (refuel plane1 city0 fl1 fl5):
    success: 0.922
    effects: {(fuel-level plane1 fl5): 0.994, (fuel-level plane1 fl1): 0.994}
  (refuel plane1 city0 fl1 fl6):
    success: 0.976
    effects: {(fuel-level plane1 fl6): 0.968, (fuel-level plane1 fl1): 0.968}
  (refuel plane1 city0 fl2 fl0):
    success: 0.916
    effects: {(fuel-level plane1 fl0): 0.971, (fuel-level plane1 fl2): 0.971}
  (refuel plane1 city0 fl2 fl1):
    success: 0.92
    effects: {(fuel-level plane1 fl1): 0.981, (fuel-level plane1 fl2): 0.981}
  (refuel plane1 city0 fl2 fl2):
    success: 0.914
    effects: {(fuel-level plane1 fl2): 0.961}
  (refuel plane1 city0 fl2 fl3):
    success: 0.918
    effects: {(fuel-level plane1 fl3): 0.987, (fuel-level plane1 fl2): 0.987}
  (refuel plane1 city0 fl2 fl4):
    success: 0.91
    effects: {(fuel-level plane1 fl4): 0.966, (fuel-level plane1 fl2): 0.966}
  (refuel plane1 city0 fl2 fl5):
    success: 0.985
    effects: {(fuel-level plane1 fl5): 0.963, (fuel-level plane1 fl2): 0.963}
  (refuel plane1 city0 fl2 fl6):
    success: 0.976
    effects: {(fuel-level plane1 fl6): 0.992, (fuel-level plane1 fl2): 0.992}
  (refuel plane1 city0 fl3 fl0):
    success: 0.947
    effects: {(fuel-level plane1 fl0): 0.984, (fuel-level plane1 fl3): 0.984}
  (refuel plane1 city0 fl3 fl1):
    success: 0.91
    effects: {(fuel-level plane1 fl1): 0.972, (fuel-level plane1 fl3): 0.972}
  (refuel plane1 city0 fl3 fl2):
    success: 0.97
    effects: {(fuel-level plane1 fl2): 0.962, (fuel-level plane1 fl3): 0.962}
  (refuel plane1 city0 fl3 fl3):
    success: 0.955
    effects: {(fuel-level plane1 fl3): 0.967}
  (refuel plane1 city0 fl3 fl4):
    success: 0.963
    effects: {(fuel-level plane1 fl4): 0.977, (fuel-level plane1 fl3): 0.977}
  (refuel plane1 city0 fl3 fl5):
    success: 0.947
    effects: {(fuel-level plane1 fl5): 0.995, (fuel-level plane1 fl3): 0.995}
  (refuel plane1 city0 fl3 fl6):
    success: 0.958
    effects: {(fuel-level plane1 fl6): 0.966, (fuel-level plane1 fl3): 0.966}
  (refuel plane1 city0 fl4 fl0):
    success: 0.986
    effects: {(fuel-level plane1 fl0): 0.962, (fuel-level plane1 fl4): 0.962}
  (refuel plane1 city0 fl4 fl1):
    success: 0.948
    effects: {(fuel-level plane1 fl1): 0.971, (fuel-level plane1 fl4): 0.971}
  (refuel plane1 city0 fl4 fl2):
    success: 0.954
    effects: {(fuel-level plane1 fl2): 0.958, (fuel-level plane1 fl4): 0.958}
  (refuel plane1 city0 fl4 fl3):
    success: 0.976
    effects: {(fuel-level plane1 fl3): 0.956, (fuel-level plane1 fl4): 0.956}
  (refuel plane1 city0 fl4 fl4):
    success: 0.99
    effects: {(fuel-level plane1 fl4): 0.971}
  (refuel plane1 city0 fl4 fl5):
    success: 0.976
    effects: {(fuel-level plane1 fl5): 0.959, (fuel-level plane1 fl4): 0.959}
  (refuel plane1 city0 fl4 fl6):
    success: 0.924
    effects: {(fuel-level plane1 fl6): 0.972, (fuel-level plane1 fl4): 0.972}
  (refuel plane1 city0 fl5 fl0):
    success: 0.931
    effects: {(fuel-level plane1 fl0): 0.979, (fuel-level plane1 fl5): 0.979}
  (refuel plane1 city0 fl5 fl1):
    success: 0.94
    effects: {(fuel-level plane1 fl1): 0.95, (fuel-level plane1 fl5): 0.95}
  (refuel plane1 city0 fl5 fl2):
    success: 0.952
    effects: {(fuel-level plane1 fl2): 0.963, (fuel-level plane1 fl5): 0.963}
  (refuel plane1 city0 fl5 fl3):
    success: 0.949
    effects: {(fuel-level plane1 fl3): 0.997, (fuel-level plane1 fl5): 0.997}
  (refuel plane1 city0 fl5 fl4):
    success: 0.92
    effects: {(fuel-level plane1 fl4): 0.957, (fuel-level plane1 fl5): 0.957}
  (refuel plane1 city0 fl5 fl5):
    success: 0.902
    effects: {(fuel-level plane1 fl5): 0.999}
  (refuel plane1 city0 fl5 fl6):
    success: 0.954
    effects: {(fuel-level plane1 fl6): 0.968, (fuel-level plane1 fl5): 0.968}
  (refuel plane1 city0 fl6 fl0):
    success: 0.962
    effects: {(fuel-level plane1 fl0): 0.977, (fuel-level plane1 fl6): 0.977}
  (refuel plane1 city0 fl6 fl1):
    success: 0.988
    effects: {(fuel-level plane1 fl1): 0.99, (fuel-level plane1 fl6): 0.99}
  (refuel plane1 city0 fl6 fl2):
    success: 0.986
    effects: {(fuel-level plane1 fl2): 0.985, (fuel-level plane1 fl6): 0.985}
  (refuel plane1 city0 fl6 fl3):
    success: 0.967
    effects: {(fuel-level plane1 fl3): 0.952, (fuel-level plane1 fl6): 0.952}
  (refuel plane1 city0 fl6 fl4):
    success: 0.924
    effects: {(fuel-level plane1 fl4): 0.971, (fuel-level plane1 fl6): 0.971}
  (refuel plane1 city0 fl6 fl5):
    success: 0.921
    effects: {(fuel-level plane1 fl5): 0.966, (fuel-level plane1 fl6): 0.966}
  (refuel plane1 city0 fl6 fl6):
    success: 0.944
    effects: {(fuel-level plane1 fl6): 0.965}
  (refuel plane1 city1 fl0 fl0):
    success: 0.949
    effects: {(fuel-level plane1 fl0): 0.962}
  (refuel plane1 city1 fl0 fl1):
    success: 0.969
    effects: {(fuel-level plane1 fl1): 0.997, (fuel-level plane1 fl0): 0.997}
  (refuel plane1 city1 fl0 fl2):
    success: 0.923
    effects: {(fuel-level plane1 fl2): 0.98, (fuel-level plane1 fl0): 0.98}
  (refuel plane1 city1 fl0 fl3):
    success: 0.905
    effects: {(fuel-level plane1 fl3): 0.968, (fuel-level plane1 fl0): 0.968}
  (refuel plane1 city1 fl0 fl4):
    success: 0.978
    effects: {(fuel-level plane1 fl4): 0.977, (fuel-level plane1 fl0): 0.977}
  (refuel plane1 city1 fl0 fl5):
    success: 0.964
    effects: {(fuel-level plane1 fl5): 0.979, (fuel-level plane1 fl0): 0.979}
  (refuel plane1 city1 fl0 fl6):
    success: 0.946
    effects: {(fuel-level plane1 fl6): 0.971, (fuel-level plane1 fl0): 0.971}
  (refuel plane1 city1 fl1 fl0):
    success: 0.963
    effects: {(fuel-level plane1 fl0): 0.965, (fuel-level plane1 fl1): 0.965}
  (refuel plane1 city1 fl1 fl1):
    success: 0.903
    effects: {(fuel-level plane1 fl1): 0.984}
  (refuel plane1 city1 fl1 fl2):
    success: 0.914
    effects: {(fuel-level plane1 fl2): 0.996, (fuel-level plane1 fl1): 0.996}
  (refuel plane1 city1 fl1 fl3):
    success: 0.905
    effects: {(fuel-level plane1 fl3): 0.994, (fuel-level plane1 fl1): 0.994}
  (refuel plane1 city1 fl1 fl4):
    success: 0.906
    effects: {(fuel-level plane1 fl4): 0.982, (fuel-level plane1 fl1): 0.982}
  (refuel plane1 city1 fl1 fl5):
    success: 0.932
    effects: {(fuel-level plane1 fl5): 0.992, (fuel-level plane1 fl1): 0.992}
  (refuel plane1 city1 fl1 fl6):
    success: 0.944
    effects: {(fuel-level plane1 fl6): 0.995, (fuel-level plane1 fl1): 0.995}
  (refuel plane1 city1 fl2 fl0):
    success: 0.942
    effects: {(fuel-level plane1 fl0): 0.983, (fuel-level plane1 fl2): 0.983}
  (refuel plane1 city1 fl2 fl1):
    success: 0.977
    effects: {(fuel-level plane1 fl1): 0.976, (fuel-level plane1 fl2): 0.976}
  (refuel plane1 city1 fl2 fl2):
    success: 0.918
    effects: {(fuel-level plane1 fl2): 0.997}
  (refuel plane1 city1 fl2 fl3):
    success: 0.902
    effects: {(fuel-level plane1 fl3): 0.972, (fuel-level plane1 fl2): 0.972}
  (refuel plane1 city1 fl2 fl4):
    success: 0.981
    effects: {(fuel-level plane1 fl4): 0.991, (fuel-level plane1 fl2): 0.991}
  (refuel plane1 city1 fl2 fl5):
    success: 0.977
    effects: {(fuel-level plane1 fl5): 0.971, (fuel-level plane1 fl2): 0.971}
  (refuel plane1 city1 fl2 fl6):
    success: 0.921
    effects: {(fuel-level plane1 fl6): 0.99, (fuel-level plane1 fl2): 0.99}
  (refuel plane1 city1 fl3 fl0):
    success: 0.927
    effects: {(fuel-level plane1 fl0): 0.997, (fuel-level plane1 fl3): 0.997}
  (refuel plane1 city1 fl3 fl1):
    success: 0.945
    effects: {(fuel-level plane1 fl1): 0.97, (fuel-level plane1 fl3): 0.97}
  (refuel plane1 city1 fl3 fl2):
    success: 0.985
    effects: {(fuel-level plane1 fl2): 0.96, (fuel-level plane1 fl3): 0.96}
  (refuel plane1 city1 fl3 fl3):
    success: 0.93
    effects: {(fuel-level plane1 fl3): 0.973}
  (refuel plane1 city1 fl3 fl4):
    success: 0.919
    effects: {(fuel-level plane1 fl4): 0.994, (fuel-level plane1 fl3): 0.994}
  (refuel plane1 city1 fl3 fl5):
    success: 0.914
    effects: {(fuel-level plane1 fl5): 0.981, (fuel-level plane1 fl3): 0.981}
  (refuel plane1 city1 fl3 fl6):
    success: 0.948
    effects: {(fuel-level plane1 fl6): 0.958, (fuel-level plane1 fl3): 0.958}
  (refuel plane1 city1 fl4 fl0):
    success: 0.902
    effects: {(fuel-level plane1 fl0): 0.96, (fuel-level plane1 fl4): 0.96}
  (refuel plane1 city1 fl4 fl1):
    success: 0.944
    effects: {(fuel-level plane1 fl1): 0.967, (fuel-level plane1 fl4): 0.967}
  (refuel plane1 city1 fl4 fl2):
    success: 0.935
    effects: {(fuel-level plane1 fl2): 0.99, (fuel-level plane1 fl4): 0.99}
  (refuel plane1 city1 fl4 fl3):
    success: 0.99
    effects: {(fuel-level plane1 fl3): 0.987, (fuel-level plane1 fl4): 0.987}
  (refuel plane1 city1 fl4 fl4):
    success: 0.979
    effects: {(fuel-level plane1 fl4): 0.963}
  (refuel plane1 city1 fl4 fl5):
    success: 0.951
    effects: {(fuel-level plane1 fl5): 0.998, (fuel-level plane1 fl4): 0.998}
  (refuel plane1 city1 fl4 fl6):
    success: 0.957
    effects: {(fuel-level plane1 fl6): 0.968, (fuel-level plane1 fl4): 0.968}
  (refuel plane1 city1 fl5 fl0):
    success: 0.956
    effects: {(fuel-level plane1 fl0): 0.978, (fuel-level plane1 fl5): 0.978}
  (refuel plane1 city1 fl5 fl1):
    success: 0.937
    effects: {(fuel-level plane1 fl1): 0.972, (fuel-level plane1 fl5): 0.972}
  (refuel plane1 city1 fl5 fl2):
    success: 0.97
    effects: {(fuel-level plane1 fl2): 0.97, (fuel-level plane1 fl5): 0.97}
  (refuel plane1 city1 fl5 fl3):
    success: 0.963
    effects: {(fuel-level plane1 fl3): 0.989, (fuel-level plane1 fl5): 0.989}
  (refuel plane1 city1 fl5 fl4):
    success: 0.904
    effects: {(fuel-level plane1 fl4): 0.975, (fuel-level plane1 fl5): 0.975}
  (refuel plane1 city1 fl5 fl5):
    success: 0.91
    effects: {(fuel-level plane1 fl5): 0.998}
  (refuel plane1 city1 fl5 fl6):
    success: 0.916
    effects: {(fuel-level plane1 fl6): 0.978, (fuel-level plane1 fl5): 0.978}
  (refuel plane1 city1 fl6 fl0):
    success: 0.96
    effects: {(fuel-level plane1 fl0): 0.979, (fuel-level plane1 fl6): 0.979}
  (refuel plane1 city1 fl6 fl1):
    success: 0.981
    effects: {(fuel-level plane1 fl1): 0.956, (fuel-level plane1 fl6): 0.956}
  (refuel plane1 city1 fl6 fl2):
    success: 0.988
    effects: {(fuel-level plane1 fl2): 0.976, (fuel-level plane1 fl6): 0.976}
  (refuel plane1 city1 fl6 fl3):
    success: 0.987
    effects: {(fuel-level plane1 fl3): 0.955, (fuel-level plane1 fl6): 0.955}
  (refuel plane1 city1 fl6 fl4):
    success: 0.94
    effects: {(fuel-level plane1 fl4): 0.952, (fuel-level plane1 fl6): 0.952}
  (refuel plane1 city1 fl6 fl5):
    success: 0.909
    effects: {(fuel-level plane1 fl5): 0.967, (fuel-level plane1 fl6): 0.967}
  (refuel plane1 city1 fl6 fl6):
    success: 0.907
    effects: {(fuel-level plane1 fl6): 0.96}
  (refuel plane1 city2 fl0 fl0):
    success: 0.948
    effects: {(fuel-level plane1 fl0): 0.969}
  (refuel plane1 city2 fl0 fl1):
    success: 0.984
    effects: {(fuel-level plane1 fl1): 0.971, (fuel-level plane1 fl0): 0.971}
  (refuel plane1 city2 fl0 fl2):
    success: 0.941
    effects: {(fuel-level plane1 fl2): 0.959, (fuel-level plane1 fl0): 0.959}
  (refuel plane1 city2 fl0 fl3):
    success: 0.911
    effects: {(fuel-level plane1 fl3): 0.982, (fuel-level plane1 fl0): 0.982}
  (refuel plane1 city2 fl0 fl4):
    success: 0.937
    effects: {(fuel-level plane1 fl4): 0.99, (fuel-level plane1 fl0): 0.99}
  (refuel plane1 city2 fl0 fl5):
    success: 0.928
    effects: {(fuel-level plane1 fl5): 0.959, (fuel-level plane1 fl0): 0.959}
  (refuel plane1 city2 fl0 fl6):
    success: 0.943
    effects: {(fuel-level plane1 fl6): 0.972, (fuel-level plane1 fl0): 0.972}
  (refuel plane1 city2 fl1 fl0):
    success: 0.977
    effects: {(fuel-level plane1 fl0): 0.955, (fuel-level plane1 fl1): 0.955}
  (refuel plane1 city2 fl1 fl1):
    success: 0.943
    effects: {(fuel-level plane1 fl1): 0.993}
  (refuel plane1 city2 fl1 fl2):
    success: 0.983
    effects: {(fuel-level plane1 fl2): 0.951, (fuel-level plane1 fl1): 0.951}
  (refuel plane1 city2 fl1 fl3):
    success: 0.907
    effects: {(fuel-level plane1 fl3): 0.997, (fuel-level plane1 fl1): 0.997}
  (refuel plane1 city2 fl1 fl4):
    success: 0.983
    effects: {(fuel-level plane1 fl4): 0.965, (fuel-level plane1 fl1): 0.965}
  (refuel plane1 city2 fl1 fl5):
    success: 0.941
    effects: {(fuel-level plane1 fl5): 0.951, (fuel-level plane1 fl1): 0.951}
  (refuel plane1 city2 fl1 fl6):
    success: 0.929
    effects: {(fuel-level plane1 fl6): 0.987, (fuel-level plane1 fl1): 0.987}
  (refuel plane1 city2 fl2 fl0):
    success: 0.929
    effects: {(fuel-level plane1 fl0): 0.978, (fuel-level plane1 fl2): 0.978}
  (refuel plane1 city2 fl2 fl1):
    success: 0.919
    effects: {(fuel-level plane1 fl1): 0.966, (fuel-level plane1 fl2): 0.966}
  (refuel plane1 city2 fl2 fl2):
    success: 0.909
    effects: {(fuel-level plane1 fl2): 0.986}
  (refuel plane1 city2 fl2 fl3):
    success: 0.901
    effects: {(fuel-level plane1 fl3): 0.968, (fuel-level plane1 fl2): 0.968}
  (refuel plane1 city2 fl2 fl4):
    success: 0.905
    effects: {(fuel-level plane1 fl4): 0.997, (fuel-level plane1 fl2): 0.997}
  (refuel plane1 city2 fl2 fl5):
    success: 0.905
    effects: {(fuel-level plane1 fl5): 0.983, (fuel-level plane1 fl2): 0.983}
  (refuel plane1 city2 fl2 fl6):
    success: 0.936
    effects: {(fuel-level plane1 fl6): 0.962, (fuel-level plane1 fl2): 0.962}
  (refuel plane1 city2 fl3 fl0):
    success: 0.962
    effects: {(fuel-level plane1 fl0): 0.959, (fuel-level plane1 fl3): 0.959}
  (refuel plane1 city2 fl3 fl1):
    success: 0.955
    effects: {(fuel-level plane1 fl1): 0.982, (fuel-level plane1 fl3): 0.982}
  (refuel plane1 city2 fl3 fl2):
    success: 0.928
    effects: {(fuel-level plane1 fl2): 0.965, (fuel-level plane1 fl3): 0.965}
  (refuel plane1 city2 fl3 fl3):
    success: 0.94
    effects: {(fuel-level plane1 fl3): 0.974}
  (refuel plane1 city2 fl3 fl4):
    success: 0.94
    effects: {(fuel-level plane1 fl4): 0.951, (fuel-level plane1 fl3): 0.951}
  (refuel plane1 city2 fl3 fl5):
    success: 0.913
    effects: {(fuel-level plane1 fl5): 0.982, (fuel-level plane1 fl3): 0.982}
  (refuel plane1 city2 fl3 fl6):
    success: 0.913
    effects: {(fuel-level plane1 fl6): 0.961, (fuel-level plane1 fl3): 0.961}
  (refuel plane1 city2 fl4 fl0):
    success: 0.958
    effects: {(fuel-level plane1 fl0): 0.986, (fuel-level plane1 fl4): 0.986}
  (refuel plane1 city2 fl4 fl1):
    success: 0.966
    effects: {(fuel-level plane1 fl1): 0.996, (fuel-level plane1 fl4): 0.996}
  (refuel plane1 city2 fl4 fl2):
    success: 0.915
    effects: {(fuel-level plane1 fl2): 0.967, (fuel-level plane1 fl4): 0.967}
  (refuel plane1 city2 fl4 fl3):
    success: 0.939
    effects: {(fuel-level plane1 fl3): 0.968, (fuel-level plane1 fl4): 0.968}
  (refuel plane1 city2 fl4 fl4):
    success: 0.911
    effects: {(fuel-level plane1 fl4): 0.951}
  (refuel plane1 city2 fl4 fl5):
    success: 0.955
    effects: {(fuel-level plane1 fl5): 0.966, (fuel-level plane1 fl4): 0.966}
  (refuel plane1 city2 fl4 fl6):
    success: 0.974
    effects: {(fuel-level plane1 fl6): 0.965, (fuel-level plane1 fl4): 0.965}
  (refuel plane1 city2 fl5 fl0):
    success: 0.984
    effects: {(fuel-level plane1 fl0): 0.959, (fuel-level plane1 fl5): 0.959}
  (refuel plane1 city2 fl5 fl1):
    success: 0.905
    effects: {(fuel-level plane1 fl1): 0.99, (fuel-level plane1 fl5): 0.99}
  (refuel plane1 city2 fl5 fl2):
    success: 0.958
    effects: {(fuel-level plane1 fl2): 0.969, (fuel-level plane1 fl5): 0.969}
  (refuel plane1 city2 fl5 fl3):
    success: 0.924
    effects: {(fuel-level plane1 fl3): 0.984, (fuel-level plane1 fl5): 0.984}
  (refuel plane1 city2 fl5 fl4):
    success: 0.943
    effects: {(fuel-level plane1 fl4): 0.957, (fuel-level plane1 fl5): 0.957}
  (refuel plane1 city2 fl5 fl5):
    success: 0.925
    effects: {(fuel-level plane1 fl5): 0.965}
  (refuel plane1 city2 fl5 fl6):
    success: 0.975
    effects: {(fuel-level plane1 fl6): 0.97, (fuel-level plane1 fl5): 0.97}
  (refuel plane1 city2 fl6 fl0):
    success: 0.944
    effects: {(fuel-level plane1 fl0): 0.999, (fuel-level plane1 fl6): 0.999}
  (refuel plane1 city2 fl6 fl1):
    success: 0.964
    effects: {(fuel-level plane1 fl1): 0.958, (fuel-level plane1 fl6): 0.958}
  (refuel plane1 city2 fl6 fl2):
    success: 0.957
    effects: {(fuel-level plane1 fl2): 0.994, (fuel-level plane1 fl6): 0.994}
  (refuel plane1 city2 fl6 fl3):
    success: 0.944
    effects: {(fuel-level plane1 fl3): 0.984, (fuel-level plane1 fl6): 0.984}
  (refuel plane1 city2 fl6 fl4):
    success: 0.946
    effects: {(fuel-level plane1 fl4): 0.955, (fuel-level plane1 fl6): 0.955}
  (refuel plane1 city2 fl6 fl5):
    success: 0.93
    effects: {(fuel-level plane1 fl5): 0.974, (fuel-level plane1 fl6): 0.974}
  (refuel plane1 city2 fl6 fl6):
    success: 0.974
    effects: {(fuel-level plane1 fl6): 0.951}
  (zoom plane1 city0 city0 fl0 fl0 fl0):
    success: 0.97
    effects: {(at plane1 city0): 0.953, (fuel-level plane1 fl0): 0.963}
  (zoom plane1 city0 city0 fl0 fl0 fl1):
    success: 0.98
    effects: {(at plane1 city0): 0.97, (fuel-level plane1 fl0): 0.97, (fuel-level plane1 fl1): 0.97}
  (zoom plane1 city0 city0 fl0 fl0 fl2):
    success: 0.988
    effects: {(at plane1 city0): 0.98, (fuel-level plane1 fl0): 0.983, (fuel-level plane1 fl2): 0.983}
  (zoom plane1 city0 city0 fl0 fl0 fl3):
    success: 0.986
    effects: {(at plane1 city0): 0.993, (fuel-level plane1 fl0): 0.978, (fuel-level plane1 fl3): 0.978}
  (zoom plane1 city0 city0 fl0 fl0 fl4):
    success: 0.982
    effects: {(at plane1 city0): 0.984, (fuel-level plane1 fl0): 0.967, (fuel-level plane1 fl4): 0.967}
  (zoom plane1 city0 city0 fl0 fl0 fl5):
    success: 0.937
    effects: {(at plane1 city0): 0.978, (fuel-level plane1 fl0): 0.975, (fuel-level plane1 fl5): 0.975}
  (zoom plane1 city0 city0 fl0 fl0 fl6):
    success: 0.948
    effects: {(at plane1 city0): 0.961, (fuel-level plane1 fl0): 0.984, (fuel-level plane1 fl6): 0.984}
  (zoom plane1 city0 city0 fl0 fl1 fl0):
    success: 0.979
    effects: {(at plane1 city0): 0.981, (fuel-level plane1 fl0): 0.957}
  (zoom plane1 city0 city0 fl0 fl1 fl1):
    success: 0.966
    effects: {(at plane1 city0): 0.975, (fuel-level plane1 fl0): 0.965, (fuel-level plane1 fl1): 0.965}
  (zoom plane1 city0 city0 fl0 fl1 fl2):
    success: 0.937
    effects: {(at plane1 city0): 0.958, (fuel-level plane1 fl0): 0.955, (fuel-level plane1 fl2): 0.955}
  (zoom plane1 city0 city0 fl0 fl1 fl3):
    success: 0.916
    effects: {(at plane1 city0): 0.957, (fuel-level plane1 fl0): 0.978, (fuel-level plane1 fl3): 0.978}
  (zoom plane1 city0 city0 fl0 fl1 fl4):
    success: 0.985
    effects: {(at plane1 city0): 0.98, (fuel-level plane1 fl0): 0.989, (fuel-level plane1 fl4): 0.989}
  (zoom plane1 city0 city0 fl0 fl1 fl5):
    success: 0.976
    effects: {(at plane1 city0): 0.999, (fuel-level plane1 fl0): 0.998, (fuel-level plane1 fl5): 0.998}
  (zoom plane1 city0 city0 fl0 fl1 fl6):
    success: 0.976
    effects: {(at plane1 city0): 0.979, (fuel-level plane1 fl0): 0.961, (fuel-level plane1 fl6): 0.961}
  (zoom plane1 city0 city0 fl0 fl2 fl0):
    success: 0.955
    effects: {(at plane1 city0): 0.979, (fuel-level plane1 fl0): 0.951}
  (zoom plane1 city0 city0 fl0 fl2 fl1):
    success: 0.951
    effects: {(at plane1 city0): 0.975, (fuel-level plane1 fl0): 0.954, (fuel-level plane1 fl1): 0.954}
  (zoom plane1 city0 city0 fl0 fl2 fl2):
    success: 0.952
    effects: {(at plane1 city0): 0.988, (fuel-level plane1 fl0): 0.979, (fuel-level plane1 fl2): 0.979}
  (zoom plane1 city0 city0 fl0 fl2 fl3):
    success: 0.936
    effects: {(at plane1 city0): 0.985, (fuel-level plane1 fl0): 0.989, (fuel-level plane1 fl3): 0.989}
  (zoom plane1 city0 city0 fl0 fl2 fl4):
    success: 0.936
    effects: {(at plane1 city0): 0.98, (fuel-level plane1 fl0): 0.99, (fuel-level plane1 fl4): 0.99}
  (zoom plane1 city0 city0 fl0 fl2 fl5):
    success: 0.985
    effects: {(at plane1 city0): 0.951, (fuel-level plane1 fl0): 0.984, (fuel-level plane1 fl5): 0.984}
  (zoom plane1 city0 city0 fl0 fl2 fl6):
    success: 0.941
    effects: {(at plane1 city0): 0.997, (fuel-level plane1 fl0): 0.959, (fuel-level plane1 fl6): 0.959}
  (zoom plane1 city0 city0 fl0 fl3 fl0):
    success: 0.948
    effects: {(at plane1 city0): 0.975, (fuel-level plane1 fl0): 0.991}
  (zoom plane1 city0 city0 fl0 fl3 fl1):
    success: 0.917
    effects: {(at plane1 city0): 0.997, (fuel-level plane1 fl0): 0.959, (fuel-level plane1 fl1): 0.959}
  (zoom plane1 city0 city0 fl0 fl3 fl2):
    success: 0.971
    effects: {(at plane1 city0): 0.96, (fuel-level plane1 fl0): 0.954, (fuel-level plane1 fl2): 0.954}
  (zoom plane1 city0 city0 fl0 fl3 fl3):
    success: 0.956
    effects: {(at plane1 city0): 0.96, (fuel-level plane1 fl0): 0.992, (fuel-level plane1 fl3): 0.992}
  (zoom plane1 city0 city0 fl0 fl3 fl4):
    success: 0.932
    effects: {(at plane1 city0): 0.996, (fuel-level plane1 fl0): 0.991, (fuel-level plane1 fl4): 0.991}
  (zoom plane1 city0 city0 fl0 fl3 fl5):
    success: 0.912
    effects: {(at plane1 city0): 0.991, (fuel-level plane1 fl0): 0.972, (fuel-level plane1 fl5): 0.972}
  (zoom plane1 city0 city0 fl0 fl3 fl6):
    success: 0.983
    effects: {(at plane1 city0): 0.952, (fuel-level plane1 fl0): 0.995, (fuel-level plane1 fl6): 0.995}
  (zoom plane1 city0 city0 fl0 fl4 fl0):
    success: 0.98
    effects: {(at plane1 city0): 0.952, (fuel-level plane1 fl0): 0.983}
  (zoom plane1 city0 city0 fl0 fl4 fl1):
    success: 0.942
    effects: {(at plane1 city0): 0.978, (fuel-level plane1 fl0): 0.979, (fuel-level plane1 fl1): 0.979}
  (zoom plane1 city0 city0 fl0 fl4 fl2):
    success: 0.917
    effects: {(at plane1 city0): 0.983, (fuel-level plane1 fl0): 0.975, (fuel-level plane1 fl2): 0.975}
  (zoom plane1 city0 city0 fl0 fl4 fl3):
    success: 0.938
    effects: {(at plane1 city0): 0.981, (fuel-level plane1 fl0): 0.954, (fuel-level plane1 fl3): 0.954}
  (zoom plane1 city0 city0 fl0 fl4 fl4):
    success: 0.904
    effects: {(fuel-level plane1 fl0): 0.988, (fuel-level plane1 fl4): 0.988}
  (zoom plane1 city0 city0 fl0 fl4 fl5):
    success: 0.918
    effects: {(at plane1 city0): 0.994, (fuel-level plane1 fl0): 0.983, (fuel-level plane1 fl5): 0.983}
  (zoom plane1 city0 city0 fl0 fl4 fl6):
    success: 0.916
    effects: {(at plane1 city0): 0.987, (fuel-level plane1 fl0): 0.988, (fuel-level plane1 fl6): 0.988}
  (zoom plane1 city0 city0 fl0 fl5 fl0):
    success: 0.926
    effects: {(at plane1 city0): 0.964, (fuel-level plane1 fl0): 0.965}
  (zoom plane1 city0 city0 fl0 fl5 fl1):
    success: 0.968
    effects: {(at plane1 city0): 0.965, (fuel-level plane1 fl0): 0.978, (fuel-level plane1 fl1): 0.978}
  (zoom plane1 city0 city0 fl0 fl5 fl2):
    success: 0.909
    effects: {(at plane1 city0): 0.95, (fuel-level plane1 fl0): 0.991, (fuel-level plane1 fl2): 0.991}
  (zoom plane1 city0 city0 fl0 fl5 fl3):
    success: 0.988
    effects: {(at plane1 city0): 0.954, (fuel-level plane1 fl0): 0.966, (fuel-level plane1 fl3): 0.966}
  (zoom plane1 city0 city0 fl0 fl5 fl4):
    success: 0.954
    effects: {(at plane1 city0): 0.959, (fuel-level plane1 fl0): 0.987, (fuel-level plane1 fl4): 0.987}
  (zoom plane1 city0 city0 fl0 fl5 fl5):
    success: 0.91
    effects: {(at plane1 city0): 0.988, (fuel-level plane1 fl0): 0.984, (fuel-level plane1 fl5): 0.984}
  (zoom plane1 city0 city0 fl0 fl5 fl6):
    success: 0.99
    effects: {(at plane1 city0): 0.977, (fuel-level plane1 fl0): 0.958, (fuel-level plane1 fl6): 0.958}
  (zoom plane1 city0 city0 fl0 fl6 fl0):
    success: 0.921
    effects: {(at plane1 city0): 0.99, (fuel-level plane1 fl0): 0.999}
  (zoom plane1 city0 city0 fl0 fl6 fl1):
    success: 0.97
    effects: {(at plane1 city0): 0.991, (fuel-level plane1 fl0): 0.951, (fuel-level plane1 fl1): 0.951}
  (zoom plane1 city0 city0 fl0 fl6 fl2):
    success: 0.975
    effects: {(at plane1 city0): 0.953, (fuel-level plane1 fl0): 0.985, (fuel-level plane1 fl2): 0.985}
  (zoom plane1 city0 city0 fl0 fl6 fl3):
    success: 0.935
    effects: {(at plane1 city0): 0.975, (fuel-level plane1 fl0): 0.989, (fuel-level plane1 fl3): 0.989}
  (zoom plane1 city0 city0 fl0 fl6 fl4):
    success: 0.94
    effects: {(at plane1 city0): 0.952, (fuel-level plane1 fl0): 0.967, (fuel-level plane1 fl4): 0.967}
  (zoom plane1 city0 city0 fl0 fl6 fl5):
    success: 0.964
    effects: {(at plane1 city0): 0.961, (fuel-level plane1 fl0): 0.997, (fuel-level plane1 fl5): 0.997}
  (zoom plane1 city0 city0 fl0 fl6 fl6):
    success: 0.946
    effects: {(at plane1 city0): 0.992, (fuel-level plane1 fl0): 0.991, (fuel-level plane1 fl6): 0.991}
  (zoom plane1 city0 city0 fl1 fl0 fl0):
    success: 0.927
    effects: {(at plane1 city0): 0.968, (fuel-level plane1 fl1): 0.964, (fuel-level plane1 fl0): 0.964}
  (zoom plane1 city0 city0 fl1 fl0 fl1):
    success: 0.99
    effects: {(at plane1 city0): 0.955, (fuel-level plane1 fl1): 0.989}
  (zoom plane1 city0 city0 fl1 fl0 fl2):
    success: 0.965
    effects: {(at plane1 city0): 0.965, (fuel-level plane1 fl1): 0.992, (fuel-level plane1 fl2): 0.992}
  (zoom plane1 city0 city0 fl1 fl0 fl3):
    success: 0.986
    effects: {(at plane1 city0): 0.973, (fuel-level plane1 fl1): 0.973, (fuel-level plane1 fl3): 0.973}
  (zoom plane1 city0 city0 fl1 fl0 fl4):
    success: 0.959
    effects: {(at plane1 city0): 0.973, (fuel-level plane1 fl1): 0.969, (fuel-level plane1 fl4): 0.969}
  (zoom plane1 city0 city0 fl1 fl0 fl5):
    success: 0.959
    effects: {(at plane1 city0): 0.976, (fuel-level plane1 fl1): 0.969, (fuel-level plane1 fl5): 0.969}
  (zoom plane1 city0 city0 fl1 fl0 fl6):
    success: 0.976
    effects: {(at plane1 city0): 0.952}
  (zoom plane1 city0 city0 fl1 fl1 fl0):
    success: 0.963
    effects: {(at plane1 city0): 0.974, (fuel-level plane1 fl1): 0.969, (fuel-level plane1 fl0): 0.969}
  (zoom plane1 city0 city0 fl1 fl1 fl1):
    success: 0.932
    effects: {(at plane1 city0): 0.999, (fuel-level plane1 fl1): 0.959}
  (zoom plane1 city0 city0 fl1 fl1 fl2):
    success: 0.969
    effects: {(at plane1 city0): 0.975, (fuel-level plane1 fl1): 0.953, (fuel-level plane1 fl2): 0.953}
  (zoom plane1 city0 city0 fl1 fl1 fl3):
    success: 0.967
    effects: {(at plane1 city0): 0.954, (fuel-level plane1 fl1): 0.984, (fuel-level plane1 fl3): 0.984}
  (zoom plane1 city0 city0 fl1 fl1 fl4):
    success: 0.978
    effects: {(at plane1 city0): 0.972, (fuel-level plane1 fl1): 0.961, (fuel-level plane1 fl4): 0.961}
  (zoom plane1 city0 city0 fl1 fl1 fl5):
    success: 0.943
    effects: {(at plane1 city0): 0.987, (fuel-level plane1 fl1): 0.958, (fuel-level plane1 fl5): 0.958}
  (zoom plane1 city0 city0 fl1 fl1 fl6):
    success: 0.932
    effects: {(at plane1 city0): 0.983, (fuel-level plane1 fl1): 0.987, (fuel-level plane1 fl6): 0.987}
  (zoom plane1 city0 city0 fl1 fl2 fl0):
    success: 0.964
    effects: {(at plane1 city0): 0.985}
  (zoom plane1 city0 city0 fl1 fl2 fl1):
    success: 0.968
    effects: {(at plane1 city0): 0.987, (fuel-level plane1 fl1): 0.994}
  (zoom plane1 city0 city0 fl1 fl2 fl2):
    success: 0.968
    effects: {(at plane1 city0): 0.98, (fuel-level plane1 fl1): 0.952, (fuel-level plane1 fl2): 0.952}
  (zoom plane1 city0 city0 fl1 fl2 fl3):
    success: 0.959
    effects: {(at plane1 city0): 0.958, (fuel-level plane1 fl1): 0.977, (fuel-level plane1 fl3): 0.977}
  (zoom plane1 city0 city0 fl1 fl2 fl4):
    success: 0.919
    effects: {(at plane1 city0): 0.965, (fuel-level plane1 fl1): 0.986, (fuel-level plane1 fl4): 0.986}
  (zoom plane1 city0 city0 fl1 fl2 fl5):
    success: 0.953
    effects: {(at plane1 city0): 0.985, (fuel-level plane1 fl1): 0.991, (fuel-level plane1 fl5): 0.991}
  (zoom plane1 city0 city0 fl1 fl2 fl6):
    success: 0.935
    effects: {(at plane1 city0): 0.999, (fuel-level plane1 fl1): 0.96, (fuel-level plane1 fl6): 0.96}
  (zoom plane1 city0 city0 fl1 fl3 fl0):
    success: 0.929
    effects: {(at plane1 city0): 0.984, (fuel-level plane1 fl1): 0.955, (fuel-level plane1 fl0): 0.955}
  (zoom plane1 city0 city0 fl1 fl3 fl1):
    success: 0.922
    effects: {(at plane1 city0): 0.97, (fuel-level plane1 fl1): 0.997}
  (zoom plane1 city0 city0 fl1 fl3 fl2):
    success: 0.951
    effects: {(at plane1 city0): 0.97, (fuel-level plane1 fl1): 0.961, (fuel-level plane1 fl2): 0.961}
  (zoom plane1 city0 city0 fl1 fl3 fl3):
    success: 0.942
    effects: {(at plane1 city0): 0.956, (fuel-level plane1 fl1): 0.956, (fuel-level plane1 fl3): 0.956}
  (zoom plane1 city0 city0 fl1 fl3 fl4):
    success: 0.9
    effects: {(at plane1 city0): 0.995, (fuel-level plane1 fl1): 0.968, (fuel-level plane1 fl4): 0.968}
  (zoom plane1 city0 city0 fl1 fl3 fl5):
    success: 0.901
    effects: {(at plane1 city0): 0.989, (fuel-level plane1 fl1): 0.98, (fuel-level plane1 fl5): 0.98}
  (zoom plane1 city0 city0 fl1 fl3 fl6):
    success: 0.91
    effects: {(at plane1 city0): 0.964, (fuel-level plane1 fl1): 0.979, (fuel-level plane1 fl6): 0.979}
  (zoom plane1 city0 city0 fl1 fl4 fl0):
    success: 0.976
    effects: {(at plane1 city0): 0.992, (fuel-level plane1 fl1): 0.984, (fuel-level plane1 fl0): 0.984}
  (zoom plane1 city0 city0 fl1 fl4 fl1):
    success: 0.985
    effects: {(at plane1 city0): 0.954, (fuel-level plane1 fl1): 0.954}
  (zoom plane1 city0 city0 fl1 fl4 fl2):
    success: 0.943
    effects: {(at plane1 city0): 0.967, (fuel-level plane1 fl1): 0.969, (fuel-level plane1 fl2): 0.969}
  (zoom plane1 city0 city0 fl1 fl4 fl3):
    success: 0.957
    effects: {(at plane1 city0): 0.983, (fuel-level plane1 fl1): 0.992, (fuel-level plane1 fl3): 0.992}
  (zoom plane1 city0 city0 fl1 fl4 fl4):
    success: 0.961
    effects: {(at plane1 city0): 0.991, (fuel-level plane1 fl1): 0.957, (fuel-level plane1 fl4): 0.957}
  (zoom plane1 city0 city0 fl1 fl4 fl5):
    success: 0.901
    effects: {(at plane1 city0): 0.966, (fuel-level plane1 fl1): 0.989, (fuel-level plane1 fl5): 0.989}
  (zoom plane1 city0 city0 fl1 fl4 fl6):
    success: 0.923
    effects: {(at plane1 city0): 0.965, (fuel-level plane1 fl1): 0.965, (fuel-level plane1 fl6): 0.965}
  (zoom plane1 city0 city0 fl1 fl5 fl0):
    success: 0.928
    effects: {(at plane1 city0): 0.953, (fuel-level plane1 fl1): 0.951, (fuel-level plane1 fl0): 0.951}
  (zoom plane1 city0 city0 fl1 fl5 fl1):
    success: 0.939
    effects: {(at plane1 city0): 0.962, (fuel-level plane1 fl1): 0.965}
  (zoom plane1 city0 city0 fl1 fl5 fl2):
    success: 0.987
    effects: {(at plane1 city0): 0.97, (fuel-level plane1 fl1): 0.964, (fuel-level plane1 fl2): 0.964}
  (zoom plane1 city0 city0 fl1 fl5 fl3):
    success: 0.914
    effects: {(at plane1 city0): 0.96, (fuel-level plane1 fl1): 0.98, (fuel-level plane1 fl3): 0.98}
  (zoom plane1 city0 city0 fl1 fl5 fl4):
    success: 0.954
    effects: {(at plane1 city0): 0.993, (fuel-level plane1 fl1): 0.958, (fuel-level plane1 fl4): 0.958}
  (zoom plane1 city0 city0 fl1 fl5 fl5):
    success: 0.974
    effects: {(at plane1 city0): 0.974, (fuel-level plane1 fl1): 0.994, (fuel-level plane1 fl5): 0.994}
  (zoom plane1 city0 city0 fl1 fl5 fl6):
    success: 0.921
    effects: {(at plane1 city0): 0.974, (fuel-level plane1 fl1): 0.958, (fuel-level plane1 fl6): 0.958}
  (zoom plane1 city0 city0 fl1 fl6 fl0):
    success: 0.914
    effects: {(at plane1 city0): 0.984, (fuel-level plane1 fl1): 0.973, (fuel-level plane1 fl0): 0.973}
  (zoom plane1 city0 city0 fl1 fl6 fl1):
    success: 0.984
    effects: {(at plane1 city0): 0.959, (fuel-level plane1 fl1): 0.998}
  (zoom plane1 city0 city0 fl1 fl6 fl2):
    success: 0.958
    effects: {(at plane1 city0): 0.969, (fuel-level plane1 fl1): 0.977, (fuel-level plane1 fl2): 0.977}
  (zoom plane1 city0 city0 fl1 fl6 fl3):
    success: 0.941
    effects: {(at plane1 city0): 0.995, (fuel-level plane1 fl1): 0.973, (fuel-level plane1 fl3): 0.973}
  (zoom plane1 city0 city0 fl1 fl6 fl4):
    success: 0.922
    effects: {(at plane1 city0): 0.983, (fuel-level plane1 fl1): 0.978, (fuel-level plane1 fl4): 0.978}
  (zoom plane1 city0 city0 fl1 fl6 fl5):
    success: 0.936
    effects: {(at plane1 city0): 0.961, (fuel-level plane1 fl1): 0.981, (fuel-level plane1 fl5): 0.981}
  (zoom plane1 city0 city0 fl1 fl6 fl6):
    success: 0.961
    effects: {(at plane1 city0): 0.992, (fuel-level plane1 fl1): 0.998, (fuel-level plane1 fl6): 0.998}
  (zoom plane1 city0 city0 fl2 fl0 fl0):
    success: 0.932
    effects: {(at plane1 city0): 0.998, (fuel-level plane1 fl2): 0.989, (fuel-level plane1 fl0): 0.989}
  (zoom plane1 city0 city0 fl2 fl0 fl1):
    success: 0.911
    effects: {(at plane1 city0): 0.996, (fuel-level plane1 fl2): 0.963, (fuel-level plane1 fl1): 0.963}
  (zoom plane1 city0 city0 fl2 fl0 fl2):
    success: 0.912
    effects: {(at plane1 city0): 0.958, (fuel-level plane1 fl2): 0.977}
  (zoom plane1 city0 city0 fl2 fl0 fl3):
    success: 0.914
    effects: {(at plane1 city0): 0.955, (fuel-level plane1 fl2): 0.953, (fuel-level plane1 fl3): 0.953}
  (zoom plane1 city0 city0 fl2 fl0 fl4):
    success: 0.954
    effects: {(at plane1 city0): 0.952, (fuel-level plane1 fl2): 0.96, (fuel-level plane1 fl4): 0.96}
  (zoom plane1 city0 city0 fl2 fl0 fl5):
    success: 0.917
    effects: {(at plane1 city0): 0.964, (fuel-level plane1 fl2): 0.973, (fuel-level plane1 fl5): 0.973}
  (zoom plane1 city0 city0 fl2 fl0 fl6):
    success: 0.937
    effects: {(at plane1 city0): 0.987, (fuel-level plane1 fl2): 0.952, (fuel-level plane1 fl6): 0.952}
  (zoom plane1 city0 city0 fl2 fl1 fl0):
    success: 0.955
    effects: {(at plane1 city0): 0.952, (fuel-level plane1 fl2): 0.956, (fuel-level plane1 fl0): 0.956}
  (zoom plane1 city0 city0 fl2 fl1 fl1):
    success: 0.967
    effects: {(at plane1 city0): 0.985, (fuel-level plane1 fl2): 0.961, (fuel-level plane1 fl1): 0.961}
  (zoom plane1 city0 city0 fl2 fl1 fl2):
    success: 0.96
    effects: {(at plane1 city0): 0.974, (fuel-level plane1 fl2): 0.953}
  (zoom plane1 city0 city0 fl2 fl1 fl3):
    success: 0.964
    effects: {(at plane1 city0): 0.957, (fuel-level plane1 fl2): 0.973, (fuel-level plane1 fl3): 0.973}
  (zoom plane1 city0 city0 fl2 fl1 fl4):
    success: 0.936
    effects: {(at plane1 city0): 0.968, (fuel-level plane1 fl2): 0.962, (fuel-level plane1 fl4): 0.962}
  (zoom plane1 city0 city0 fl2 fl1 fl5):
    success: 0.94
    effects: {(at plane1 city0): 0.985, (fuel-level plane1 fl2): 0.991, (fuel-level plane1 fl5): 0.991}
  (zoom plane1 city0 city0 fl2 fl1 fl6):
    success: 0.967
    effects: {(at plane1 city0): 0.979, (fuel-level plane1 fl2): 0.981, (fuel-level plane1 fl6): 0.981}
  (zoom plane1 city0 city0 fl2 fl2 fl0):
    success: 0.902
    effects: {(at plane1 city0): 0.999, (fuel-level plane1 fl2): 0.994, (fuel-level plane1 fl0): 0.994}
  (zoom plane1 city0 city0 fl2 fl2 fl1):
    success: 0.929
    effects: {(at plane1 city0): 0.989, (fuel-level plane1 fl2): 0.951, (fuel-level plane1 fl1): 0.951}
  (zoom plane1 city0 city0 fl2 fl2 fl2):
    success: 0.933
    effects: {(at plane1 city0): 0.963, (fuel-level plane1 fl2): 0.957}
  (zoom plane1 city0 city0 fl2 fl2 fl3):
    success: 0.974
    effects: {(at plane1 city0): 0.98, (fuel-level plane1 fl2): 0.952, (fuel-level plane1 fl3): 0.952}
  (zoom plane1 city0 city0 fl2 fl2 fl4):
    success: 0.934
    effects: {(at plane1 city0): 0.99, (fuel-level plane1 fl2): 0.961, (fuel-level plane1 fl4): 0.961}
  (zoom plane1 city0 city0 fl2 fl2 fl5):
    success: 0.984
    effects: {(at plane1 city0): 0.961, (fuel-level plane1 fl2): 0.981, (fuel-level plane1 fl5): 0.981}
  (zoom plane1 city0 city0 fl2 fl2 fl6):
    success: 0.941
    effects: {(at plane1 city0): 0.99, (fuel-level plane1 fl2): 0.986, (fuel-level plane1 fl6): 0.986}
  (zoom plane1 city0 city0 fl2 fl3 fl0):
    success: 0.971
    effects: {(at plane1 city0): 0.978, (fuel-level plane1 fl2): 0.992, (fuel-level plane1 fl0): 0.992}
  (zoom plane1 city0 city0 fl2 fl3 fl1):
    success: 0.98
    effects: {(at plane1 city0): 0.992, (fuel-level plane1 fl2): 0.992, (fuel-level plane1 fl1): 0.992}
  (zoom plane1 city0 city0 fl2 fl3 fl2):
    success: 0.952
    effects: {(at plane1 city0): 0.954, (fuel-level plane1 fl2): 0.999}
  (zoom plane1 city0 city0 fl2 fl3 fl3):
    success: 0.952
    effects: {(at plane1 city0): 0.991, (fuel-level plane1 fl2): 0.997, (fuel-level plane1 fl3): 0.997}
  (zoom plane1 city0 city0 fl2 fl3 fl4):
    success: 0.977
    effects: {(at plane1 city0): 0.997, (fuel-level plane1 fl2): 0.959, (fuel-level plane1 fl4): 0.959}
  (zoom plane1 city0 city0 fl2 fl3 fl5):
    success: 0.91
    effects: {(at plane1 city0): 0.99, (fuel-level plane1 fl2): 0.993, (fuel-level plane1 fl5): 0.993}
  (zoom plane1 city0 city0 fl2 fl3 fl6):
    success: 0.914
    effects: {(at plane1 city0): 0.974, (fuel-level plane1 fl2): 0.965, (fuel-level plane1 fl6): 0.965}
  (zoom plane1 city0 city0 fl2 fl4 fl0):
    success: 0.914
    effects: {(at plane1 city0): 0.981, (fuel-level plane1 fl2): 0.984, (fuel-level plane1 fl0): 0.984}
  (zoom plane1 city0 city0 fl2 fl4 fl1):
    success: 0.946
    effects: {(at plane1 city0): 0.961, (fuel-level plane1 fl2): 0.994, (fuel-level plane1 fl1): 0.994}
  (zoom plane1 city0 city0 fl2 fl4 fl2):
    success: 0.934
    effects: {(at plane1 city0): 0.962, (fuel-level plane1 fl2): 0.972}
  (zoom plane1 city0 city0 fl2 fl4 fl3):
    success: 0.9
    effects: {(at plane1 city0): 0.991, (fuel-level plane1 fl2): 0.958, (fuel-level plane1 fl3): 0.958}
  (zoom plane1 city0 city0 fl2 fl4 fl4):
    success: 0.956
    effects: {(at plane1 city0): 0.989, (fuel-level plane1 fl2): 0.992, (fuel-level plane1 fl4): 0.992}
  (zoom plane1 city0 city0 fl2 fl4 fl5):
    success: 0.929
    effects: {(at plane1 city0): 0.979, (fuel-level plane1 fl2): 0.988, (fuel-level plane1 fl5): 0.988}
  (zoom plane1 city0 city0 fl2 fl4 fl6):
    success: 0.933
    effects: {(at plane1 city0): 0.991, (fuel-level plane1 fl2): 0.956, (fuel-level plane1 fl6): 0.956}
  (zoom plane1 city0 city0 fl2 fl5 fl0):
    success: 0.944
    effects: {(at plane1 city0): 0.989, (fuel-level plane1 fl2): 0.974, (fuel-level plane1 fl0): 0.974}
  (zoom plane1 city0 city0 fl2 fl5 fl1):
    success: 0.969
    effects: {(at plane1 city0): 0.984, (fuel-level plane1 fl2): 0.979, (fuel-level plane1 fl1): 0.979}
  (zoom plane1 city0 city0 fl2 fl5 fl2):
    success: 0.937
    effects: {(at plane1 city0): 0.997, (fuel-level plane1 fl2): 0.976}
  (zoom plane1 city0 city0 fl2 fl5 fl3):
    success: 0.977
    effects: {(at plane1 city0): 0.962, (fuel-level plane1 fl2): 0.963, (fuel-level plane1 fl3): 0.963}
  (zoom plane1 city0 city0 fl2 fl5 fl4):
    success: 0.978
    effects: {(at plane1 city0): 0.97, (fuel-level plane1 fl2): 0.99, (fuel-level plane1 fl4): 0.99}
  (zoom plane1 city0 city0 fl2 fl5 fl5):
    success: 0.942
    effects: {(at plane1 city0): 0.97, (fuel-level plane1 fl2): 0.97, (fuel-level plane1 fl5): 0.97}
  (zoom plane1 city0 city0 fl2 fl5 fl6):
    success: 0.903
    effects: {(at plane1 city0): 0.95, (fuel-level plane1 fl2): 0.997, (fuel-level plane1 fl6): 0.997}
  (zoom plane1 city0 city0 fl2 fl6 fl0):
    success: 0.979
    effects: {(at plane1 city0): 0.983, (fuel-level plane1 fl2): 0.973, (fuel-level plane1 fl0): 0.973}
  (zoom plane1 city0 city0 fl2 fl6 fl1):
    success: 0.95
    effects: {(at plane1 city0): 0.953, (fuel-level plane1 fl2): 0.96, (fuel-level plane1 fl1): 0.96}
  (zoom plane1 city0 city0 fl2 fl6 fl2):
    success: 0.934
    effects: {(at plane1 city0): 0.981, (fuel-level plane1 fl2): 0.994}
  (zoom plane1 city0 city0 fl2 fl6 fl3):
    success: 0.918
    effects: {(at plane1 city0): 0.99, (fuel-level plane1 fl2): 0.952, (fuel-level plane1 fl3): 0.952}
  (zoom plane1 city0 city0 fl2 fl6 fl4):
    success: 0.958
    effects: {(at plane1 city0): 0.978, (fuel-level plane1 fl2): 0.975, (fuel-level plane1 fl4): 0.975}
  (zoom plane1 city0 city0 fl2 fl6 fl5):
    success: 0.904
    effects: {(at plane1 city0): 0.968, (fuel-level plane1 fl2): 0.993, (fuel-level plane1 fl5): 0.993}
  (zoom plane1 city0 city0 fl2 fl6 fl6):
    success: 0.914
    effects: {(at plane1 city0): 0.96, (fuel-level plane1 fl2): 0.986, (fuel-level plane1 fl6): 0.986}
  (zoom plane1 city0 city0 fl3 fl0 fl0):
    success: 0.989
    effects: {(at plane1 city0): 0.971, (fuel-level plane1 fl3): 0.971, (fuel-level plane1 fl0): 0.971}
  (zoom plane1 city0 city0 fl3 fl0 fl1):
    success: 0.925
    effects: {(at plane1 city0): 0.953, (fuel-level plane1 fl3): 0.99, (fuel-level plane1 fl1): 0.99}
  (zoom plane1 city0 city0 fl3 fl0 fl2):
    success: 0.963
    effects: {(at plane1 city0): 0.975, (fuel-level plane1 fl3): 0.983, (fuel-level plane1 fl2): 0.983}
  (zoom plane1 city0 city0 fl3 fl0 fl3):
    success: 0.972
    effects: {(at plane1 city0): 0.992, (fuel-level plane1 fl3): 0.991}
  (zoom plane1 city0 city0 fl3 fl0 fl4):
    success: 0.972
    effects: {(at plane1 city0): 0.95, (fuel-level plane1 fl3): 0.982, (fuel-level plane1 fl4): 0.982}
  (zoom plane1 city0 city0 fl3 fl0 fl5):
    success: 0.923
    effects: {(at plane1 city0): 0.967, (fuel-level plane1 fl3): 0.969, (fuel-level plane1 fl5): 0.969}
  (zoom plane1 city0 city0 fl3 fl0 fl6):
    success: 0.916
    effects: {(at plane1 city0): 0.97, (fuel-level plane1 fl3): 0.982, (fuel-level plane1 fl6): 0.982}
  (zoom plane1 city0 city0 fl3 fl1 fl0):
    success: 0.919
    effects: {(fuel-level plane1 fl3): 0.956, (fuel-level plane1 fl0): 0.956}
  (zoom plane1 city0 city0 fl3 fl1 fl1):
    success: 0.954
    effects: {(at plane1 city0): 0.955, (fuel-level plane1 fl3): 0.958, (fuel-level plane1 fl1): 0.958}
  (zoom plane1 city0 city0 fl3 fl1 fl2):
    success: 0.985
    effects: {(at plane1 city0): 0.968, (fuel-level plane1 fl3): 0.996, (fuel-level plane1 fl2): 0.996}
  (zoom plane1 city0 city0 fl3 fl1 fl3):
    success: 0.983
    effects: {(at plane1 city0): 0.995, (fuel-level plane1 fl3): 0.96}
  (zoom plane1 city0 city0 fl3 fl1 fl4):
    success: 0.919
    effects: {(at plane1 city0): 0.983, (fuel-level plane1 fl3): 0.997, (fuel-level plane1 fl4): 0.997}
  (zoom plane1 city0 city0 fl3 fl1 fl5):
    success: 0.945
    effects: {(at plane1 city0): 0.989, (fuel-level plane1 fl3): 0.97, (fuel-level plane1 fl5): 0.97}
  (zoom plane1 city0 city0 fl3 fl1 fl6):
    success: 0.921
    effects: {(at plane1 city0): 0.954, (fuel-level plane1 fl3): 0.967, (fuel-level plane1 fl6): 0.967}
  (zoom plane1 city0 city0 fl3 fl2 fl0):
    success: 0.932
    effects: {(at plane1 city0): 0.955, (fuel-level plane1 fl3): 0.965, (fuel-level plane1 fl0): 0.965}
  (zoom plane1 city0 city0 fl3 fl2 fl1):
    success: 0.923
    effects: {(at plane1 city0): 0.973, (fuel-level plane1 fl3): 0.96, (fuel-level plane1 fl1): 0.96}
  (zoom plane1 city0 city0 fl3 fl2 fl2):
    success: 0.962
    effects: {(at plane1 city0): 0.963, (fuel-level plane1 fl3): 0.992, (fuel-level plane1 fl2): 0.992}
  (zoom plane1 city0 city0 fl3 fl2 fl3):
    success: 0.916
    effects: {(at plane1 city0): 0.958, (fuel-level plane1 fl3): 0.96}
  (zoom plane1 city0 city0 fl3 fl2 fl4):
    success: 0.934
    effects: {(at plane1 city0): 0.984, (fuel-level plane1 fl3): 0.968, (fuel-level plane1 fl4): 0.968}
  (zoom plane1 city0 city0 fl3 fl2 fl5):
    success: 0.935
    effects: {(at plane1 city0): 0.981, (fuel-level plane1 fl3): 0.96, (fuel-level plane1 fl5): 0.96}
  (zoom plane1 city0 city0 fl3 fl2 fl6):
    success: 0.906
    effects: {(at plane1 city0): 0.97, (fuel-level plane1 fl3): 0.981, (fuel-level plane1 fl6): 0.981}
  (zoom plane1 city0 city0 fl3 fl3 fl0):
    success: 0.905
    effects: {(at plane1 city0): 0.97, (fuel-level plane1 fl3): 0.979, (fuel-level plane1 fl0): 0.979}
  (zoom plane1 city0 city0 fl3 fl3 fl1):
    success: 0.957
    effects: {(at plane1 city0): 0.966, (fuel-level plane1 fl3): 0.979, (fuel-level plane1 fl1): 0.979}
  (zoom plane1 city0 city0 fl3 fl3 fl2):
    success: 0.906
    effects: {(at plane1 city0): 0.978, (fuel-level plane1 fl3): 0.998, (fuel-level plane1 fl2): 0.998}
  (zoom plane1 city0 city0 fl3 fl3 fl3):
    success: 0.966
    effects: {(at plane1 city0): 0.953, (fuel-level plane1 fl3): 0.968}
  (zoom plane1 city0 city0 fl3 fl3 fl4):
    success: 0.921
    effects: {(at plane1 city0): 0.985, (fuel-level plane1 fl3): 0.983, (fuel-level plane1 fl4): 0.983}
  (zoom plane1 city0 city0 fl3 fl3 fl5):
    success: 0.939
    effects: {(at plane1 city0): 0.978, (fuel-level plane1 fl3): 0.987, (fuel-level plane1 fl5): 0.987}
  (zoom plane1 city0 city0 fl3 fl3 fl6):
    success: 0.905
    effects: {(at plane1 city0): 0.969, (fuel-level plane1 fl3): 0.965, (fuel-level plane1 fl6): 0.965}
  (zoom plane1 city0 city0 fl3 fl4 fl0):
    success: 0.944
    effects: {(at plane1 city0): 0.957, (fuel-level plane1 fl3): 0.963, (fuel-level plane1 fl0): 0.963}
  (zoom plane1 city0 city0 fl3 fl4 fl1):
    success: 0.96
    effects: {(at plane1 city0): 0.951, (fuel-level plane1 fl3): 0.968, (fuel-level plane1 fl1): 0.968}
  (zoom plane1 city0 city0 fl3 fl4 fl2):
    success: 0.931
    effects: {(at plane1 city0): 0.99, (fuel-level plane1 fl3): 0.973, (fuel-level plane1 fl2): 0.973}
  (zoom plane1 city0 city0 fl3 fl4 fl3):
    success: 0.907
    effects: {(at plane1 city0): 0.993, (fuel-level plane1 fl3): 0.995}
  (zoom plane1 city0 city0 fl3 fl4 fl4):
    success: 0.981
    effects: {(at plane1 city0): 0.976, (fuel-level plane1 fl3): 0.955, (fuel-level plane1 fl4): 0.955}
  (zoom plane1 city0 city0 fl3 fl4 fl5):
    success: 0.962
    effects: {(at plane1 city0): 0.983, (fuel-level plane1 fl3): 0.993, (fuel-level plane1 fl5): 0.993}
  (zoom plane1 city0 city0 fl3 fl4 fl6):
    success: 0.951
    effects: {(at plane1 city0): 0.986, (fuel-level plane1 fl3): 0.964, (fuel-level plane1 fl6): 0.964}
  (zoom plane1 city0 city0 fl3 fl5 fl0):
    success: 0.967
    effects: {(at plane1 city0): 0.954, (fuel-level plane1 fl3): 0.999, (fuel-level plane1 fl0): 0.999}
  (zoom plane1 city0 city0 fl3 fl5 fl1):
    success: 0.945
    effects: {(at plane1 city0): 0.99, (fuel-level plane1 fl3): 0.983, (fuel-level plane1 fl1): 0.983}
  (zoom plane1 city0 city0 fl3 fl5 fl2):
    success: 0.925
    effects: {(at plane1 city0): 0.996, (fuel-level plane1 fl3): 0.97, (fuel-level plane1 fl2): 0.97}
  (zoom plane1 city0 city0 fl3 fl5 fl3):
    success: 0.928
    effects: {(at plane1 city0): 0.966, (fuel-level plane1 fl3): 0.967}
  (zoom plane1 city0 city0 fl3 fl5 fl4):
    success: 0.965
    effects: {(at plane1 city0): 0.99, (fuel-level plane1 fl3): 0.994, (fuel-level plane1 fl4): 0.994}
  (zoom plane1 city0 city0 fl3 fl5 fl5):
    success: 0.912
    effects: {(at plane1 city0): 0.981, (fuel-level plane1 fl3): 0.965, (fuel-level plane1 fl5): 0.965}
  (zoom plane1 city0 city0 fl3 fl5 fl6):
    success: 0.937
    effects: {(at plane1 city0): 0.974, (fuel-level plane1 fl3): 0.983, (fuel-level plane1 fl6): 0.983}
  (zoom plane1 city0 city0 fl3 fl6 fl0):
    success: 0.985
    effects: {(at plane1 city0): 0.973, (fuel-level plane1 fl3): 0.967, (fuel-level plane1 fl0): 0.967}
  (zoom plane1 city0 city0 fl3 fl6 fl1):
    success: 0.931
    effects: {(at plane1 city0): 0.962, (fuel-level plane1 fl3): 0.984, (fuel-level plane1 fl1): 0.984}
  (zoom plane1 city0 city0 fl3 fl6 fl2):
    success: 0.916
    effects: {(at plane1 city0): 0.98, (fuel-level plane1 fl3): 0.962, (fuel-level plane1 fl2): 0.962}
  (zoom plane1 city0 city0 fl3 fl6 fl3):
    success: 0.965
    effects: {(at plane1 city0): 0.965, (fuel-level plane1 fl3): 0.969}
  (zoom plane1 city0 city0 fl3 fl6 fl4):
    success: 0.919
    effects: {(at plane1 city0): 0.959, (fuel-level plane1 fl3): 0.98, (fuel-level plane1 fl4): 0.98}
  (zoom plane1 city0 city0 fl3 fl6 fl5):
    success: 0.97
    effects: {(fuel-level plane1 fl3): 0.952, (fuel-level plane1 fl5): 0.952}
  (zoom plane1 city0 city0 fl3 fl6 fl6):
    success: 0.925
    effects: {(at plane1 city0): 0.98, (fuel-level plane1 fl3): 0.965, (fuel-level plane1 fl6): 0.965}
  (zoom plane1 city0 city0 fl4 fl0 fl0):
    success: 0.915
    effects: {(at plane1 city0): 0.981, (fuel-level plane1 fl4): 0.976, (fuel-level plane1 fl0): 0.976}
  (zoom plane1 city0 city0 fl4 fl0 fl1):
    success: 0.981
    effects: {(at plane1 city0): 0.979, (fuel-level plane1 fl4): 0.975, (fuel-level plane1 fl1): 0.975}
  (zoom plane1 city0 city0 fl4 fl0 fl2):
    success: 0.973
    effects: {(at plane1 city0): 0.95, (fuel-level plane1 fl4): 0.966, (fuel-level plane1 fl2): 0.966}
  (zoom plane1 city0 city0 fl4 fl0 fl3):
    success: 0.97
    effects: {(at plane1 city0): 0.968, (fuel-level plane1 fl4): 0.979, (fuel-level plane1 fl3): 0.979}
  (zoom plane1 city0 city0 fl4 fl0 fl4):
    success: 0.953
    effects: {(at plane1 city0): 0.969, (fuel-level plane1 fl4): 0.997}
  (zoom plane1 city0 city0 fl4 fl0 fl5):
    success: 0.979
    effects: {(at plane1 city0): 0.984, (fuel-level plane1 fl4): 0.969, (fuel-level plane1 fl5): 0.969}
  (zoom plane1 city0 city0 fl4 fl0 fl6):
    success: 0.99
    effects: {(at plane1 city0): 0.954, (fuel-level plane1 fl4): 0.96, (fuel-level plane1 fl6): 0.96}
  (zoom plane1 city0 city0 fl4 fl1 fl0):
    success: 0.908
    effects: {(at plane1 city0): 0.963, (fuel-level plane1 fl4): 0.991, (fuel-level plane1 fl0): 0.991}
  (zoom plane1 city0 city0 fl4 fl1 fl1):
    success: 0.918
    effects: {(at plane1 city0): 0.998, (fuel-level plane1 fl4): 0.952, (fuel-level plane1 fl1): 0.952}
  (zoom plane1 city0 city0 fl4 fl1 fl2):
    success: 0.98
    effects: {(at plane1 city0): 0.984, (fuel-level plane1 fl4): 0.965, (fuel-level plane1 fl2): 0.965}
  (zoom plane1 city0 city0 fl4 fl1 fl3):
    success: 0.926
    effects: {(at plane1 city0): 0.986, (fuel-level plane1 fl4): 0.966, (fuel-level plane1 fl3): 0.966}
  (zoom plane1 city0 city0 fl4 fl1 fl4):
    success: 0.989
    effects: {(at plane1 city0): 0.952, (fuel-level plane1 fl4): 0.957}
  (zoom plane1 city0 city0 fl4 fl1 fl5):
    success: 0.936
    effects: {(at plane1 city0): 0.987, (fuel-level plane1 fl4): 0.998, (fuel-level plane1 fl5): 0.998}
  (zoom plane1 city0 city0 fl4 fl1 fl6):
    success: 0.942
    effects: {(at plane1 city0): 0.999, (fuel-level plane1 fl4): 0.982, (fuel-level plane1 fl6): 0.982}
  (zoom plane1 city0 city0 fl4 fl2 fl0):
    success: 0.92
    effects: {(at plane1 city0): 0.994, (fuel-level plane1 fl4): 0.967, (fuel-level plane1 fl0): 0.967}
  (zoom plane1 city0 city0 fl4 fl2 fl1):
    success: 0.977
    effects: {(at plane1 city0): 0.982, (fuel-level plane1 fl4): 0.957, (fuel-level plane1 fl1): 0.957}
  (zoom plane1 city0 city0 fl4 fl2 fl2):
    success: 0.938
    effects: {(at plane1 city0): 0.991, (fuel-level plane1 fl4): 0.98, (fuel-level plane1 fl2): 0.98}
  (zoom plane1 city0 city0 fl4 fl2 fl3):
    success: 0.907
    effects: {(at plane1 city0): 0.992, (fuel-level plane1 fl4): 0.989, (fuel-level plane1 fl3): 0.989}
  (zoom plane1 city0 city0 fl4 fl2 fl4):
    success: 0.941
    effects: {(at plane1 city0): 0.962, (fuel-level plane1 fl4): 0.967}
  (zoom plane1 city0 city0 fl4 fl2 fl5):
    success: 0.935
    effects: {(at plane1 city0): 0.95, (fuel-level plane1 fl4): 0.976, (fuel-level plane1 fl5): 0.976}
  (zoom plane1 city0 city0 fl4 fl2 fl6):
    success: 0.953
    effects: {(at plane1 city0): 0.999, (fuel-level plane1 fl4): 0.972, (fuel-level plane1 fl6): 0.972}
  (zoom plane1 city0 city0 fl4 fl3 fl0):
    success: 0.958
    effects: {(at plane1 city0): 0.957, (fuel-level plane1 fl4): 0.998, (fuel-level plane1 fl0): 0.998}
  (zoom plane1 city0 city0 fl4 fl3 fl1):
    success: 0.924
    effects: {(at plane1 city0): 0.976, (fuel-level plane1 fl4): 0.975, (fuel-level plane1 fl1): 0.975}
  (zoom plane1 city0 city0 fl4 fl3 fl2):
    success: 0.948
    effects: {(at plane1 city0): 0.995, (fuel-level plane1 fl4): 0.986, (fuel-level plane1 fl2): 0.986}
  (zoom plane1 city0 city0 fl4 fl3 fl3):
    success: 0.921
    effects: {(at plane1 city0): 0.965, (fuel-level plane1 fl4): 0.959, (fuel-level plane1 fl3): 0.959}
  (zoom plane1 city0 city0 fl4 fl3 fl4):
    success: 0.965
    effects: {(at plane1 city0): 0.954, (fuel-level plane1 fl4): 0.962}
  (zoom plane1 city0 city0 fl4 fl3 fl5):
    success: 0.955
    effects: {(at plane1 city0): 0.996, (fuel-level plane1 fl4): 0.967, (fuel-level plane1 fl5): 0.967}
  (zoom plane1 city0 city0 fl4 fl3 fl6):
    success: 0.931
    effects: {(at plane1 city0): 0.964, (fuel-level plane1 fl4): 0.973, (fuel-level plane1 fl6): 0.973}
  (zoom plane1 city0 city0 fl4 fl4 fl0):
    success: 0.929
    effects: {(at plane1 city0): 0.96, (fuel-level plane1 fl4): 0.969, (fuel-level plane1 fl0): 0.969}
  (zoom plane1 city0 city0 fl4 fl4 fl1):
    success: 0.935
    effects: {(at plane1 city0): 0.973, (fuel-level plane1 fl4): 0.982, (fuel-level plane1 fl1): 0.982}
  (zoom plane1 city0 city0 fl4 fl4 fl2):
    success: 0.938
    effects: {(at plane1 city0): 0.998, (fuel-level plane1 fl4): 0.971, (fuel-level plane1 fl2): 0.971}
  (zoom plane1 city0 city0 fl4 fl4 fl3):
    success: 0.965
    effects: {(at plane1 city0): 0.986, (fuel-level plane1 fl4): 0.999, (fuel-level plane1 fl3): 0.999}
  (zoom plane1 city0 city0 fl4 fl4 fl4):
    success: 0.977
    effects: {(at plane1 city0): 0.96, (fuel-level plane1 fl4): 0.979}
  (zoom plane1 city0 city0 fl4 fl4 fl5):
    success: 0.914
    effects: {(at plane1 city0): 0.963, (fuel-level plane1 fl4): 0.989, (fuel-level plane1 fl5): 0.989}
  (zoom plane1 city0 city0 fl4 fl4 fl6):
    success: 0.982
    effects: {(at plane1 city0): 0.959, (fuel-level plane1 fl4): 0.973, (fuel-level plane1 fl6): 0.973}
  (zoom plane1 city0 city0 fl4 fl5 fl0):
    success: 0.96
    effects: {(at plane1 city0): 0.998, (fuel-level plane1 fl4): 0.999, (fuel-level plane1 fl0): 0.999}
  (zoom plane1 city0 city0 fl4 fl5 fl1):
    success: 0.946
    effects: {(at plane1 city0): 0.979, (fuel-level plane1 fl4): 0.965, (fuel-level plane1 fl1): 0.965}
  (zoom plane1 city0 city0 fl4 fl5 fl2):
    success: 0.975
    effects: {(at plane1 city0): 0.955, (fuel-level plane1 fl4): 0.965, (fuel-level plane1 fl2): 0.965}
  (zoom plane1 city0 city0 fl4 fl5 fl3):
    success: 0.908
    effects: {(at plane1 city0): 0.951, (fuel-level plane1 fl4): 0.976, (fuel-level plane1 fl3): 0.976}
  (zoom plane1 city0 city0 fl4 fl5 fl4):
    success: 0.926
    effects: {(at plane1 city0): 0.965, (fuel-level plane1 fl4): 0.99}
  (zoom plane1 city0 city0 fl4 fl5 fl5):
    success: 0.986
    effects: {(at plane1 city0): 0.966, (fuel-level plane1 fl4): 0.988, (fuel-level plane1 fl5): 0.988}
  (zoom plane1 city0 city0 fl4 fl5 fl6):
    success: 0.982
    effects: {(fuel-level plane1 fl4): 0.975, (fuel-level plane1 fl6): 0.975}
  (zoom plane1 city0 city0 fl4 fl6 fl0):
    success: 0.973
    effects: {(at plane1 city0): 0.988, (fuel-level plane1 fl4): 0.974, (fuel-level plane1 fl0): 0.974}
  (zoom plane1 city0 city0 fl4 fl6 fl1):
    success: 0.98
    effects: {(at plane1 city0): 0.951, (fuel-level plane1 fl4): 0.986, (fuel-level plane1 fl1): 0.986}
  (zoom plane1 city0 city0 fl4 fl6 fl2):
    success: 0.979
    effects: {(at plane1 city0): 0.996, (fuel-level plane1 fl4): 0.958, (fuel-level plane1 fl2): 0.958}
  (zoom plane1 city0 city0 fl4 fl6 fl3):
    success: 0.938
    effects: {(at plane1 city0): 0.999, (fuel-level plane1 fl4): 0.978, (fuel-level plane1 fl3): 0.978}
  (zoom plane1 city0 city0 fl4 fl6 fl4):
    success: 0.94
    effects: {(at plane1 city0): 0.954, (fuel-level plane1 fl4): 0.954}
  (zoom plane1 city0 city0 fl4 fl6 fl5):
    success: 0.931
    effects: {(at plane1 city0): 0.998, (fuel-level plane1 fl4): 0.951, (fuel-level plane1 fl5): 0.951}
  (zoom plane1 city0 city0 fl4 fl6 fl6):
    success: 0.977
    effects: {(at plane1 city0): 0.957, (fuel-level plane1 fl4): 0.995, (fuel-level plane1 fl6): 0.995}
  (zoom plane1 city0 city0 fl5 fl0 fl0):
    success: 0.943
    effects: {(at plane1 city0): 0.966, (fuel-level plane1 fl5): 0.959, (fuel-level plane1 fl0): 0.959}
  (zoom plane1 city0 city0 fl5 fl0 fl1):
    success: 0.955
    effects: {(at plane1 city0): 0.983, (fuel-level plane1 fl5): 0.975, (fuel-level plane1 fl1): 0.975}
  (zoom plane1 city0 city0 fl5 fl0 fl2):
    success: 0.932
    effects: {(at plane1 city0): 0.952, (fuel-level plane1 fl5): 0.984, (fuel-level plane1 fl2): 0.984}
  (zoom plane1 city0 city0 fl5 fl0 fl3):
    success: 0.961
    effects: {(at plane1 city0): 0.989, (fuel-level plane1 fl5): 0.954, (fuel-level plane1 fl3): 0.954}
  (zoom plane1 city0 city0 fl5 fl0 fl4):
    success: 0.925
    effects: {(at plane1 city0): 0.972, (fuel-level plane1 fl5): 0.965, (fuel-level plane1 fl4): 0.965}
  (zoom plane1 city0 city0 fl5 fl0 fl5):
    success: 0.986
    effects: {(at plane1 city0): 0.981, (fuel-level plane1 fl5): 0.996}
  (zoom plane1 city0 city0 fl5 fl0 fl6):
    success: 0.931
    effects: {(at plane1 city0): 0.983, (fuel-level plane1 fl5): 0.955, (fuel-level plane1 fl6): 0.955}
  (zoom plane1 city0 city0 fl5 fl1 fl0):
    success: 0.989
    effects: {(at plane1 city0): 0.972, (fuel-level plane1 fl5): 0.963, (fuel-level plane1 fl0): 0.963}
  (zoom plane1 city0 city0 fl5 fl1 fl1):
    success: 0.931
    effects: {(at plane1 city0): 0.95, (fuel-level plane1 fl5): 0.953, (fuel-level plane1 fl1): 0.953}
  (zoom plane1 city0 city0 fl5 fl1 fl2):
    success: 0.983
    effects: {(at plane1 city0): 0.964, (fuel-level plane1 fl5): 0.954, (fuel-level plane1 fl2): 0.954}
  (zoom plane1 city0 city0 fl5 fl1 fl3):
    success: 0.947
    effects: {(at plane1 city0): 0.982, (fuel-level plane1 fl5): 0.965, (fuel-level plane1 fl3): 0.965}
  (zoom plane1 city0 city0 fl5 fl1 fl4):
    success: 0.906
    effects: {(at plane1 city0): 0.956, (fuel-level plane1 fl5): 0.967, (fuel-level plane1 fl4): 0.967}
  (zoom plane1 city0 city0 fl5 fl1 fl5):
    success: 0.939
    effects: {(at plane1 city0): 0.982, (fuel-level plane1 fl5): 0.998}
  (zoom plane1 city0 city0 fl5 fl1 fl6):
    success: 0.971
    effects: {(at plane1 city0): 0.965, (fuel-level plane1 fl5): 0.968, (fuel-level plane1 fl6): 0.968}
  (zoom plane1 city0 city0 fl5 fl2 fl0):
    success: 0.918
    effects: {(at plane1 city0): 0.952, (fuel-level plane1 fl5): 0.966, (fuel-level plane1 fl0): 0.966}
  (zoom plane1 city0 city0 fl5 fl2 fl1):
    success: 0.907
    effects: {(at plane1 city0): 0.98, (fuel-level plane1 fl5): 0.981, (fuel-level plane1 fl1): 0.981}
  (zoom plane1 city0 city0 fl5 fl2 fl2):
    success: 0.917
    effects: {(at plane1 city0): 0.982, (fuel-level plane1 fl5): 0.959, (fuel-level plane1 fl2): 0.959}
  (zoom plane1 city0 city0 fl5 fl2 fl3):
    success: 0.933
    effects: {(at plane1 city0): 0.987, (fuel-level plane1 fl5): 0.988, (fuel-level plane1 fl3): 0.988}
  (zoom plane1 city0 city0 fl5 fl2 fl4):
    success: 0.935
    effects: {(at plane1 city0): 0.973, (fuel-level plane1 fl5): 0.966, (fuel-level plane1 fl4): 0.966}
  (zoom plane1 city0 city0 fl5 fl2 fl5):
    success: 0.96
    effects: {(at plane1 city0): 0.981, (fuel-level plane1 fl5): 0.987}
  (zoom plane1 city0 city0 fl5 fl2 fl6):
    success: 0.917
    effects: {(at plane1 city0): 0.954, (fuel-level plane1 fl5): 0.974, (fuel-level plane1 fl6): 0.974}
  (zoom plane1 city0 city0 fl5 fl3 fl0):
    success: 0.931
    effects: {(at plane1 city0): 0.99, (fuel-level plane1 fl5): 0.961, (fuel-level plane1 fl0): 0.961}
  (zoom plane1 city0 city0 fl5 fl3 fl1):
    success: 0.927
    effects: {(at plane1 city0): 0.986, (fuel-level plane1 fl5): 0.991, (fuel-level plane1 fl1): 0.991}
  (zoom plane1 city0 city0 fl5 fl3 fl2):
    success: 0.918
    effects: {(at plane1 city0): 0.952, (fuel-level plane1 fl5): 0.993, (fuel-level plane1 fl2): 0.993}
  (zoom plane1 city0 city0 fl5 fl3 fl3):
    success: 0.902
    effects: {(at plane1 city0): 0.993, (fuel-level plane1 fl5): 0.981, (fuel-level plane1 fl3): 0.981}
  (zoom plane1 city0 city0 fl5 fl3 fl4):
    success: 0.94
    effects: {(at plane1 city0): 0.959, (fuel-level plane1 fl5): 0.965, (fuel-level plane1 fl4): 0.965}
  (zoom plane1 city0 city0 fl5 fl3 fl5):
    success: 0.986
    effects: {(at plane1 city0): 0.965, (fuel-level plane1 fl5): 0.974}
  (zoom plane1 city0 city0 fl5 fl3 fl6):
    success: 0.955
    effects: {(at plane1 city0): 0.971, (fuel-level plane1 fl5): 0.998, (fuel-level plane1 fl6): 0.998}
  (zoom plane1 city0 city0 fl5 fl4 fl0):
    success: 0.96
    effects: {(at plane1 city0): 0.953, (fuel-level plane1 fl5): 0.951, (fuel-level plane1 fl0): 0.951}
  (zoom plane1 city0 city0 fl5 fl4 fl1):
    success: 0.98
    effects: {(at plane1 city0): 0.989, (fuel-level plane1 fl5): 0.99, (fuel-level plane1 fl1): 0.99}
  (zoom plane1 city0 city0 fl5 fl4 fl2):
    success: 0.985
    effects: {(at plane1 city0): 0.954, (fuel-level plane1 fl5): 0.963, (fuel-level plane1 fl2): 0.963}
  (zoom plane1 city0 city0 fl5 fl4 fl3):
    success: 0.968
    effects: {(at plane1 city0): 0.987, (fuel-level plane1 fl5): 0.967, (fuel-level plane1 fl3): 0.967}
  (zoom plane1 city0 city0 fl5 fl4 fl4):
    success: 0.932
    effects: {(at plane1 city0): 0.996, (fuel-level plane1 fl5): 0.972, (fuel-level plane1 fl4): 0.972}
  (zoom plane1 city0 city0 fl5 fl4 fl5):
    success: 0.973
    effects: {(at plane1 city0): 0.991, (fuel-level plane1 fl5): 0.965}
  (zoom plane1 city0 city0 fl5 fl4 fl6):
    success: 0.924
    effects: {(at plane1 city0): 0.994, (fuel-level plane1 fl5): 0.997, (fuel-level plane1 fl6): 0.997}
  (zoom plane1 city0 city0 fl5 fl5 fl0):
    success: 0.929
    effects: {(at plane1 city0): 0.98, (fuel-level plane1 fl5): 0.954, (fuel-level plane1 fl0): 0.954}
  (zoom plane1 city0 city0 fl5 fl5 fl1):
    success: 0.967
    effects: {(at plane1 city0): 0.96, (fuel-level plane1 fl5): 0.972, (fuel-level plane1 fl1): 0.972}
  (zoom plane1 city0 city0 fl5 fl5 fl2):
    success: 0.962
    effects: {(at plane1 city0): 0.97, (fuel-level plane1 fl5): 0.997, (fuel-level plane1 fl2): 0.997}
  (zoom plane1 city0 city0 fl5 fl5 fl3):
    success: 0.952
    effects: {(at plane1 city0): 0.979, (fuel-level plane1 fl5): 0.976, (fuel-level plane1 fl3): 0.976}
  (zoom plane1 city0 city0 fl5 fl5 fl4):
    success: 0.99
    effects: {(at plane1 city0): 0.955, (fuel-level plane1 fl5): 0.969, (fuel-level plane1 fl4): 0.969}
  (zoom plane1 city0 city0 fl5 fl5 fl5):
    success: 0.92
    effects: {(at plane1 city0): 0.954, (fuel-level plane1 fl5): 0.984}
  (zoom plane1 city0 city0 fl5 fl5 fl6):
    success: 0.92
    effects: {(at plane1 city0): 0.957, (fuel-level plane1 fl5): 0.973, (fuel-level plane1 fl6): 0.973}
  (zoom plane1 city0 city0 fl5 fl6 fl0):
    success: 0.95
    effects: {(at plane1 city0): 0.995, (fuel-level plane1 fl5): 0.971, (fuel-level plane1 fl0): 0.971}
  (zoom plane1 city0 city0 fl5 fl6 fl1):
    success: 0.982
    effects: {(at plane1 city0): 0.972, (fuel-level plane1 fl5): 0.996, (fuel-level plane1 fl1): 0.996}
  (zoom plane1 city0 city0 fl5 fl6 fl2):
    success: 0.929
    effects: {(at plane1 city0): 0.986, (fuel-level plane1 fl5): 0.965, (fuel-level plane1 fl2): 0.965}
  (zoom plane1 city0 city0 fl5 fl6 fl3):
    success: 0.901
    effects: {(at plane1 city0): 0.952, (fuel-level plane1 fl5): 0.986, (fuel-level plane1 fl3): 0.986}
  (zoom plane1 city0 city0 fl5 fl6 fl4):
    success: 0.943
    effects: {(fuel-level plane1 fl5): 0.97, (fuel-level plane1 fl4): 0.97}
  (zoom plane1 city0 city0 fl5 fl6 fl5):
    success: 0.956
    effects: {(at plane1 city0): 0.993, (fuel-level plane1 fl5): 0.986}
  (zoom plane1 city0 city0 fl5 fl6 fl6):
    success: 0.905
    effects: {(at plane1 city0): 0.998, (fuel-level plane1 fl5): 0.954, (fuel-level plane1 fl6): 0.954}
  (zoom plane1 city0 city0 fl6 fl0 fl0):
    success: 0.931
    effects: {(at plane1 city0): 0.961, (fuel-level plane1 fl6): 0.995, (fuel-level plane1 fl0): 0.995}
  (zoom plane1 city0 city0 fl6 fl0 fl1):
    success: 0.972
    effects: {(at plane1 city0): 0.976}
  (zoom plane1 city0 city0 fl6 fl0 fl2):
    success: 0.912
    effects: {(at plane1 city0): 0.973, (fuel-level plane1 fl6): 0.95, (fuel-level plane1 fl2): 0.95}
  (zoom plane1 city0 city0 fl6 fl0 fl3):
    success: 0.969
    effects: {(at plane1 city0): 0.989, (fuel-level plane1 fl6): 0.986, (fuel-level plane1 fl3): 0.986}
  (zoom plane1 city0 city0 fl6 fl0 fl4):
    success: 0.98
    effects: {(at plane1 city0): 0.979, (fuel-level plane1 fl6): 0.968, (fuel-level plane1 fl4): 0.968}
  (zoom plane1 city0 city0 fl6 fl0 fl5):
    success: 0.946
    effects: {(at plane1 city0): 0.964, (fuel-level plane1 fl6): 0.971, (fuel-level plane1 fl5): 0.971}
  (zoom plane1 city0 city0 fl6 fl0 fl6):
    success: 0.984
    effects: {(at plane1 city0): 0.969, (fuel-level plane1 fl6): 0.97}
  (zoom plane1 city0 city0 fl6 fl1 fl0):
    success: 0.958
    effects: {(at plane1 city0): 0.959, (fuel-level plane1 fl6): 0.98, (fuel-level plane1 fl0): 0.98}
  (zoom plane1 city0 city0 fl6 fl1 fl1):
    success: 0.99
    effects: {(at plane1 city0): 0.96, (fuel-level plane1 fl6): 0.958, (fuel-level plane1 fl1): 0.958}
  (zoom plane1 city0 city0 fl6 fl1 fl2):
    success: 0.927
    effects: {(at plane1 city0): 0.953, (fuel-level plane1 fl6): 0.975, (fuel-level plane1 fl2): 0.975}
  (zoom plane1 city0 city0 fl6 fl1 fl3):
    success: 0.914
    effects: {(at plane1 city0): 0.976, (fuel-level plane1 fl6): 0.995, (fuel-level plane1 fl3): 0.995}
  (zoom plane1 city0 city0 fl6 fl1 fl4):
    success: 0.941
    effects: {(at plane1 city0): 0.977, (fuel-level plane1 fl6): 0.971, (fuel-level plane1 fl4): 0.971}
  (zoom plane1 city0 city0 fl6 fl1 fl5):
    success: 0.942
    effects: {(at plane1 city0): 0.959, (fuel-level plane1 fl6): 0.971, (fuel-level plane1 fl5): 0.971}
  (zoom plane1 city0 city0 fl6 fl1 fl6):
    success: 0.902
    effects: {(at plane1 city0): 0.97, (fuel-level plane1 fl6): 0.97}
  (zoom plane1 city0 city0 fl6 fl2 fl0):
    success: 0.925
    effects: {(at plane1 city0): 0.952, (fuel-level plane1 fl6): 0.999, (fuel-level plane1 fl0): 0.999}
  (zoom plane1 city0 city0 fl6 fl2 fl1):
    success: 0.927
    effects: {(at plane1 city0): 0.982, (fuel-level plane1 fl6): 0.977, (fuel-level plane1 fl1): 0.977}
  (zoom plane1 city0 city0 fl6 fl2 fl2):
    success: 0.912
    effects: {(at plane1 city0): 0.954, (fuel-level plane1 fl6): 0.963, (fuel-level plane1 fl2): 0.963}
  (zoom plane1 city0 city0 fl6 fl2 fl3):
    success: 0.981
    effects: {(at plane1 city0): 0.957, (fuel-level plane1 fl6): 0.99, (fuel-level plane1 fl3): 0.99}
  (zoom plane1 city0 city0 fl6 fl2 fl4):
    success: 0.919
    effects: {(at plane1 city0): 0.974, (fuel-level plane1 fl6): 0.955, (fuel-level plane1 fl4): 0.955}
  (zoom plane1 city0 city0 fl6 fl2 fl5):
    success: 0.954
    effects: {(at plane1 city0): 0.998, (fuel-level plane1 fl6): 0.966, (fuel-level plane1 fl5): 0.966}
  (zoom plane1 city0 city0 fl6 fl2 fl6):
    success: 0.986
    effects: {(at plane1 city0): 0.962, (fuel-level plane1 fl6): 0.964}
  (zoom plane1 city0 city0 fl6 fl3 fl0):
    success: 0.956
    effects: {(at plane1 city0): 0.979, (fuel-level plane1 fl6): 0.972, (fuel-level plane1 fl0): 0.972}
  (zoom plane1 city0 city0 fl6 fl3 fl1):
    success: 0.973
    effects: {(at plane1 city0): 0.979, (fuel-level plane1 fl6): 0.987, (fuel-level plane1 fl1): 0.987}
  (zoom plane1 city0 city0 fl6 fl3 fl2):
    success: 0.988
    effects: {(at plane1 city0): 0.951, (fuel-level plane1 fl6): 0.984, (fuel-level plane1 fl2): 0.984}
  (zoom plane1 city0 city0 fl6 fl3 fl3):
    success: 0.915
    effects: {(at plane1 city0): 0.951, (fuel-level plane1 fl6): 0.963, (fuel-level plane1 fl3): 0.963}
  (zoom plane1 city0 city0 fl6 fl3 fl4):
    success: 0.982
    effects: {(at plane1 city0): 0.977, (fuel-level plane1 fl6): 0.978, (fuel-level plane1 fl4): 0.978}
  (zoom plane1 city0 city0 fl6 fl3 fl5):
    success: 0.986
    effects: {(at plane1 city0): 0.969, (fuel-level plane1 fl6): 0.996, (fuel-level plane1 fl5): 0.996}
  (zoom plane1 city0 city0 fl6 fl3 fl6):
    success: 0.911
    effects: {(at plane1 city0): 0.982, (fuel-level plane1 fl6): 0.981}
  (zoom plane1 city0 city0 fl6 fl4 fl0):
    success: 0.966
    effects: {(at plane1 city0): 0.984, (fuel-level plane1 fl6): 0.994, (fuel-level plane1 fl0): 0.994}
  (zoom plane1 city0 city0 fl6 fl4 fl1):
    success: 0.966
    effects: {(at plane1 city0): 0.989, (fuel-level plane1 fl6): 0.979, (fuel-level plane1 fl1): 0.979}
  (zoom plane1 city0 city0 fl6 fl4 fl2):
    success: 0.976
    effects: {(at plane1 city0): 0.957, (fuel-level plane1 fl6): 0.974, (fuel-level plane1 fl2): 0.974}
  (zoom plane1 city0 city0 fl6 fl4 fl3):
    success: 0.964
    effects: {(fuel-level plane1 fl6): 0.998, (fuel-level plane1 fl3): 0.998}
  (zoom plane1 city0 city0 fl6 fl4 fl4):
    success: 0.93
    effects: {(at plane1 city0): 0.964, (fuel-level plane1 fl6): 0.957, (fuel-level plane1 fl4): 0.957}
  (zoom plane1 city0 city0 fl6 fl4 fl5):
    success: 0.986
    effects: {(at plane1 city0): 0.985, (fuel-level plane1 fl6): 0.997, (fuel-level plane1 fl5): 0.997}
  (zoom plane1 city0 city0 fl6 fl4 fl6):
    success: 0.972
    effects: {(at plane1 city0): 0.986, (fuel-level plane1 fl6): 0.976}
  (zoom plane1 city0 city0 fl6 fl5 fl0):
    success: 0.915
    effects: {(at plane1 city0): 0.981, (fuel-level plane1 fl6): 0.993, (fuel-level plane1 fl0): 0.993}
  (zoom plane1 city0 city0 fl6 fl5 fl1):
    success: 0.907
    effects: {(at plane1 city0): 0.999, (fuel-level plane1 fl6): 0.967, (fuel-level plane1 fl1): 0.967}
  (zoom plane1 city0 city0 fl6 fl5 fl2):
    success: 0.971
    effects: {(at plane1 city0): 0.99, (fuel-level plane1 fl6): 0.981, (fuel-level plane1 fl2): 0.981}
  (zoom plane1 city0 city0 fl6 fl5 fl3):
    success: 0.985
    effects: {(at plane1 city0): 0.979, (fuel-level plane1 fl6): 0.991, (fuel-level plane1 fl3): 0.991}
  (zoom plane1 city0 city0 fl6 fl5 fl4):
    success: 0.935
    effects: {(at plane1 city0): 0.982, (fuel-level plane1 fl6): 0.956, (fuel-level plane1 fl4): 0.956}
  (zoom plane1 city0 city0 fl6 fl5 fl5):
    success: 0.927
    effects: {(at plane1 city0): 0.968, (fuel-level plane1 fl6): 0.985, (fuel-level plane1 fl5): 0.985}
  (zoom plane1 city0 city0 fl6 fl5 fl6):
    success: 0.92
    effects: {(at plane1 city0): 0.963, (fuel-level plane1 fl6): 0.975}
  (zoom plane1 city0 city0 fl6 fl6 fl0):
    success: 0.975
    effects: {(at plane1 city0): 0.955, (fuel-level plane1 fl6): 0.968, (fuel-level plane1 fl0): 0.968}
  (zoom plane1 city0 city0 fl6 fl6 fl1):
    success: 0.949
    effects: {(at plane1 city0): 0.985, (fuel-level plane1 fl6): 0.968, (fuel-level plane1 fl1): 0.968}
  (zoom plane1 city0 city0 fl6 fl6 fl2):
    success: 0.943
    effects: {(at plane1 city0): 0.997, (fuel-level plane1 fl6): 0.984, (fuel-level plane1 fl2): 0.984}
  (zoom plane1 city0 city0 fl6 fl6 fl3):
    success: 0.981
    effects: {(at plane1 city0): 0.955, (fuel-level plane1 fl6): 0.966, (fuel-level plane1 fl3): 0.966}
  (zoom plane1 city0 city0 fl6 fl6 fl4):
    success: 0.981
    effects: {(at plane1 city0): 0.96, (fuel-level plane1 fl6): 0.969, (fuel-level plane1 fl4): 0.969}
  (zoom plane1 city0 city0 fl6 fl6 fl5):
    success: 0.901
    effects: {(at plane1 city0): 0.984, (fuel-level plane1 fl6): 0.972, (fuel-level plane1 fl5): 0.972}
  (zoom plane1 city0 city0 fl6 fl6 fl6):
    success: 0.981
    effects: {(at plane1 city0): 0.976, (fuel-level plane1 fl6): 0.992}
  (zoom plane1 city0 city1 fl0 fl0 fl0):
    success: 0.964
    effects: {(at plane1 city0): 0.993, (at plane1 city1): 0.993, (fuel-level plane1 fl0): 0.989}
  (zoom plane1 city0 city1 fl0 fl0 fl1):
    success: 0.91
    effects: {(at plane1 city0): 0.956, (at plane1 city1): 0.956, (fuel-level plane1 fl0): 0.958,
      (fuel-level plane1 fl1): 0.958}
  (zoom plane1 city0 city1 fl0 fl0 fl2):
    success: 0.944
    effects: {(at plane1 city0): 0.955, (at plane1 city1): 0.955, (fuel-level plane1 fl0): 0.95,
      (fuel-level plane1 fl2): 0.95}
  (zoom plane1 city0 city1 fl0 fl0 fl3):
    success: 0.977
    effects: {(at plane1 city0): 0.981, (at plane1 city1): 0.981, (fuel-level plane1 fl0): 0.997,
      (fuel-level plane1 fl3): 0.997}
  (zoom plane1 city0 city1 fl0 fl0 fl4):
    success: 0.947
    effects: {(at plane1 city0): 0.995, (at plane1 city1): 0.995, (fuel-level plane1 fl0): 0.952,
      (fuel-level plane1 fl4): 0.952}
  (zoom plane1 city0 city1 fl0 fl0 fl5):
    success: 0.987
    effects: {(at plane1 city0): 0.957, (at plane1 city1): 0.957, (fuel-level plane1 fl0): 0.956,
      (fuel-level plane1 fl5): 0.956}
  (zoom plane1 city0 city1 fl0 fl0 fl6):
    success: 0.967
    effects: {(at plane1 city0): 0.989, (at plane1 city1): 0.989, (fuel-level plane1 fl0): 0.998,
      (fuel-level plane1 fl6): 0.998}
  (zoom plane1 city0 city1 fl0 fl1 fl0):
    success: 0.917
    effects: {(at plane1 city0): 0.994, (at plane1 city1): 0.994, (fuel-level plane1 fl0): 0.968}
  (zoom plane1 city0 city1 fl0 fl1 fl1):
    success: 0.925
    effects: {(at plane1 city0): 0.988, (at plane1 city1): 0.988, (fuel-level plane1 fl0): 0.99,
      (fuel-level plane1 fl1): 0.99}
  (zoom plane1 city0 city1 fl0 fl1 fl2):
    success: 0.937
    effects: {(at plane1 city0): 0.987, (at plane1 city1): 0.987, (fuel-level plane1 fl0): 0.985,
      (fuel-level plane1 fl2): 0.985}
  (zoom plane1 city0 city1 fl0 fl1 fl3):
    success: 0.981
    effects: {(at plane1 city0): 0.979, (at plane1 city1): 0.979, (fuel-level plane1 fl0): 0.968,
      (fuel-level plane1 fl3): 0.968}
  (zoom plane1 city0 city1 fl0 fl1 fl4):
    success: 0.951
    effects: {(at plane1 city0): 0.984, (at plane1 city1): 0.984, (fuel-level plane1 fl0): 0.988,
      (fuel-level plane1 fl4): 0.988}
  (zoom plane1 city0 city1 fl0 fl1 fl5):
    success: 0.984
    effects: {(at plane1 city0): 0.953, (at plane1 city1): 0.953, (fuel-level plane1 fl0): 0.987,
      (fuel-level plane1 fl5): 0.987}
  (zoom plane1 city0 city1 fl0 fl1 fl6):
    success: 0.989
    effects: {(at plane1 city0): 0.972, (at plane1 city1): 0.972, (fuel-level plane1 fl0): 0.989,
      (fuel-level plane1 fl6): 0.989}
  (zoom plane1 city0 city1 fl0 fl2 fl0):
    success: 0.985
    effects: {(at plane1 city0): 0.967, (at plane1 city1): 0.967, (fuel-level plane1 fl0): 0.995}
  (zoom plane1 city0 city1 fl0 fl2 fl1):
    success: 0.953
    effects: {(at plane1 city0): 0.951, (at plane1 city1): 0.951, (fuel-level plane1 fl0): 0.958,
      (fuel-level plane1 fl1): 0.958}
  (zoom plane1 city0 city1 fl0 fl2 fl2):
    success: 0.976
    effects: {(at plane1 city0): 0.969, (at plane1 city1): 0.969, (fuel-level plane1 fl0): 0.979,
      (fuel-level plane1 fl2): 0.979}
  (zoom plane1 city0 city1 fl0 fl2 fl3):
    success: 0.953
    effects: {(at plane1 city0): 0.98, (at plane1 city1): 0.98, (fuel-level plane1 fl0): 0.995,
      (fuel-level plane1 fl3): 0.995}
  (zoom plane1 city0 city1 fl0 fl2 fl4):
    success: 0.98
    effects: {(at plane1 city0): 0.996, (at plane1 city1): 0.996, (fuel-level plane1 fl0): 0.951,
      (fuel-level plane1 fl4): 0.951}
  (zoom plane1 city0 city1 fl0 fl2 fl5):
    success: 0.927
    effects: {(at plane1 city0): 0.985, (at plane1 city1): 0.985, (fuel-level plane1 fl0): 0.998,
      (fuel-level plane1 fl5): 0.998}
  (zoom plane1 city0 city1 fl0 fl2 fl6):
    success: 0.91
    effects: {(at plane1 city0): 0.953, (at plane1 city1): 0.953, (fuel-level plane1 fl0): 0.995,
      (fuel-level plane1 fl6): 0.995}
  (zoom plane1 city0 city1 fl0 fl3 fl0):
    success: 0.919
    effects: {(at plane1 city0): 0.968, (at plane1 city1): 0.968, (fuel-level plane1 fl0): 0.956}
  (zoom plane1 city0 city1 fl0 fl3 fl1):
    success: 0.906
    effects: {(at plane1 city0): 0.976, (at plane1 city1): 0.976, (fuel-level plane1 fl0): 0.997,
      (fuel-level plane1 fl1): 0.997}
  (zoom plane1 city0 city1 fl0 fl3 fl2):
    success: 0.902
    effects: {(at plane1 city0): 0.997, (at plane1 city1): 0.997, (fuel-level plane1 fl0): 0.952,
      (fuel-level plane1 fl2): 0.952}
  (zoom plane1 city0 city1 fl0 fl3 fl3):
    success: 0.908
    effects: {(at plane1 city0): 0.972, (at plane1 city1): 0.972, (fuel-level plane1 fl0): 0.954,
      (fuel-level plane1 fl3): 0.954}
  (zoom plane1 city0 city1 fl0 fl3 fl4):
    success: 0.917
    effects: {(at plane1 city0): 0.978, (at plane1 city1): 0.978, (fuel-level plane1 fl0): 0.995,
      (fuel-level plane1 fl4): 0.995}
  (zoom plane1 city0 city1 fl0 fl3 fl5):
    success: 0.988
    effects: {(at plane1 city0): 0.969, (at plane1 city1): 0.969, (fuel-level plane1 fl0): 0.982,
      (fuel-level plane1 fl5): 0.982}
  (zoom plane1 city0 city1 fl0 fl3 fl6):
    success: 0.951
    effects: {(at plane1 city0): 0.959, (at plane1 city1): 0.959, (fuel-level plane1 fl0): 0.966,
      (fuel-level plane1 fl6): 0.966}
  (zoom plane1 city0 city1 fl0 fl4 fl0):
    success: 0.933
    effects: {(at plane1 city0): 0.982, (at plane1 city1): 0.982, (fuel-level plane1 fl0): 0.967}
  (zoom plane1 city0 city1 fl0 fl4 fl1):
    success: 0.99
    effects: {(at plane1 city0): 0.97, (at plane1 city1): 0.97, (fuel-level plane1 fl0): 0.952,
      (fuel-level plane1 fl1): 0.952}
  (zoom plane1 city0 city1 fl0 fl4 fl2):
    success: 0.955
    effects: {(at plane1 city0): 0.985, (at plane1 city1): 0.985, (fuel-level plane1 fl0): 0.98,
      (fuel-level plane1 fl2): 0.98}
  (zoom plane1 city0 city1 fl0 fl4 fl3):
    success: 0.984
    effects: {(at plane1 city0): 0.988, (at plane1 city1): 0.988, (fuel-level plane1 fl0): 0.971,
      (fuel-level plane1 fl3): 0.971}
  (zoom plane1 city0 city1 fl0 fl4 fl4):
    success: 0.944
    effects: {(at plane1 city0): 0.953, (at plane1 city1): 0.953, (fuel-level plane1 fl0): 0.957,
      (fuel-level plane1 fl4): 0.957}
  (zoom plane1 city0 city1 fl0 fl4 fl5):
    success: 0.946
    effects: {(at plane1 city0): 0.993, (at plane1 city1): 0.993, (fuel-level plane1 fl0): 0.999,
      (fuel-level plane1 fl5): 0.999}
  (zoom plane1 city0 city1 fl0 fl4 fl6):
    success: 0.932
    effects: {(at plane1 city0): 0.985, (at plane1 city1): 0.985, (fuel-level plane1 fl0): 0.953,
      (fuel-level plane1 fl6): 0.953}
  (zoom plane1 city0 city1 fl0 fl5 fl0):
    success: 0.914
    effects: {(at plane1 city0): 0.967, (at plane1 city1): 0.967, (fuel-level plane1 fl0): 0.987}
  (zoom plane1 city0 city1 fl0 fl5 fl1):
    success: 0.979
    effects: {(at plane1 city0): 0.963, (at plane1 city1): 0.963, (fuel-level plane1 fl0): 0.955,
      (fuel-level plane1 fl1): 0.955}
  (zoom plane1 city0 city1 fl0 fl5 fl2):
    success: 0.983
    effects: {(at plane1 city0): 0.976, (at plane1 city1): 0.976, (fuel-level plane1 fl0): 0.971,
      (fuel-level plane1 fl2): 0.971}
  (zoom plane1 city0 city1 fl0 fl5 fl3):
    success: 0.943
    effects: {(at plane1 city0): 0.988, (at plane1 city1): 0.988, (fuel-level plane1 fl0): 0.987,
      (fuel-level plane1 fl3): 0.987}
  (zoom plane1 city0 city1 fl0 fl5 fl4):
    success: 0.941
    effects: {(at plane1 city0): 0.99, (at plane1 city1): 0.99}
  (zoom plane1 city0 city1 fl0 fl5 fl5):
    success: 0.941
    effects: {(at plane1 city0): 0.968, (at plane1 city1): 0.968, (fuel-level plane1 fl0): 0.974,
      (fuel-level plane1 fl5): 0.974}
  (zoom plane1 city0 city1 fl0 fl5 fl6):
    success: 0.967
    effects: {(at plane1 city0): 0.972, (at plane1 city1): 0.972, (fuel-level plane1 fl0): 0.989,
      (fuel-level plane1 fl6): 0.989}
  (zoom plane1 city0 city1 fl0 fl6 fl0):
    success: 0.916
    effects: {(at plane1 city0): 0.968, (at plane1 city1): 0.968, (fuel-level plane1 fl0): 0.979}
  (zoom plane1 city0 city1 fl0 fl6 fl1):
    success: 0.916
    effects: {(at plane1 city0): 0.962, (at plane1 city1): 0.962, (fuel-level plane1 fl0): 0.986,
      (fuel-level plane1 fl1): 0.986}
  (zoom plane1 city0 city1 fl0 fl6 fl2):
    success: 0.96
    effects: {(at plane1 city0): 0.978, (at plane1 city1): 0.978, (fuel-level plane1 fl0): 0.985,
      (fuel-level plane1 fl2): 0.985}
  (zoom plane1 city0 city1 fl0 fl6 fl3):
    success: 0.942
    effects: {(at plane1 city0): 0.984, (at plane1 city1): 0.984, (fuel-level plane1 fl0): 0.979,
      (fuel-level plane1 fl3): 0.979}
  (zoom plane1 city0 city1 fl0 fl6 fl4):
    success: 0.921
    effects: {(at plane1 city0): 0.963, (at plane1 city1): 0.963, (fuel-level plane1 fl0): 0.974,
      (fuel-level plane1 fl4): 0.974}
  (zoom plane1 city0 city1 fl0 fl6 fl5):
    success: 0.957
    effects: {(at plane1 city0): 0.956, (at plane1 city1): 0.956, (fuel-level plane1 fl0): 0.984,
      (fuel-level plane1 fl5): 0.984}
  (zoom plane1 city0 city1 fl0 fl6 fl6):
    success: 0.969
    effects: {(at plane1 city0): 0.987, (at plane1 city1): 0.987, (fuel-level plane1 fl0): 0.99,
      (fuel-level plane1 fl6): 0.99}
  (zoom plane1 city0 city1 fl1 fl0 fl0):
    success: 0.98
    effects: {(at plane1 city0): 0.989, (at plane1 city1): 0.989, (fuel-level plane1 fl1): 0.999,
      (fuel-level plane1 fl0): 0.999}
  (zoom plane1 city0 city1 fl1 fl0 fl1):
    success: 0.972
    effects: {(at plane1 city0): 0.977, (at plane1 city1): 0.977, (fuel-level plane1 fl1): 0.991}
  (zoom plane1 city0 city1 fl1 fl0 fl2):
    success: 0.916
    effects: {(at plane1 city0): 0.978, (at plane1 city1): 0.978, (fuel-level plane1 fl1): 0.962,
      (fuel-level plane1 fl2): 0.962}
  (zoom plane1 city0 city1 fl1 fl0 fl3):
    success: 0.97
    effects: {(at plane1 city0): 0.96, (at plane1 city1): 0.96, (fuel-level plane1 fl1): 0.982,
      (fuel-level plane1 fl3): 0.982}
  (zoom plane1 city0 city1 fl1 fl0 fl4):
    success: 0.97
    effects: {(at plane1 city0): 0.993, (at plane1 city1): 0.993, (fuel-level plane1 fl1): 0.95,
      (fuel-level plane1 fl4): 0.95}
  (zoom plane1 city0 city1 fl1 fl0 fl5):
    success: 0.927
    effects: {(at plane1 city0): 0.968, (at plane1 city1): 0.968, (fuel-level plane1 fl1): 0.957,
      (fuel-level plane1 fl5): 0.957}
  (zoom plane1 city0 city1 fl1 fl0 fl6):
    success: 0.911
    effects: {(at plane1 city0): 0.971, (at plane1 city1): 0.971, (fuel-level plane1 fl1): 0.992,
      (fuel-level plane1 fl6): 0.992}
  (zoom plane1 city0 city1 fl1 fl1 fl0):
    success: 0.979
    effects: {(at plane1 city0): 0.961, (at plane1 city1): 0.961, (fuel-level plane1 fl1): 0.991,
      (fuel-level plane1 fl0): 0.991}
  (zoom plane1 city0 city1 fl1 fl1 fl1):
    success: 0.91
    effects: {(fuel-level plane1 fl1): 0.965}
  (zoom plane1 city0 city1 fl1 fl1 fl2):
    success: 0.97
    effects: {(at plane1 city0): 0.974, (at plane1 city1): 0.974, (fuel-level plane1 fl1): 0.969,
      (fuel-level plane1 fl2): 0.969}
  (zoom plane1 city0 city1 fl1 fl1 fl3):
    success: 0.978
    effects: {(at plane1 city0): 0.987, (at plane1 city1): 0.987, (fuel-level plane1 fl1): 0.954,
      (fuel-level plane1 fl3): 0.954}
  (zoom plane1 city0 city1 fl1 fl1 fl4):
    success: 0.988
    effects: {(at plane1 city0): 0.959, (at plane1 city1): 0.959, (fuel-level plane1 fl1): 0.964,
      (fuel-level plane1 fl4): 0.964}
  (zoom plane1 city0 city1 fl1 fl1 fl5):
    success: 0.957
    effects: {(at plane1 city0): 0.994, (at plane1 city1): 0.994, (fuel-level plane1 fl1): 0.953,
      (fuel-level plane1 fl5): 0.953}
  (zoom plane1 city0 city1 fl1 fl1 fl6):
    success: 0.935
    effects: {(at plane1 city0): 0.963, (at plane1 city1): 0.963, (fuel-level plane1 fl1): 0.974,
      (fuel-level plane1 fl6): 0.974}
  (zoom plane1 city0 city1 fl1 fl2 fl0):
    success: 0.964
    effects: {(at plane1 city0): 0.979, (at plane1 city1): 0.979, (fuel-level plane1 fl1): 0.973,
      (fuel-level plane1 fl0): 0.973}
  (zoom plane1 city0 city1 fl1 fl2 fl1):
    success: 0.945
    effects: {(at plane1 city0): 0.996, (at plane1 city1): 0.996, (fuel-level plane1 fl1): 0.994}
  (zoom plane1 city0 city1 fl1 fl2 fl2):
    success: 0.946
    effects: {(at plane1 city0): 0.952, (at plane1 city1): 0.952, (fuel-level plane1 fl1): 0.956,
      (fuel-level plane1 fl2): 0.956}
  (zoom plane1 city0 city1 fl1 fl2 fl3):
    success: 0.924
    effects: {(at plane1 city0): 0.994, (at plane1 city1): 0.994, (fuel-level plane1 fl1): 0.967,
      (fuel-level plane1 fl3): 0.967}
  (zoom plane1 city0 city1 fl1 fl2 fl4):
    success: 0.951
    effects: {(at plane1 city0): 0.994, (at plane1 city1): 0.994, (fuel-level plane1 fl1): 0.952,
      (fuel-level plane1 fl4): 0.952}
  (zoom plane1 city0 city1 fl1 fl2 fl5):
    success: 0.951
    effects: {(at plane1 city0): 0.952, (at plane1 city1): 0.952, (fuel-level plane1 fl1): 0.97,
      (fuel-level plane1 fl5): 0.97}
  (zoom plane1 city0 city1 fl1 fl2 fl6):
    success: 0.958
    effects: {(at plane1 city0): 0.961, (at plane1 city1): 0.961, (fuel-level plane1 fl1): 0.983,
      (fuel-level plane1 fl6): 0.983}
  (zoom plane1 city0 city1 fl1 fl3 fl0):
    success: 0.954
    effects: {(at plane1 city0): 0.982, (at plane1 city1): 0.982, (fuel-level plane1 fl1): 0.968,
      (fuel-level plane1 fl0): 0.968}
  (zoom plane1 city0 city1 fl1 fl3 fl1):
    success: 0.901
    effects: {(at plane1 city0): 0.999, (at plane1 city1): 0.999, (fuel-level plane1 fl1): 0.951}
  (zoom plane1 city0 city1 fl1 fl3 fl2):
    success: 0.903
    effects: {(at plane1 city0): 0.988, (at plane1 city1): 0.988, (fuel-level plane1 fl1): 0.978,
      (fuel-level plane1 fl2): 0.978}
  (zoom plane1 city0 city1 fl1 fl3 fl3):
    success: 0.971
    effects: {(at plane1 city0): 0.954, (at plane1 city1): 0.954, (fuel-level plane1 fl1): 0.97,
      (fuel-level plane1 fl3): 0.97}
  (zoom plane1 city0 city1 fl1 fl3 fl4):
    success: 0.969
    effects: {(at plane1 city0): 0.958, (at plane1 city1): 0.958, (fuel-level plane1 fl1): 0.965,
      (fuel-level plane1 fl4): 0.965}
  (zoom plane1 city0 city1 fl1 fl3 fl5):
    success: 0.967
    effects: {(at plane1 city0): 0.957, (at plane1 city1): 0.957, (fuel-level plane1 fl1): 0.975,
      (fuel-level plane1 fl5): 0.975}
  (zoom plane1 city0 city1 fl1 fl3 fl6):
    success: 0.959
    effects: {(at plane1 city0): 0.988, (at plane1 city1): 0.988, (fuel-level plane1 fl1): 0.994,
      (fuel-level plane1 fl6): 0.994}
  (zoom plane1 city0 city1 fl1 fl4 fl0):
    success: 0.927
    effects: {(at plane1 city0): 0.965, (at plane1 city1): 0.965, (fuel-level plane1 fl1): 0.999,
      (fuel-level plane1 fl0): 0.999}
  (zoom plane1 city0 city1 fl1 fl4 fl1):
    success: 0.938
    effects: {(at plane1 city0): 0.984, (at plane1 city1): 0.984, (fuel-level plane1 fl1): 0.977}
  (zoom plane1 city0 city1 fl1 fl4 fl2):
    success: 0.965
    effects: {(at plane1 city0): 0.961, (at plane1 city1): 0.961, (fuel-level plane1 fl1): 0.965,
      (fuel-level plane1 fl2): 0.965}
  (zoom plane1 city0 city1 fl1 fl4 fl3):
    success: 0.95
    effects: {(at plane1 city0): 0.981, (at plane1 city1): 0.981, (fuel-level plane1 fl1): 0.97,
      (fuel-level plane1 fl3): 0.97}
  (zoom plane1 city0 city1 fl1 fl4 fl4):
    success: 0.963
    effects: {(at plane1 city0): 0.956, (at plane1 city1): 0.956, (fuel-level plane1 fl1): 0.995,
      (fuel-level plane1 fl4): 0.995}
  (zoom plane1 city0 city1 fl1 fl4 fl5):
    success: 0.925
    effects: {(at plane1 city0): 0.987, (at plane1 city1): 0.987, (fuel-level plane1 fl1): 0.98,
      (fuel-level plane1 fl5): 0.98}
  (zoom plane1 city0 city1 fl1 fl4 fl6):
    success: 0.901
    effects: {(at plane1 city0): 0.964, (at plane1 city1): 0.964, (fuel-level plane1 fl1): 0.989,
      (fuel-level plane1 fl6): 0.989}
  (zoom plane1 city0 city1 fl1 fl5 fl0):
    success: 0.946
    effects: {(at plane1 city0): 0.969, (at plane1 city1): 0.969, (fuel-level plane1 fl1): 0.952,
      (fuel-level plane1 fl0): 0.952}
  (zoom plane1 city0 city1 fl1 fl5 fl1):
    success: 0.932
    effects: {(at plane1 city0): 0.973, (at plane1 city1): 0.973, (fuel-level plane1 fl1): 0.988}
  (zoom plane1 city0 city1 fl1 fl5 fl2):
    success: 0.907
    effects: {(at plane1 city0): 0.991, (at plane1 city1): 0.991, (fuel-level plane1 fl1): 0.977,
      (fuel-level plane1 fl2): 0.977}
  (zoom plane1 city0 city1 fl1 fl5 fl3):
    success: 0.957
    effects: {(at plane1 city0): 0.963, (at plane1 city1): 0.963, (fuel-level plane1 fl1): 0.975,
      (fuel-level plane1 fl3): 0.975}
  (zoom plane1 city0 city1 fl1 fl5 fl4):
    success: 0.931
    effects: {(at plane1 city0): 0.959, (at plane1 city1): 0.959, (fuel-level plane1 fl1): 0.983,
      (fuel-level plane1 fl4): 0.983}
  (zoom plane1 city0 city1 fl1 fl5 fl5):
    success: 0.941
    effects: {(at plane1 city0): 0.975, (at plane1 city1): 0.975, (fuel-level plane1 fl1): 0.973,
      (fuel-level plane1 fl5): 0.973}
  (zoom plane1 city0 city1 fl1 fl5 fl6):
    success: 0.969
    effects: {(at plane1 city0): 0.996, (at plane1 city1): 0.996, (fuel-level plane1 fl1): 0.983,
      (fuel-level plane1 fl6): 0.983}
  (zoom plane1 city0 city1 fl1 fl6 fl0):
    success: 0.923
    effects: {(at plane1 city0): 0.977, (at plane1 city1): 0.977, (fuel-level plane1 fl1): 0.989,
      (fuel-level plane1 fl0): 0.989}
  (zoom plane1 city0 city1 fl1 fl6 fl1):
    success: 0.966
    effects: {(at plane1 city0): 0.981, (at plane1 city1): 0.981, (fuel-level plane1 fl1): 0.956}
  (zoom plane1 city0 city1 fl1 fl6 fl2):
    success: 0.972
    effects: {(at plane1 city0): 0.958, (at plane1 city1): 0.958, (fuel-level plane1 fl1): 0.97,
      (fuel-level plane1 fl2): 0.97}
  (zoom plane1 city0 city1 fl1 fl6 fl3):
    success: 0.905
    effects: {(at plane1 city0): 0.969, (at plane1 city1): 0.969, (fuel-level plane1 fl1): 0.953,
      (fuel-level plane1 fl3): 0.953}
  (zoom plane1 city0 city1 fl1 fl6 fl4):
    success: 0.947
    effects: {(at plane1 city0): 0.998, (at plane1 city1): 0.998, (fuel-level plane1 fl1): 0.961,
      (fuel-level plane1 fl4): 0.961}
  (zoom plane1 city0 city1 fl1 fl6 fl5):
    success: 0.938
    effects: {(at plane1 city0): 0.968, (at plane1 city1): 0.968, (fuel-level plane1 fl1): 0.968,
      (fuel-level plane1 fl5): 0.968}
  (zoom plane1 city0 city1 fl1 fl6 fl6):
    success: 0.987
    effects: {(at plane1 city0): 0.96, (at plane1 city1): 0.96, (fuel-level plane1 fl1): 0.965,
      (fuel-level plane1 fl6): 0.965}
  (zoom plane1 city0 city1 fl2 fl0 fl0):
    success: 0.932
    effects: {(at plane1 city0): 0.996, (at plane1 city1): 0.996, (fuel-level plane1 fl2): 0.953,
      (fuel-level plane1 fl0): 0.953}
  (zoom plane1 city0 city1 fl2 fl0 fl1):
    success: 0.938
    effects: {(at plane1 city0): 0.989, (at plane1 city1): 0.989, (fuel-level plane1 fl2): 0.978,
      (fuel-level plane1 fl1): 0.978}
  (zoom plane1 city0 city1 fl2 fl0 fl2):
    success: 0.922
    effects: {(at plane1 city0): 0.951, (at plane1 city1): 0.951, (fuel-level plane1 fl2): 0.954}
  (zoom plane1 city0 city1 fl2 fl0 fl3):
    success: 0.954
    effects: {(at plane1 city0): 0.99, (at plane1 city1): 0.99, (fuel-level plane1 fl2): 0.977,
      (fuel-level plane1 fl3): 0.977}
  (zoom plane1 city0 city1 fl2 fl0 fl4):
    success: 0.934
    effects: {(at plane1 city0): 0.96, (at plane1 city1): 0.96, (fuel-level plane1 fl2): 0.969,
      (fuel-level plane1 fl4): 0.969}
  (zoom plane1 city0 city1 fl2 fl0 fl5):
    success: 0.986
    effects: {(at plane1 city0): 0.998, (at plane1 city1): 0.998, (fuel-level plane1 fl2): 0.95,
      (fuel-level plane1 fl5): 0.95}
  (zoom plane1 city0 city1 fl2 fl0 fl6):
    success: 0.945
    effects: {(at plane1 city0): 0.994, (at plane1 city1): 0.994, (fuel-level plane1 fl2): 0.98,
      (fuel-level plane1 fl6): 0.98}
  (zoom plane1 city0 city1 fl2 fl1 fl0):
    success: 0.939
    effects: {(at plane1 city0): 0.967, (at plane1 city1): 0.967, (fuel-level plane1 fl2): 0.977,
      (fuel-level plane1 fl0): 0.977}
  (zoom plane1 city0 city1 fl2 fl1 fl1):
    success: 0.93
    effects: {(at plane1 city0): 0.95, (at plane1 city1): 0.95, (fuel-level plane1 fl2): 0.982,
      (fuel-level plane1 fl1): 0.982}
  (zoom plane1 city0 city1 fl2 fl1 fl2):
    success: 0.935
    effects: {(at plane1 city0): 0.983, (at plane1 city1): 0.983, (fuel-level plane1 fl2): 0.985}
  (zoom plane1 city0 city1 fl2 fl1 fl3):
    success: 0.905
    effects: {(at plane1 city0): 0.984, (at plane1 city1): 0.984, (fuel-level plane1 fl2): 0.973,
      (fuel-level plane1 fl3): 0.973}
  (zoom plane1 city0 city1 fl2 fl1 fl4):
    success: 0.945
    effects: {(at plane1 city0): 0.953, (at plane1 city1): 0.953, (fuel-level plane1 fl2): 0.972,
      (fuel-level plane1 fl4): 0.972}
  (zoom plane1 city0 city1 fl2 fl1 fl5):
    success: 0.973
    effects: {(at plane1 city0): 0.999, (at plane1 city1): 0.999, (fuel-level plane1 fl2): 0.974,
      (fuel-level plane1 fl5): 0.974}
  (zoom plane1 city0 city1 fl2 fl1 fl6):
    success: 0.915
    effects: {(at plane1 city0): 0.976, (at plane1 city1): 0.976, (fuel-level plane1 fl2): 0.977,
      (fuel-level plane1 fl6): 0.977}
  (zoom plane1 city0 city1 fl2 fl2 fl0):
    success: 0.942
    effects: {(at plane1 city0): 0.957, (at plane1 city1): 0.957, (fuel-level plane1 fl2): 0.989,
      (fuel-level plane1 fl0): 0.989}
  (zoom plane1 city0 city1 fl2 fl2 fl1):
    success: 0.931
    effects: {(at plane1 city0): 0.979, (at plane1 city1): 0.979, (fuel-level plane1 fl2): 0.981,
      (fuel-level plane1 fl1): 0.981}
  (zoom plane1 city0 city1 fl2 fl2 fl2):
    success: 0.967
    effects: {(at plane1 city0): 0.968, (at plane1 city1): 0.968, (fuel-level plane1 fl2): 0.959}
  (zoom plane1 city0 city1 fl2 fl2 fl3):
    success: 0.976
    effects: {(at plane1 city0): 0.977, (at plane1 city1): 0.977, (fuel-level plane1 fl2): 0.96,
      (fuel-level plane1 fl3): 0.96}
  (zoom plane1 city0 city1 fl2 fl2 fl4):
    success: 0.956
    effects: {(at plane1 city0): 0.965, (at plane1 city1): 0.965, (fuel-level plane1 fl2): 0.987,
      (fuel-level plane1 fl4): 0.987}
  (zoom plane1 city0 city1 fl2 fl2 fl5):
    success: 0.978
    effects: {(fuel-level plane1 fl2): 0.979, (fuel-level plane1 fl5): 0.979}
  (zoom plane1 city0 city1 fl2 fl2 fl6):
    success: 0.989
    effects: {(at plane1 city0): 0.974, (at plane1 city1): 0.974, (fuel-level plane1 fl2): 0.973,
      (fuel-level plane1 fl6): 0.973}
  (zoom plane1 city0 city1 fl2 fl3 fl0):
    success: 0.941
    effects: {(at plane1 city0): 0.966, (at plane1 city1): 0.966, (fuel-level plane1 fl2): 0.994,
      (fuel-level plane1 fl0): 0.994}
  (zoom plane1 city0 city1 fl2 fl3 fl1):
    success: 0.942
    effects: {(at plane1 city0): 0.972, (at plane1 city1): 0.972, (fuel-level plane1 fl2): 0.955,
      (fuel-level plane1 fl1): 0.955}
  (zoom plane1 city0 city1 fl2 fl3 fl2):
    success: 0.947
    effects: {(at plane1 city0): 0.99, (at plane1 city1): 0.99, (fuel-level plane1 fl2): 0.95}
  (zoom plane1 city0 city1 fl2 fl3 fl3):
    success: 0.964
    effects: {(at plane1 city0): 0.956, (at plane1 city1): 0.956, (fuel-level plane1 fl2): 0.996,
      (fuel-level plane1 fl3): 0.996}
  (zoom plane1 city0 city1 fl2 fl3 fl4):
    success: 0.966
    effects: {(at plane1 city0): 0.979, (at plane1 city1): 0.979, (fuel-level plane1 fl2): 0.973,
      (fuel-level plane1 fl4): 0.973}
  (zoom plane1 city0 city1 fl2 fl3 fl5):
    success: 0.983
    effects: {(at plane1 city0): 0.958, (at plane1 city1): 0.958, (fuel-level plane1 fl2): 0.953,
      (fuel-level plane1 fl5): 0.953}
  (zoom plane1 city0 city1 fl2 fl3 fl6):
    success: 0.969
    effects: {(at plane1 city0): 0.962, (at plane1 city1): 0.962, (fuel-level plane1 fl2): 0.96,
      (fuel-level plane1 fl6): 0.96}
  (zoom plane1 city0 city1 fl2 fl4 fl0):
    success: 0.927
    effects: {(at plane1 city0): 0.966, (at plane1 city1): 0.966, (fuel-level plane1 fl2): 0.973,
      (fuel-level plane1 fl0): 0.973}
  (zoom plane1 city0 city1 fl2 fl4 fl1):
    success: 0.963
    effects: {(at plane1 city0): 0.973, (at plane1 city1): 0.973, (fuel-level plane1 fl2): 0.964,
      (fuel-level plane1 fl1): 0.964}
  (zoom plane1 city0 city1 fl2 fl4 fl2):
    success: 0.948
    effects: {(at plane1 city0): 0.951, (at plane1 city1): 0.951, (fuel-level plane1 fl2): 0.967}
  (zoom plane1 city0 city1 fl2 fl4 fl3):
    success: 0.944
    effects: {(at plane1 city0): 0.997, (at plane1 city1): 0.997, (fuel-level plane1 fl2): 0.964,
      (fuel-level plane1 fl3): 0.964}
  (zoom plane1 city0 city1 fl2 fl4 fl4):
    success: 0.948
    effects: {(at plane1 city0): 0.976, (at plane1 city1): 0.976, (fuel-level plane1 fl2): 0.997,
      (fuel-level plane1 fl4): 0.997}
  (zoom plane1 city0 city1 fl2 fl4 fl5):
    success: 0.908
    effects: {(at plane1 city0): 0.966, (at plane1 city1): 0.966, (fuel-level plane1 fl2): 0.981,
      (fuel-level plane1 fl5): 0.981}
  (zoom plane1 city0 city1 fl2 fl4 fl6):
    success: 0.937
    effects: {(at plane1 city0): 0.985, (at plane1 city1): 0.985, (fuel-level plane1 fl2): 0.985,
      (fuel-level plane1 fl6): 0.985}
  (zoom plane1 city0 city1 fl2 fl5 fl0):
    success: 0.971
    effects: {(at plane1 city0): 0.951, (at plane1 city1): 0.951, (fuel-level plane1 fl2): 0.992,
      (fuel-level plane1 fl0): 0.992}
  (zoom plane1 city0 city1 fl2 fl5 fl1):
    success: 0.966
    effects: {(at plane1 city0): 0.957, (at plane1 city1): 0.957, (fuel-level plane1 fl2): 0.95,
      (fuel-level plane1 fl1): 0.95}
  (zoom plane1 city0 city1 fl2 fl5 fl2):
    success: 0.933
    effects: {(at plane1 city0): 0.99, (at plane1 city1): 0.99, (fuel-level plane1 fl2): 0.983}
  (zoom plane1 city0 city1 fl2 fl5 fl3):
    success: 0.949
    effects: {(at plane1 city0): 0.958, (at plane1 city1): 0.958, (fuel-level plane1 fl2): 0.958,
      (fuel-level plane1 fl3): 0.958}
  (zoom plane1 city0 city1 fl2 fl5 fl4):
    success: 0.916
    effects: {(at plane1 city0): 0.965, (at plane1 city1): 0.965, (fuel-level plane1 fl2): 0.984,
      (fuel-level plane1 fl4): 0.984}
  (zoom plane1 city0 city1 fl2 fl5 fl5):
    success: 0.921
    effects: {(at plane1 city0): 0.993, (at plane1 city1): 0.993, (fuel-level plane1 fl2): 0.959,
      (fuel-level plane1 fl5): 0.959}
  (zoom plane1 city0 city1 fl2 fl5 fl6):
    success: 0.967
    effects: {(at plane1 city0): 0.955, (at plane1 city1): 0.955, (fuel-level plane1 fl2): 0.975,
      (fuel-level plane1 fl6): 0.975}
  (zoom plane1 city0 city1 fl2 fl6 fl0):
    success: 0.914
    effects: {(at plane1 city0): 0.954, (at plane1 city1): 0.954, (fuel-level plane1 fl2): 0.987,
      (fuel-level plane1 fl0): 0.987}
  (zoom plane1 city0 city1 fl2 fl6 fl1):
    success: 0.952
    effects: {(at plane1 city0): 0.955, (at plane1 city1): 0.955, (fuel-level plane1 fl2): 0.954,
      (fuel-level plane1 fl1): 0.954}
  (zoom plane1 city0 city1 fl2 fl6 fl2):
    success: 0.904
    effects: {(at plane1 city0): 0.958, (at plane1 city1): 0.958, (fuel-level plane1 fl2): 0.971}
  (zoom plane1 city0 city1 fl2 fl6 fl3):
    success: 0.937
    effects: {(at plane1 city0): 0.958, (at plane1 city1): 0.958}
  (zoom plane1 city0 city1 fl2 fl6 fl4):
    success: 0.914
    effects: {(at plane1 city0): 0.981, (at plane1 city1): 0.981, (fuel-level plane1 fl2): 0.981,
      (fuel-level plane1 fl4): 0.981}
  (zoom plane1 city0 city1 fl2 fl6 fl5):
    success: 0.907
    effects: {(at plane1 city0): 0.988, (at plane1 city1): 0.988, (fuel-level plane1 fl2): 0.951,
      (fuel-level plane1 fl5): 0.951}
  (zoom plane1 city0 city1 fl2 fl6 fl6):
    success: 0.956
    effects: {(at plane1 city0): 0.969, (at plane1 city1): 0.969, (fuel-level plane1 fl2): 0.981,
      (fuel-level plane1 fl6): 0.981}
  (zoom plane1 city0 city1 fl3 fl0 fl0):
    success: 0.969
    effects: {(at plane1 city0): 0.982, (at plane1 city1): 0.982, (fuel-level plane1 fl3): 0.99,
      (fuel-level plane1 fl0): 0.99}
  (zoom plane1 city0 city1 fl3 fl0 fl1):
    success: 0.956
    effects: {(at plane1 city0): 0.964, (at plane1 city1): 0.964, (fuel-level plane1 fl3): 0.979,
      (fuel-level plane1 fl1): 0.979}
  (zoom plane1 city0 city1 fl3 fl0 fl2):
    success: 0.958
    effects: {(at plane1 city0): 0.963, (at plane1 city1): 0.963, (fuel-level plane1 fl3): 0.968,
      (fuel-level plane1 fl2): 0.968}
  (zoom plane1 city0 city1 fl3 fl0 fl3):
    success: 0.923
    effects: {(at plane1 city0): 0.963, (at plane1 city1): 0.963, (fuel-level plane1 fl3): 0.996}
  (zoom plane1 city0 city1 fl3 fl0 fl4):
    success: 0.988
    effects: {(at plane1 city0): 0.967, (at plane1 city1): 0.967, (fuel-level plane1 fl3): 0.955,
      (fuel-level plane1 fl4): 0.955}
  (zoom plane1 city0 city1 fl3 fl0 fl5):
    success: 0.908
    effects: {(at plane1 city0): 0.991, (at plane1 city1): 0.991, (fuel-level plane1 fl3): 0.997,
      (fuel-level plane1 fl5): 0.997}
  (zoom plane1 city0 city1 fl3 fl0 fl6):
    success: 0.96
    effects: {(at plane1 city0): 0.969, (at plane1 city1): 0.969, (fuel-level plane1 fl3): 0.989,
      (fuel-level plane1 fl6): 0.989}
  (zoom plane1 city0 city1 fl3 fl1 fl0):
    success: 0.961
    effects: {(at plane1 city0): 0.998, (at plane1 city1): 0.998, (fuel-level plane1 fl3): 0.951,
      (fuel-level plane1 fl0): 0.951}
  (zoom plane1 city0 city1 fl3 fl1 fl1):
    success: 0.948
    effects: {(at plane1 city0): 0.953, (at plane1 city1): 0.953, (fuel-level plane1 fl3): 0.989,
      (fuel-level plane1 fl1): 0.989}
  (zoom plane1 city0 city1 fl3 fl1 fl2):
    success: 0.972
    effects: {(at plane1 city0): 0.982, (at plane1 city1): 0.982, (fuel-level plane1 fl3): 0.961,
      (fuel-level plane1 fl2): 0.961}
  (zoom plane1 city0 city1 fl3 fl1 fl3):
    success: 0.951
    effects: {(at plane1 city0): 0.951, (at plane1 city1): 0.951, (fuel-level plane1 fl3): 0.957}
  (zoom plane1 city0 city1 fl3 fl1 fl4):
    success: 0.907
    effects: {(at plane1 city0): 0.992, (at plane1 city1): 0.992}
  (zoom plane1 city0 city1 fl3 fl1 fl5):
    success: 0.98
    effects: {(at plane1 city0): 0.993, (at plane1 city1): 0.993, (fuel-level plane1 fl3): 0.955,
      (fuel-level plane1 fl5): 0.955}
  (zoom plane1 city0 city1 fl3 fl1 fl6):
    success: 0.987
    effects: {(at plane1 city0): 0.973, (at plane1 city1): 0.973, (fuel-level plane1 fl3): 0.981,
      (fuel-level plane1 fl6): 0.981}
  (zoom plane1 city0 city1 fl3 fl2 fl0):
    success: 0.955
    effects: {(at plane1 city0): 0.983, (at plane1 city1): 0.983, (fuel-level plane1 fl3): 0.973,
      (fuel-level plane1 fl0): 0.973}
  (zoom plane1 city0 city1 fl3 fl2 fl1):
    success: 0.977
    effects: {(at plane1 city0): 0.985, (at plane1 city1): 0.985, (fuel-level plane1 fl3): 0.95,
      (fuel-level plane1 fl1): 0.95}
  (zoom plane1 city0 city1 fl3 fl2 fl2):
    success: 0.977
    effects: {(at plane1 city0): 0.999, (at plane1 city1): 0.999, (fuel-level plane1 fl3): 0.957,
      (fuel-level plane1 fl2): 0.957}
  (zoom plane1 city0 city1 fl3 fl2 fl3):
    success: 0.986
    effects: {(at plane1 city0): 0.989, (at plane1 city1): 0.989, (fuel-level plane1 fl3): 0.993}
  (zoom plane1 city0 city1 fl3 fl2 fl4):
    success: 0.959
    effects: {(fuel-level plane1 fl3): 0.967, (fuel-level plane1 fl4): 0.967}
  (zoom plane1 city0 city1 fl3 fl2 fl5):
    success: 0.987
    effects: {(at plane1 city0): 0.974, (at plane1 city1): 0.974, (fuel-level plane1 fl3): 0.968,
      (fuel-level plane1 fl5): 0.968}
  (zoom plane1 city0 city1 fl3 fl2 fl6):
    success: 0.941
    effects: {(at plane1 city0): 0.966, (at plane1 city1): 0.966, (fuel-level plane1 fl3): 0.962,
      (fuel-level plane1 fl6): 0.962}
  (zoom plane1 city0 city1 fl3 fl3 fl0):
    success: 0.92
    effects: {(at plane1 city0): 0.98, (at plane1 city1): 0.98, (fuel-level plane1 fl3): 0.984,
      (fuel-level plane1 fl0): 0.984}
  (zoom plane1 city0 city1 fl3 fl3 fl1):
    success: 0.958
    effects: {(at plane1 city0): 0.981, (at plane1 city1): 0.981, (fuel-level plane1 fl3): 0.992,
      (fuel-level plane1 fl1): 0.992}
  (zoom plane1 city0 city1 fl3 fl3 fl2):
    success: 0.914
    effects: {(at plane1 city0): 0.952, (at plane1 city1): 0.952, (fuel-level plane1 fl3): 0.968,
      (fuel-level plane1 fl2): 0.968}
  (zoom plane1 city0 city1 fl3 fl3 fl3):
    success: 0.904
    effects: {(at plane1 city0): 0.951, (at plane1 city1): 0.951, (fuel-level plane1 fl3): 0.991}
  (zoom plane1 city0 city1 fl3 fl3 fl4):
    success: 0.92
    effects: {(at plane1 city0): 0.965, (at plane1 city1): 0.965, (fuel-level plane1 fl3): 0.965,
      (fuel-level plane1 fl4): 0.965}
  (zoom plane1 city0 city1 fl3 fl3 fl5):
    success: 0.949
    effects: {(at plane1 city0): 0.976, (at plane1 city1): 0.976, (fuel-level plane1 fl3): 0.982,
      (fuel-level plane1 fl5): 0.982}
  (zoom plane1 city0 city1 fl3 fl3 fl6):
    success: 0.948
    effects: {(at plane1 city0): 0.984, (at plane1 city1): 0.984, (fuel-level plane1 fl3): 0.958,
      (fuel-level plane1 fl6): 0.958}
  (zoom plane1 city0 city1 fl3 fl4 fl0):
    success: 0.966
    effects: {(at plane1 city0): 0.971, (at plane1 city1): 0.971, (fuel-level plane1 fl3): 0.993,
      (fuel-level plane1 fl0): 0.993}
  (zoom plane1 city0 city1 fl3 fl4 fl1):
    success: 0.986
    effects: {(at plane1 city0): 0.992, (at plane1 city1): 0.992, (fuel-level plane1 fl3): 0.987,
      (fuel-level plane1 fl1): 0.987}
  (zoom plane1 city0 city1 fl3 fl4 fl2):
    success: 0.94
    effects: {(at plane1 city0): 0.971, (at plane1 city1): 0.971, (fuel-level plane1 fl3): 0.994,
      (fuel-level plane1 fl2): 0.994}
  (zoom plane1 city0 city1 fl3 fl4 fl3):
    success: 0.941
    effects: {(at plane1 city0): 0.986, (at plane1 city1): 0.986, (fuel-level plane1 fl3): 0.977}
  (zoom plane1 city0 city1 fl3 fl4 fl4):
    success: 0.947
    effects: {(at plane1 city0): 0.96, (at plane1 city1): 0.96, (fuel-level plane1 fl3): 0.99,
      (fuel-level plane1 fl4): 0.99}
  (zoom plane1 city0 city1 fl3 fl4 fl5):
    success: 0.946
    effects: {(at plane1 city0): 0.986, (at plane1 city1): 0.986, (fuel-level plane1 fl3): 0.968,
      (fuel-level plane1 fl5): 0.968}
  (zoom plane1 city0 city1 fl3 fl4 fl6):
    success: 0.948
    effects: {(at plane1 city0): 0.997, (at plane1 city1): 0.997, (fuel-level plane1 fl3): 0.994,
      (fuel-level plane1 fl6): 0.994}
  (zoom plane1 city0 city1 fl3 fl5 fl0):
    success: 0.956
    effects: {(at plane1 city0): 0.965, (at plane1 city1): 0.965, (fuel-level plane1 fl3): 0.989,
      (fuel-level plane1 fl0): 0.989}
  (zoom plane1 city0 city1 fl3 fl5 fl1):
    success: 0.964
    effects: {(at plane1 city0): 0.981, (at plane1 city1): 0.981, (fuel-level plane1 fl3): 0.987,
      (fuel-level plane1 fl1): 0.987}
  (zoom plane1 city0 city1 fl3 fl5 fl2):
    success: 0.965
    effects: {(at plane1 city0): 0.987, (at plane1 city1): 0.987, (fuel-level plane1 fl3): 0.986,
      (fuel-level plane1 fl2): 0.986}
  (zoom plane1 city0 city1 fl3 fl5 fl3):
    success: 0.928
    effects: {(at plane1 city0): 0.972, (at plane1 city1): 0.972, (fuel-level plane1 fl3): 0.952}
  (zoom plane1 city0 city1 fl3 fl5 fl4):
    success: 0.936
    effects: {(at plane1 city0): 0.985, (at plane1 city1): 0.985, (fuel-level plane1 fl3): 0.968,
      (fuel-level plane1 fl4): 0.968}
  (zoom plane1 city0 city1 fl3 fl5 fl5):
    success: 0.94
    effects: {(at plane1 city0): 0.997, (at plane1 city1): 0.997, (fuel-level plane1 fl3): 0.992,
      (fuel-level plane1 fl5): 0.992}
  (zoom plane1 city0 city1 fl3 fl5 fl6):
    success: 0.908
    effects: {(at plane1 city0): 0.986, (at plane1 city1): 0.986, (fuel-level plane1 fl3): 0.975,
      (fuel-level plane1 fl6): 0.975}
  (zoom plane1 city0 city1 fl3 fl6 fl0):
    success: 0.937
    effects: {(at plane1 city0): 0.979, (at plane1 city1): 0.979, (fuel-level plane1 fl3): 0.994,
      (fuel-level plane1 fl0): 0.994}
  (zoom plane1 city0 city1 fl3 fl6 fl1):
    success: 0.903
    effects: {(at plane1 city0): 0.954, (at plane1 city1): 0.954, (fuel-level plane1 fl3): 0.97,
      (fuel-level plane1 fl1): 0.97}
  (zoom plane1 city0 city1 fl3 fl6 fl2):
    success: 0.987
    effects: {(at plane1 city0): 0.959, (at plane1 city1): 0.959, (fuel-level plane1 fl3): 0.95,
      (fuel-level plane1 fl2): 0.95}
  (zoom plane1 city0 city1 fl3 fl6 fl3):
    success: 0.927
    effects: {(at plane1 city0): 0.967, (at plane1 city1): 0.967, (fuel-level plane1 fl3): 0.959}
  (zoom plane1 city0 city1 fl3 fl6 fl4):
    success: 0.905
    effects: {(at plane1 city0): 0.979, (at plane1 city1): 0.979, (fuel-level plane1 fl3): 0.953,
      (fuel-level plane1 fl4): 0.953}
  (zoom plane1 city0 city1 fl3 fl6 fl5):
    success: 0.984
    effects: {(at plane1 city0): 0.965, (at plane1 city1): 0.965, (fuel-level plane1 fl3): 0.993,
      (fuel-level plane1 fl5): 0.993}
  (zoom plane1 city0 city1 fl3 fl6 fl6):
    success: 0.92
    effects: {(at plane1 city0): 0.951, (at plane1 city1): 0.951, (fuel-level plane1 fl3): 0.991,
      (fuel-level plane1 fl6): 0.991}
  (zoom plane1 city0 city1 fl4 fl0 fl0):
    success: 0.947
    effects: {(at plane1 city0): 0.975, (at plane1 city1): 0.975, (fuel-level plane1 fl4): 0.993,
      (fuel-level plane1 fl0): 0.993}
  (zoom plane1 city0 city1 fl4 fl0 fl1):
    success: 0.946
    effects: {(at plane1 city0): 0.956, (at plane1 city1): 0.956}
  (zoom plane1 city0 city1 fl4 fl0 fl2):
    success: 0.911
    effects: {(at plane1 city0): 0.98, (at plane1 city1): 0.98, (fuel-level plane1 fl4): 0.981,
      (fuel-level plane1 fl2): 0.981}
  (zoom plane1 city0 city1 fl4 fl0 fl3):
    success: 0.936
    effects: {(fuel-level plane1 fl4): 0.996, (fuel-level plane1 fl3): 0.996}
  (zoom plane1 city0 city1 fl4 fl0 fl4):
    success: 0.941
    effects: {(at plane1 city0): 0.962, (at plane1 city1): 0.962, (fuel-level plane1 fl4): 0.952}
  (zoom plane1 city0 city1 fl4 fl0 fl5):
    success: 0.917
    effects: {(at plane1 city0): 0.969, (at plane1 city1): 0.969, (fuel-level plane1 fl4): 0.993,
      (fuel-level plane1 fl5): 0.993}
  (zoom plane1 city0 city1 fl4 fl0 fl6):
    success: 0.963
    effects: {(at plane1 city0): 0.963, (at plane1 city1): 0.963, (fuel-level plane1 fl4): 0.958,
      (fuel-level plane1 fl6): 0.958}
  (zoom plane1 city0 city1 fl4 fl1 fl0):
    success: 0.933
    effects: {(at plane1 city0): 0.981, (at plane1 city1): 0.981, (fuel-level plane1 fl4): 0.98,
      (fuel-level plane1 fl0): 0.98}
  (zoom plane1 city0 city1 fl4 fl1 fl1):
    success: 0.945
    effects: {(at plane1 city0): 0.999, (at plane1 city1): 0.999, (fuel-level plane1 fl4): 0.984,
      (fuel-level plane1 fl1): 0.984}
  (zoom plane1 city0 city1 fl4 fl1 fl2):
    success: 0.924
    effects: {(at plane1 city0): 0.992, (at plane1 city1): 0.992, (fuel-level plane1 fl4): 0.96,
      (fuel-level plane1 fl2): 0.96}
  (zoom plane1 city0 city1 fl4 fl1 fl3):
    success: 0.976
    effects: {(at plane1 city0): 0.997, (at plane1 city1): 0.997, (fuel-level plane1 fl4): 0.968,
      (fuel-level plane1 fl3): 0.968}
  (zoom plane1 city0 city1 fl4 fl1 fl4):
    success: 0.923
    effects: {(at plane1 city0): 0.978, (at plane1 city1): 0.978, (fuel-level plane1 fl4): 0.997}
  (zoom plane1 city0 city1 fl4 fl1 fl5):
    success: 0.972
    effects: {(at plane1 city0): 0.988, (at plane1 city1): 0.988, (fuel-level plane1 fl4): 0.973,
      (fuel-level plane1 fl5): 0.973}
  (zoom plane1 city0 city1 fl4 fl1 fl6):
    success: 0.924
    effects: {(at plane1 city0): 0.952, (at plane1 city1): 0.952, (fuel-level plane1 fl4): 0.999,
      (fuel-level plane1 fl6): 0.999}
  (zoom plane1 city0 city1 fl4 fl2 fl0):
    success: 0.97
    effects: {(at plane1 city0): 0.967, (at plane1 city1): 0.967, (fuel-level plane1 fl4): 0.97,
      (fuel-level plane1 fl0): 0.97}
  (zoom plane1 city0 city1 fl4 fl2 fl1):
    success: 0.951
    effects: {(at plane1 city0): 0.97, (at plane1 city1): 0.97, (fuel-level plane1 fl4): 0.982,
      (fuel-level plane1 fl1): 0.982}
  (zoom plane1 city0 city1 fl4 fl2 fl2):
    success: 0.917
    effects: {(at plane1 city0): 0.956, (at plane1 city1): 0.956, (fuel-level plane1 fl4): 0.967,
      (fuel-level plane1 fl2): 0.967}
  (zoom plane1 city0 city1 fl4 fl2 fl3):
    success: 0.903
    effects: {(at plane1 city0): 0.988, (at plane1 city1): 0.988, (fuel-level plane1 fl4): 0.981,
      (fuel-level plane1 fl3): 0.981}
  (zoom plane1 city0 city1 fl4 fl2 fl4):
    success: 0.929
    effects: {(at plane1 city0): 0.964, (at plane1 city1): 0.964, (fuel-level plane1 fl4): 0.951}
  (zoom plane1 city0 city1 fl4 fl2 fl5):
    success: 0.912
    effects: {(at plane1 city0): 0.973, (at plane1 city1): 0.973, (fuel-level plane1 fl4): 0.959,
      (fuel-level plane1 fl5): 0.959}
  (zoom plane1 city0 city1 fl4 fl2 fl6):
    success: 0.953
    effects: {(at plane1 city0): 0.995, (at plane1 city1): 0.995, (fuel-level plane1 fl4): 0.976,
      (fuel-level plane1 fl6): 0.976}
  (zoom plane1 city0 city1 fl4 fl3 fl0):
    success: 0.973
    effects: {(at plane1 city0): 0.991, (at plane1 city1): 0.991, (fuel-level plane1 fl4): 0.997,
      (fuel-level plane1 fl0): 0.997}
  (zoom plane1 city0 city1 fl4 fl3 fl1):
    success: 0.944
    effects: {(at plane1 city0): 0.983, (at plane1 city1): 0.983, (fuel-level plane1 fl4): 0.97,
      (fuel-level plane1 fl1): 0.97}
  (zoom plane1 city0 city1 fl4 fl3 fl2):
    success: 0.904
    effects: {(at plane1 city0): 0.951, (at plane1 city1): 0.951, (fuel-level plane1 fl4): 0.987,
      (fuel-level plane1 fl2): 0.987}
  (zoom plane1 city0 city1 fl4 fl3 fl3):
    success: 0.969
    effects: {(at plane1 city0): 0.972, (at plane1 city1): 0.972, (fuel-level plane1 fl4): 0.993,
      (fuel-level plane1 fl3): 0.993}
  (zoom plane1 city0 city1 fl4 fl3 fl4):
    success: 0.949
    effects: {(at plane1 city0): 0.997, (at plane1 city1): 0.997, (fuel-level plane1 fl4): 0.968}
  (zoom plane1 city0 city1 fl4 fl3 fl5):
    success: 0.922
    effects: {(at plane1 city0): 0.989, (at plane1 city1): 0.989, (fuel-level plane1 fl4): 0.996,
      (fuel-level plane1 fl5): 0.996}
  (zoom plane1 city0 city1 fl4 fl3 fl6):
    success: 0.93
    effects: {(at plane1 city0): 0.953, (at plane1 city1): 0.953, (fuel-level plane1 fl4): 0.975,
      (fuel-level plane1 fl6): 0.975}
  (zoom plane1 city0 city1 fl4 fl4 fl0):
    success: 0.919
    effects: {(at plane1 city0): 0.964, (at plane1 city1): 0.964, (fuel-level plane1 fl4): 0.975,
      (fuel-level plane1 fl0): 0.975}
  (zoom plane1 city0 city1 fl4 fl4 fl1):
    success: 0.99
    effects: {(at plane1 city0): 0.951, (at plane1 city1): 0.951, (fuel-level plane1 fl4): 0.95,
      (fuel-level plane1 fl1): 0.95}
  (zoom plane1 city0 city1 fl4 fl4 fl2):
    success: 0.95
    effects: {(at plane1 city0): 0.974, (at plane1 city1): 0.974, (fuel-level plane1 fl4): 0.991,
      (fuel-level plane1 fl2): 0.991}
  (zoom plane1 city0 city1 fl4 fl4 fl3):
    success: 0.932
    effects: {(at plane1 city0): 0.958, (at plane1 city1): 0.958, (fuel-level plane1 fl4): 0.998,
      (fuel-level plane1 fl3): 0.998}
  (zoom plane1 city0 city1 fl4 fl4 fl4):
    success: 0.943
    effects: {(at plane1 city0): 0.959, (at plane1 city1): 0.959, (fuel-level plane1 fl4): 0.954}
  (zoom plane1 city0 city1 fl4 fl4 fl5):
    success: 0.936
    effects: {(at plane1 city0): 0.981, (at plane1 city1): 0.981, (fuel-level plane1 fl4): 0.988,
      (fuel-level plane1 fl5): 0.988}
  (zoom plane1 city0 city1 fl4 fl4 fl6):
    success: 0.961
    effects: {(at plane1 city0): 0.959, (at plane1 city1): 0.959, (fuel-level plane1 fl4): 0.99,
      (fuel-level plane1 fl6): 0.99}
  (zoom plane1 city0 city1 fl4 fl5 fl0):
    success: 0.977
    effects: {(at plane1 city0): 0.965, (at plane1 city1): 0.965, (fuel-level plane1 fl4): 0.995,
      (fuel-level plane1 fl0): 0.995}
  (zoom plane1 city0 city1 fl4 fl5 fl1):
    success: 0.901
    effects: {(at plane1 city0): 0.959, (at plane1 city1): 0.959, (fuel-level plane1 fl4): 0.991,
      (fuel-level plane1 fl1): 0.991}
  (zoom plane1 city0 city1 fl4 fl5 fl2):
    success: 0.936
    effects: {(at plane1 city0): 0.979, (at plane1 city1): 0.979, (fuel-level plane1 fl4): 0.953,
      (fuel-level plane1 fl2): 0.953}
  (zoom plane1 city0 city1 fl4 fl5 fl3):
    success: 0.959
    effects: {(at plane1 city0): 0.953, (at plane1 city1): 0.953, (fuel-level plane1 fl4): 0.997,
      (fuel-level plane1 fl3): 0.997}
  (zoom plane1 city0 city1 fl4 fl5 fl4):
    success: 0.91
    effects: {(at plane1 city0): 0.968, (at plane1 city1): 0.968, (fuel-level plane1 fl4): 0.995}
  (zoom plane1 city0 city1 fl4 fl5 fl5):
    success: 0.97
    effects: {(at plane1 city0): 0.987, (at plane1 city1): 0.987, (fuel-level plane1 fl4): 0.96,
      (fuel-level plane1 fl5): 0.96}
  (zoom plane1 city0 city1 fl4 fl5 fl6):
    success: 0.975
    effects: {(at plane1 city0): 0.982, (at plane1 city1): 0.982, (fuel-level plane1 fl4): 0.974,
      (fuel-level plane1 fl6): 0.974}
  (zoom plane1 city0 city1 fl4 fl6 fl0):
    success: 0.943
    effects: {(at plane1 city0): 0.963, (at plane1 city1): 0.963, (fuel-level plane1 fl4): 0.953,
      (fuel-level plane1 fl0): 0.953}
  (zoom plane1 city0 city1 fl4 fl6 fl1):
    success: 0.954
    effects: {(at plane1 city0): 0.964, (at plane1 city1): 0.964, (fuel-level plane1 fl4): 0.985,
      (fuel-level plane1 fl1): 0.985}
  (zoom plane1 city0 city1 fl4 fl6 fl2):
    success: 0.922
    effects: {(at plane1 city0): 0.996, (at plane1 city1): 0.996, (fuel-level plane1 fl4): 0.952,
      (fuel-level plane1 fl2): 0.952}
  (zoom plane1 city0 city1 fl4 fl6 fl3):
    success: 0.906
    effects: {(at plane1 city0): 0.997, (at plane1 city1): 0.997, (fuel-level plane1 fl4): 0.968,
      (fuel-level plane1 fl3): 0.968}
  (zoom plane1 city0 city1 fl4 fl6 fl4):
    success: 0.935
    effects: {(at plane1 city0): 0.967, (at plane1 city1): 0.967, (fuel-level plane1 fl4): 0.961}
  (zoom plane1 city0 city1 fl4 fl6 fl5):
    success: 0.936
    effects: {(at plane1 city0): 0.954, (at plane1 city1): 0.954, (fuel-level plane1 fl4): 0.992,
      (fuel-level plane1 fl5): 0.992}
  (zoom plane1 city0 city1 fl4 fl6 fl6):
    success: 0.965
    effects: {(at plane1 city0): 0.961, (at plane1 city1): 0.961, (fuel-level plane1 fl4): 0.976,
      (fuel-level plane1 fl6): 0.976}
  (zoom plane1 city0 city1 fl5 fl0 fl0):
    success: 0.947
    effects: {(fuel-level plane1 fl5): 0.997, (fuel-level plane1 fl0): 0.997}
  (zoom plane1 city0 city1 fl5 fl0 fl1):
    success: 0.949
    effects: {(at plane1 city0): 0.958, (at plane1 city1): 0.958, (fuel-level plane1 fl5): 0.967,
      (fuel-level plane1 fl1): 0.967}
  (zoom plane1 city0 city1 fl5 fl0 fl2):
    success: 0.927
    effects: {(at plane1 city0): 0.963, (at plane1 city1): 0.963, (fuel-level plane1 fl5): 0.974,
      (fuel-level plane1 fl2): 0.974}
  (zoom plane1 city0 city1 fl5 fl0 fl3):
    success: 0.908
    effects: {(at plane1 city0): 0.964, (at plane1 city1): 0.964, (fuel-level plane1 fl5): 0.984,
      (fuel-level plane1 fl3): 0.984}
  (zoom plane1 city0 city1 fl5 fl0 fl4):
    success: 0.952
    effects: {(at plane1 city0): 0.978, (at plane1 city1): 0.978, (fuel-level plane1 fl5): 0.969,
      (fuel-level plane1 fl4): 0.969}
  (zoom plane1 city0 city1 fl5 fl0 fl5):
    success: 0.973
    effects: {(at plane1 city0): 0.978, (at plane1 city1): 0.978}
  (zoom plane1 city0 city1 fl5 fl0 fl6):
    success: 0.942
    effects: {(at plane1 city0): 0.97, (at plane1 city1): 0.97, (fuel-level plane1 fl5): 0.995,
      (fuel-level plane1 fl6): 0.995}
  (zoom plane1 city0 city1 fl5 fl1 fl0):
    success: 0.969
    effects: {(at plane1 city0): 0.97, (at plane1 city1): 0.97, (fuel-level plane1 fl5): 0.955,
      (fuel-level plane1 fl0): 0.955}
  (zoom plane1 city0 city1 fl5 fl1 fl1):
    success: 0.92
    effects: {(at plane1 city0): 0.974, (at plane1 city1): 0.974, (fuel-level plane1 fl5): 0.995,
      (fuel-level plane1 fl1): 0.995}
  (zoom plane1 city0 city1 fl5 fl1 fl2):
    success: 0.907
    effects: {(at plane1 city0): 0.992, (at plane1 city1): 0.992, (fuel-level plane1 fl5): 0.963,
      (fuel-level plane1 fl2): 0.963}
  (zoom plane1 city0 city1 fl5 fl1 fl3):
    success: 0.946
    effects: {(at plane1 city0): 0.977, (at plane1 city1): 0.977, (fuel-level plane1 fl5): 0.952,
      (fuel-level plane1 fl3): 0.952}
  (zoom plane1 city0 city1 fl5 fl1 fl4):
    success: 0.921
    effects: {(at plane1 city0): 0.967, (at plane1 city1): 0.967, (fuel-level plane1 fl5): 0.961,
      (fuel-level plane1 fl4): 0.961}
  (zoom plane1 city0 city1 fl5 fl1 fl5):
    success: 0.916
    effects: {(at plane1 city0): 0.988, (at plane1 city1): 0.988, (fuel-level plane1 fl5): 0.996}
  (zoom plane1 city0 city1 fl5 fl1 fl6):
    success: 0.923
    effects: {(at plane1 city0): 0.982, (at plane1 city1): 0.982, (fuel-level plane1 fl5): 0.951,
      (fuel-level plane1 fl6): 0.951}
  (zoom plane1 city0 city1 fl5 fl2 fl0):
    success: 0.988
    effects: {(at plane1 city0): 0.963, (at plane1 city1): 0.963, (fuel-level plane1 fl5): 0.984,
      (fuel-level plane1 fl0): 0.984}
  (zoom plane1 city0 city1 fl5 fl2 fl1):
    success: 0.977
    effects: {(at plane1 city0): 0.978, (at plane1 city1): 0.978, (fuel-level plane1 fl5): 0.97,
      (fuel-level plane1 fl1): 0.97}
  (zoom plane1 city0 city1 fl5 fl2 fl2):
    success: 0.972
    effects: {(at plane1 city0): 0.96, (at plane1 city1): 0.96, (fuel-level plane1 fl5): 0.995,
      (fuel-level plane1 fl2): 0.995}
  (zoom plane1 city0 city1 fl5 fl2 fl3):
    success: 0.911
    effects: {(at plane1 city0): 0.962, (at plane1 city1): 0.962, (fuel-level plane1 fl5): 0.968,
      (fuel-level plane1 fl3): 0.968}
  (zoom plane1 city0 city1 fl5 fl2 fl4):
    success: 0.936
    effects: {(at plane1 city0): 0.993, (at plane1 city1): 0.993, (fuel-level plane1 fl5): 0.975,
      (fuel-level plane1 fl4): 0.975}
  (zoom plane1 city0 city1 fl5 fl2 fl5):
    success: 0.907
    effects: {(at plane1 city0): 0.959, (at plane1 city1): 0.959}
  (zoom plane1 city0 city1 fl5 fl2 fl6):
    success: 0.985
    effects: {(at plane1 city0): 0.956, (at plane1 city1): 0.956, (fuel-level plane1 fl5): 0.984,
      (fuel-level plane1 fl6): 0.984}
  (zoom plane1 city0 city1 fl5 fl3 fl0):
    success: 0.979
    effects: {(at plane1 city0): 0.961, (at plane1 city1): 0.961, (fuel-level plane1 fl5): 0.956,
      (fuel-level plane1 fl0): 0.956}
  (zoom plane1 city0 city1 fl5 fl3 fl1):
    success: 0.98
    effects: {(at plane1 city0): 0.952, (at plane1 city1): 0.952, (fuel-level plane1 fl5): 0.999,
      (fuel-level plane1 fl1): 0.999}
  (zoom plane1 city0 city1 fl5 fl3 fl2):
    success: 0.978
    effects: {(at plane1 city0): 0.959, (at plane1 city1): 0.959, (fuel-level plane1 fl5): 0.984,
      (fuel-level plane1 fl2): 0.984}
  (zoom plane1 city0 city1 fl5 fl3 fl3):
    success: 0.927
    effects: {(at plane1 city0): 0.99, (at plane1 city1): 0.99, (fuel-level plane1 fl5): 0.992,
      (fuel-level plane1 fl3): 0.992}
  (zoom plane1 city0 city1 fl5 fl3 fl4):
    success: 0.964
    effects: {(at plane1 city0): 0.989, (at plane1 city1): 0.989, (fuel-level plane1 fl5): 0.974,
      (fuel-level plane1 fl4): 0.974}
  (zoom plane1 city0 city1 fl5 fl3 fl5):
    success: 0.94
    effects: {(at plane1 city0): 0.96, (at plane1 city1): 0.96, (fuel-level plane1 fl5): 0.97}
  (zoom plane1 city0 city1 fl5 fl3 fl6):
    success: 0.942
    effects: {(at plane1 city0): 0.967, (at plane1 city1): 0.967, (fuel-level plane1 fl5): 0.991,
      (fuel-level plane1 fl6): 0.991}
  (zoom plane1 city0 city1 fl5 fl4 fl0):
    success: 0.986
    effects: {(at plane1 city0): 0.97, (at plane1 city1): 0.97, (fuel-level plane1 fl5): 0.953,
      (fuel-level plane1 fl0): 0.953}
  (zoom plane1 city0 city1 fl5 fl4 fl1):
    success: 0.91
    effects: {(at plane1 city0): 0.975, (at plane1 city1): 0.975, (fuel-level plane1 fl5): 0.989,
      (fuel-level plane1 fl1): 0.989}
  (zoom plane1 city0 city1 fl5 fl4 fl2):
    success: 0.92
    effects: {(at plane1 city0): 0.992, (at plane1 city1): 0.992, (fuel-level plane1 fl5): 0.988,
      (fuel-level plane1 fl2): 0.988}
  (zoom plane1 city0 city1 fl5 fl4 fl3):
    success: 0.988
    effects: {(at plane1 city0): 0.966, (at plane1 city1): 0.966, (fuel-level plane1 fl5): 0.961,
      (fuel-level plane1 fl3): 0.961}
  (zoom plane1 city0 city1 fl5 fl4 fl4):
    success: 0.94
    effects: {(at plane1 city0): 0.96, (at plane1 city1): 0.96, (fuel-level plane1 fl5): 0.974,
      (fuel-level plane1 fl4): 0.974}
  (zoom plane1 city0 city1 fl5 fl4 fl5):
    success: 0.913
    effects: {(at plane1 city0): 0.992, (at plane1 city1): 0.992, (fuel-level plane1 fl5): 0.954}
  (zoom plane1 city0 city1 fl5 fl4 fl6):
    success: 0.975
    effects: {(at plane1 city0): 0.977, (at plane1 city1): 0.977, (fuel-level plane1 fl5): 0.985,
      (fuel-level plane1 fl6): 0.985}
  (zoom plane1 city0 city1 fl5 fl5 fl0):
    success: 0.943
    effects: {(at plane1 city0): 0.986, (at plane1 city1): 0.986, (fuel-level plane1 fl5): 0.952,
      (fuel-level plane1 fl0): 0.952}
  (zoom plane1 city0 city1 fl5 fl5 fl1):
    success: 0.919
    effects: {(at plane1 city0): 0.979, (at plane1 city1): 0.979, (fuel-level plane1 fl5): 0.97,
      (fuel-level plane1 fl1): 0.97}
  (zoom plane1 city0 city1 fl5 fl5 fl2):
    success: 0.929
    effects: {(at plane1 city0): 0.965, (at plane1 city1): 0.965, (fuel-level plane1 fl5): 0.967,
      (fuel-level plane1 fl2): 0.967}
  (zoom plane1 city0 city1 fl5 fl5 fl3):
    success: 0.909
    effects: {(at plane1 city0): 0.962, (at plane1 city1): 0.962, (fuel-level plane1 fl5): 0.971,
      (fuel-level plane1 fl3): 0.971}
  (zoom plane1 city0 city1 fl5 fl5 fl4):
    success: 0.922
    effects: {(at plane1 city0): 0.953, (at plane1 city1): 0.953, (fuel-level plane1 fl5): 0.982,
      (fuel-level plane1 fl4): 0.982}
  (zoom plane1 city0 city1 fl5 fl5 fl5):
    success: 0.925
    effects: {(at plane1 city0): 0.997, (at plane1 city1): 0.997, (fuel-level plane1 fl5): 0.96}
  (zoom plane1 city0 city1 fl5 fl5 fl6):
    success: 0.954
    effects: {(at plane1 city0): 0.972, (at plane1 city1): 0.972, (fuel-level plane1 fl5): 0.955,
      (fuel-level plane1 fl6): 0.955}
  (zoom plane1 city0 city1 fl5 fl6 fl0):
    success: 0.92
    effects: {(at plane1 city0): 0.961, (at plane1 city1): 0.961, (fuel-level plane1 fl5): 0.973,
      (fuel-level plane1 fl0): 0.973}
  (zoom plane1 city0 city1 fl5 fl6 fl1):
    success: 0.919
    effects: {(at plane1 city0): 0.963, (at plane1 city1): 0.963, (fuel-level plane1 fl5): 0.96,
      (fuel-level plane1 fl1): 0.96}
  (zoom plane1 city0 city1 fl5 fl6 fl2):
    success: 0.922
    effects: {(at plane1 city0): 0.961, (at plane1 city1): 0.961, (fuel-level plane1 fl5): 0.993,
      (fuel-level plane1 fl2): 0.993}
  (zoom plane1 city0 city1 fl5 fl6 fl3):
    success: 0.958
    effects: {(at plane1 city0): 0.954, (at plane1 city1): 0.954, (fuel-level plane1 fl5): 0.985,
      (fuel-level plane1 fl3): 0.985}
  (zoom plane1 city0 city1 fl5 fl6 fl4):
    success: 0.942
    effects: {(at plane1 city0): 0.954, (at plane1 city1): 0.954, (fuel-level plane1 fl5): 0.955,
      (fuel-level plane1 fl4): 0.955}
  (zoom plane1 city0 city1 fl5 fl6 fl5):
    success: 0.949
    effects: {(at plane1 city0): 0.991, (at plane1 city1): 0.991, (fuel-level plane1 fl5): 0.981}
  (zoom plane1 city0 city1 fl5 fl6 fl6):
    success: 0.967
    effects: {(at plane1 city0): 0.968, (at plane1 city1): 0.968, (fuel-level plane1 fl5): 0.953,
      (fuel-level plane1 fl6): 0.953}
  (zoom plane1 city0 city1 fl6 fl0 fl0):
    success: 0.902
    effects: {(at plane1 city0): 0.982, (at plane1 city1): 0.982, (fuel-level plane1 fl6): 0.969,
      (fuel-level plane1 fl0): 0.969}
  (zoom plane1 city0 city1 fl6 fl0 fl1):
    success: 0.986
    effects: {(at plane1 city0): 0.956, (at plane1 city1): 0.956, (fuel-level plane1 fl6): 0.986,
      (fuel-level plane1 fl1): 0.986}
  (zoom plane1 city0 city1 fl6 fl0 fl2):
    success: 0.9
    effects: {(at plane1 city0): 0.951, (at plane1 city1): 0.951, (fuel-level plane1 fl6): 0.957,
      (fuel-level plane1 fl2): 0.957}
  (zoom plane1 city0 city1 fl6 fl0 fl3):
    success: 0.987
    effects: {(at plane1 city0): 0.985, (at plane1 city1): 0.985, (fuel-level plane1 fl6): 0.997,
      (fuel-level plane1 fl3): 0.997}
  (zoom plane1 city0 city1 fl6 fl0 fl4):
    success: 0.954
    effects: {(at plane1 city0): 0.98, (at plane1 city1): 0.98, (fuel-level plane1 fl6): 0.955,
      (fuel-level plane1 fl4): 0.955}
  (zoom plane1 city0 city1 fl6 fl0 fl5):
    success: 0.919
    effects: {(at plane1 city0): 0.956, (at plane1 city1): 0.956, (fuel-level plane1 fl6): 0.983,
      (fuel-level plane1 fl5): 0.983}
  (zoom plane1 city0 city1 fl6 fl0 fl6):
    success: 0.915
    effects: {(at plane1 city0): 0.994, (at plane1 city1): 0.994, (fuel-level plane1 fl6): 0.965}
  (zoom plane1 city0 city1 fl6 fl1 fl0):
    success: 0.91
    effects: {(at plane1 city0): 0.96, (at plane1 city1): 0.96, (fuel-level plane1 fl6): 0.959,
      (fuel-level plane1 fl0): 0.959}
  (zoom plane1 city0 city1 fl6 fl1 fl1):
    success: 0.963
    effects: {(at plane1 city0): 0.991, (at plane1 city1): 0.991, (fuel-level plane1 fl6): 0.975,
      (fuel-level plane1 fl1): 0.975}
  (zoom plane1 city0 city1 fl6 fl1 fl2):
    success: 0.921
    effects: {(at plane1 city0): 0.97, (at plane1 city1): 0.97, (fuel-level plane1 fl6): 0.959,
      (fuel-level plane1 fl2): 0.959}
  (zoom plane1 city0 city1 fl6 fl1 fl3):
    success: 0.931
    effects: {(at plane1 city0): 0.978, (at plane1 city1): 0.978, (fuel-level plane1 fl6): 0.951,
      (fuel-level plane1 fl3): 0.951}
  (zoom plane1 city0 city1 fl6 fl1 fl4):
    success: 0.903
    effects: {(at plane1 city0): 0.997, (at plane1 city1): 0.997, (fuel-level plane1 fl6): 0.991,
      (fuel-level plane1 fl4): 0.991}
  (zoom plane1 city0 city1 fl6 fl1 fl5):
    success: 0.954
    effects: {(at plane1 city0): 0.97, (at plane1 city1): 0.97, (fuel-level plane1 fl6): 0.971,
      (fuel-level plane1 fl5): 0.971}
  (zoom plane1 city0 city1 fl6 fl1 fl6):
    success: 0.979
    effects: {(at plane1 city0): 0.981, (at plane1 city1): 0.981, (fuel-level plane1 fl6): 0.985}
  (zoom plane1 city0 city1 fl6 fl2 fl0):
    success: 0.945
    effects: {(at plane1 city0): 0.991, (at plane1 city1): 0.991, (fuel-level plane1 fl6): 0.979,
      (fuel-level plane1 fl0): 0.979}
  (zoom plane1 city0 city1 fl6 fl2 fl1):
    success: 0.964
    effects: {(at plane1 city0): 0.971, (at plane1 city1): 0.971, (fuel-level plane1 fl6): 0.972,
      (fuel-level plane1 fl1): 0.972}
  (zoom plane1 city0 city1 fl6 fl2 fl2):
    success: 0.918
    effects: {(at plane1 city0): 0.957, (at plane1 city1): 0.957, (fuel-level plane1 fl6): 0.953,
      (fuel-level plane1 fl2): 0.953}
  (zoom plane1 city0 city1 fl6 fl2 fl3):
    success: 0.988
    effects: {(at plane1 city0): 0.954, (at plane1 city1): 0.954, (fuel-level plane1 fl6): 0.982,
      (fuel-level plane1 fl3): 0.982}
  (zoom plane1 city0 city1 fl6 fl2 fl4):
    success: 0.978
    effects: {(at plane1 city0): 0.96, (at plane1 city1): 0.96, (fuel-level plane1 fl6): 0.953,
      (fuel-level plane1 fl4): 0.953}
  (zoom plane1 city0 city1 fl6 fl2 fl5):
    success: 0.951
    effects: {(at plane1 city0): 0.989, (at plane1 city1): 0.989, (fuel-level plane1 fl6): 0.985,
      (fuel-level plane1 fl5): 0.985}
  (zoom plane1 city0 city1 fl6 fl2 fl6):
    success: 0.956
    effects: {(at plane1 city0): 0.988, (at plane1 city1): 0.988, (fuel-level plane1 fl6): 0.974}
  (zoom plane1 city0 city1 fl6 fl3 fl0):
    success: 0.966
    effects: {(at plane1 city0): 0.969, (at plane1 city1): 0.969, (fuel-level plane1 fl6): 0.983,
      (fuel-level plane1 fl0): 0.983}
  (zoom plane1 city0 city1 fl6 fl3 fl1):
    success: 0.905
    effects: {(at plane1 city0): 0.956, (at plane1 city1): 0.956, (fuel-level plane1 fl6): 0.961,
      (fuel-level plane1 fl1): 0.961}
  (zoom plane1 city0 city1 fl6 fl3 fl2):
    success: 0.987
    effects: {(at plane1 city0): 0.994, (at plane1 city1): 0.994, (fuel-level plane1 fl6): 0.973,
      (fuel-level plane1 fl2): 0.973}
  (zoom plane1 city0 city1 fl6 fl3 fl3):
    success: 0.975
    effects: {(at plane1 city0): 0.996, (at plane1 city1): 0.996, (fuel-level plane1 fl6): 0.967,
      (fuel-level plane1 fl3): 0.967}
  (zoom plane1 city0 city1 fl6 fl3 fl4):
    success: 0.91
    effects: {(at plane1 city0): 0.982, (at plane1 city1): 0.982, (fuel-level plane1 fl6): 0.971,
      (fuel-level plane1 fl4): 0.971}
  (zoom plane1 city0 city1 fl6 fl3 fl5):
    success: 0.924
    effects: {(at plane1 city0): 0.987, (at plane1 city1): 0.987, (fuel-level plane1 fl6): 0.969,
      (fuel-level plane1 fl5): 0.969}
  (zoom plane1 city0 city1 fl6 fl3 fl6):
    success: 0.923
    effects: {(at plane1 city0): 0.968, (at plane1 city1): 0.968, (fuel-level plane1 fl6): 0.964}
  (zoom plane1 city0 city1 fl6 fl4 fl0):
    success: 0.987
    effects: {(at plane1 city0): 0.959, (at plane1 city1): 0.959, (fuel-level plane1 fl6): 0.962,
      (fuel-level plane1 fl0): 0.962}
  (zoom plane1 city0 city1 fl6 fl4 fl1):
    success: 0.912
    effects: {(at plane1 city0): 0.978, (at plane1 city1): 0.978, (fuel-level plane1 fl6): 0.967,
      (fuel-level plane1 fl1): 0.967}
  (zoom plane1 city0 city1 fl6 fl4 fl2):
    success: 0.918
    effects: {(at plane1 city0): 0.956, (at plane1 city1): 0.956, (fuel-level plane1 fl6): 0.977,
      (fuel-level plane1 fl2): 0.977}
  (zoom plane1 city0 city1 fl6 fl4 fl3):
    success: 0.971
    effects: {(at plane1 city0): 0.954, (at plane1 city1): 0.954, (fuel-level plane1 fl6): 0.985,
      (fuel-level plane1 fl3): 0.985}
  (zoom plane1 city0 city1 fl6 fl4 fl4):
    success: 0.966
    effects: {(at plane1 city0): 0.962, (at plane1 city1): 0.962, (fuel-level plane1 fl6): 0.988,
      (fuel-level plane1 fl4): 0.988}
  (zoom plane1 city0 city1 fl6 fl4 fl5):
    success: 0.931
    effects: {(at plane1 city0): 0.966, (at plane1 city1): 0.966, (fuel-level plane1 fl6): 0.959,
      (fuel-level plane1 fl5): 0.959}
  (zoom plane1 city0 city1 fl6 fl4 fl6):
    success: 0.912
    effects: {(at plane1 city0): 0.991, (at plane1 city1): 0.991, (fuel-level plane1 fl6): 0.956}
  (zoom plane1 city0 city1 fl6 fl5 fl0):
    success: 0.94
    effects: {(at plane1 city0): 0.983, (at plane1 city1): 0.983, (fuel-level plane1 fl6): 0.967,
      (fuel-level plane1 fl0): 0.967}
  (zoom plane1 city0 city1 fl6 fl5 fl1):
    success: 0.917
    effects: {(at plane1 city0): 0.97, (at plane1 city1): 0.97, (fuel-level plane1 fl6): 0.968,
      (fuel-level plane1 fl1): 0.968}
  (zoom plane1 city0 city1 fl6 fl5 fl2):
    success: 0.971
    effects: {(at plane1 city0): 0.985, (at plane1 city1): 0.985, (fuel-level plane1 fl6): 0.986,
      (fuel-level plane1 fl2): 0.986}
  (zoom plane1 city0 city1 fl6 fl5 fl3):
    success: 0.931
    effects: {(at plane1 city0): 0.961, (at plane1 city1): 0.961, (fuel-level plane1 fl6): 0.958,
      (fuel-level plane1 fl3): 0.958}
  (zoom plane1 city0 city1 fl6 fl5 fl4):
    success: 0.936
    effects: {(at plane1 city0): 0.979, (at plane1 city1): 0.979, (fuel-level plane1 fl6): 0.959,
      (fuel-level plane1 fl4): 0.959}
  (zoom plane1 city0 city1 fl6 fl5 fl5):
    success: 0.981
    effects: {(at plane1 city0): 0.976, (at plane1 city1): 0.976, (fuel-level plane1 fl6): 0.979,
      (fuel-level plane1 fl5): 0.979}
  (zoom plane1 city0 city1 fl6 fl5 fl6):
    success: 0.977
    effects: {(at plane1 city0): 0.981, (at plane1 city1): 0.981, (fuel-level plane1 fl6): 0.981}
  (zoom plane1 city0 city1 fl6 fl6 fl0):
    success: 0.955
    effects: {(at plane1 city0): 0.996, (at plane1 city1): 0.996, (fuel-level plane1 fl6): 0.991,
      (fuel-level plane1 fl0): 0.991}
  (zoom plane1 city0 city1 fl6 fl6 fl1):
    success: 0.905
    effects: {(at plane1 city0): 0.955, (at plane1 city1): 0.955, (fuel-level plane1 fl6): 0.994,
      (fuel-level plane1 fl1): 0.994}
  (zoom plane1 city0 city1 fl6 fl6 fl2):
    success: 0.905
    effects: {(at plane1 city0): 0.962, (at plane1 city1): 0.962, (fuel-level plane1 fl6): 0.958,
      (fuel-level plane1 fl2): 0.958}
  (zoom plane1 city0 city1 fl6 fl6 fl3):
    success: 0.955
    effects: {(at plane1 city0): 0.996, (at plane1 city1): 0.996, (fuel-level plane1 fl6): 0.989,
      (fuel-level plane1 fl3): 0.989}
  (zoom plane1 city0 city1 fl6 fl6 fl4):
    success: 0.924
    effects: {(at plane1 city0): 0.954, (at plane1 city1): 0.954, (fuel-level plane1 fl6): 0.952,
      (fuel-level plane1 fl4): 0.952}
  (zoom plane1 city0 city1 fl6 fl6 fl5):
    success: 0.94
    effects: {(at plane1 city0): 0.979, (at plane1 city1): 0.979, (fuel-level plane1 fl6): 0.956,
      (fuel-level plane1 fl5): 0.956}
  (zoom plane1 city0 city1 fl6 fl6 fl6):
    success: 0.927
    effects: {(at plane1 city0): 0.979, (at plane1 city1): 0.979, (fuel-level plane1 fl6): 0.97}
  (zoom plane1 city0 city2 fl0 fl0 fl0):
    success: 0.948
    effects: {(at plane1 city0): 0.965, (at plane1 city2): 0.965, (fuel-level plane1 fl0): 0.999}
  (zoom plane1 city0 city2 fl0 fl0 fl1):
    success: 0.97
    effects: {(at plane1 city0): 0.965, (at plane1 city2): 0.965, (fuel-level plane1 fl0): 0.958,
      (fuel-level plane1 fl1): 0.958}
  (zoom plane1 city0 city2 fl0 fl0 fl2):
    success: 0.905
    effects: {(at plane1 city0): 0.955, (at plane1 city2): 0.955, (fuel-level plane1 fl0): 0.958,
      (fuel-level plane1 fl2): 0.958}
  (zoom plane1 city0 city2 fl0 fl0 fl3):
    success: 0.989
    effects: {(at plane1 city0): 0.971, (at plane1 city2): 0.971, (fuel-level plane1 fl0): 0.957,
      (fuel-level plane1 fl3): 0.957}
  (zoom plane1 city0 city2 fl0 fl0 fl4):
    success: 0.988
    effects: {(at plane1 city0): 0.982, (at plane1 city2): 0.982, (fuel-level plane1 fl0): 0.97,
      (fuel-level plane1 fl4): 0.97}
  (zoom plane1 city0 city2 fl0 fl0 fl5):
    success: 0.904
    effects: {(at plane1 city0): 0.952, (at plane1 city2): 0.952, (fuel-level plane1 fl0): 0.994,
      (fuel-level plane1 fl5): 0.994}
  (zoom plane1 city0 city2 fl0 fl0 fl6):
    success: 0.91
    effects: {(at plane1 city0): 0.977, (at plane1 city2): 0.977, (fuel-level plane1 fl0): 0.95,
      (fuel-level plane1 fl6): 0.95}
  (zoom plane1 city0 city2 fl0 fl1 fl0):
    success: 0.939
    effects: {(at plane1 city0): 0.977, (at plane1 city2): 0.977, (fuel-level plane1 fl0): 0.98}
  (zoom plane1 city0 city2 fl0 fl1 fl1):
    success: 0.969
    effects: {(at plane1 city0): 0.957, (at plane1 city2): 0.957, (fuel-level plane1 fl0): 0.994,
      (fuel-level plane1 fl1): 0.994}
  (zoom plane1 city0 city2 fl0 fl1 fl2):
    success: 0.902
    effects: {(at plane1 city0): 0.954, (at plane1 city2): 0.954, (fuel-level plane1 fl0): 0.992,
      (fuel-level plane1 fl2): 0.992}
  (zoom plane1 city0 city2 fl0 fl1 fl3):
    success: 0.939
    effects: {(at plane1 city0): 0.976, (at plane1 city2): 0.976, (fuel-level plane1 fl0): 0.97,
      (fuel-level plane1 fl3): 0.97}
  (zoom plane1 city0 city2 fl0 fl1 fl4):
    success: 0.958
    effects: {(at plane1 city0): 0.951, (at plane1 city2): 0.951, (fuel-level plane1 fl0): 0.99,
      (fuel-level plane1 fl4): 0.99}
  (zoom plane1 city0 city2 fl0 fl1 fl5):
    success: 0.951
    effects: {(at plane1 city0): 0.982, (at plane1 city2): 0.982, (fuel-level plane1 fl0): 0.983,
      (fuel-level plane1 fl5): 0.983}
  (zoom plane1 city0 city2 fl0 fl1 fl6):
    success: 0.919
    effects: {(at plane1 city0): 0.957, (at plane1 city2): 0.957, (fuel-level plane1 fl0): 0.951,
      (fuel-level plane1 fl6): 0.951}
  (zoom plane1 city0 city2 fl0 fl2 fl0):
    success: 0.969
    effects: {(at plane1 city0): 0.976, (at plane1 city2): 0.976, (fuel-level plane1 fl0): 0.952}
  (zoom plane1 city0 city2 fl0 fl2 fl1):
    success: 0.941
    effects: {(at plane1 city0): 0.971, (at plane1 city2): 0.971, (fuel-level plane1 fl0): 0.958,
      (fuel-level plane1 fl1): 0.958}
  (zoom plane1 city0 city2 fl0 fl2 fl2):
    success: 0.912
    effects: {(at plane1 city0): 0.966, (at plane1 city2): 0.966, (fuel-level plane1 fl0): 0.977,
      (fuel-level plane1 fl2): 0.977}
  (zoom plane1 city0 city2 fl0 fl2 fl3):
    success: 0.95
    effects: {(at plane1 city0): 0.993, (at plane1 city2): 0.993, (fuel-level plane1 fl0): 0.989,
      (fuel-level plane1 fl3): 0.989}
  (zoom plane1 city0 city2 fl0 fl2 fl4):
    success: 0.93
    effects: {(at plane1 city0): 0.988, (at plane1 city2): 0.988, (fuel-level plane1 fl0): 0.982,
      (fuel-level plane1 fl4): 0.982}
  (zoom plane1 city0 city2 fl0 fl2 fl5):
    success: 0.901
    effects: {(at plane1 city0): 0.999, (at plane1 city2): 0.999, (fuel-level plane1 fl0): 0.991,
      (fuel-level plane1 fl5): 0.991}
  (zoom plane1 city0 city2 fl0 fl2 fl6):
    success: 0.901
    effects: {(at plane1 city0): 0.961, (at plane1 city2): 0.961, (fuel-level plane1 fl0): 0.993,
      (fuel-level plane1 fl6): 0.993}
  (zoom plane1 city0 city2 fl0 fl3 fl0):
    success: 0.924
    effects: {(at plane1 city0): 0.962, (at plane1 city2): 0.962, (fuel-level plane1 fl0): 0.954}
  (zoom plane1 city0 city2 fl0 fl3 fl1):
    success: 0.904
    effects: {(at plane1 city0): 0.98, (at plane1 city2): 0.98, (fuel-level plane1 fl0): 0.971,
      (fuel-level plane1 fl1): 0.971}
  (zoom plane1 city0 city2 fl0 fl3 fl2):
    success: 0.9
    effects: {(at plane1 city0): 0.973, (at plane1 city2): 0.973, (fuel-level plane1 fl0): 0.988,
      (fuel-level plane1 fl2): 0.988}
  (zoom plane1 city0 city2 fl0 fl3 fl3):
    success: 0.961
    effects: {(at plane1 city0): 0.974, (at plane1 city2): 0.974, (fuel-level plane1 fl0): 0.984,
      (fuel-level plane1 fl3): 0.984}
  (zoom plane1 city0 city2 fl0 fl3 fl4):
    success: 0.951
    effects: {(at plane1 city0): 0.984, (at plane1 city2): 0.984, (fuel-level plane1 fl0): 0.991,
      (fuel-level plane1 fl4): 0.991}
  (zoom plane1 city0 city2 fl0 fl3 fl5):
    success: 0.987
    effects: {(at plane1 city0): 0.982, (at plane1 city2): 0.982, (fuel-level plane1 fl0): 0.952,
      (fuel-level plane1 fl5): 0.952}
  (zoom plane1 city0 city2 fl0 fl3 fl6):
    success: 0.968
    effects: {(at plane1 city0): 0.981, (at plane1 city2): 0.981, (fuel-level plane1 fl0): 0.969,
      (fuel-level plane1 fl6): 0.969}
  (zoom plane1 city0 city2 fl0 fl4 fl0):
    success: 0.957
    effects: {(at plane1 city0): 0.996, (at plane1 city2): 0.996, (fuel-level plane1 fl0): 0.975}
  (zoom plane1 city0 city2 fl0 fl4 fl1):
    success: 0.925
    effects: {(at plane1 city0): 0.984, (at plane1 city2): 0.984, (fuel-level plane1 fl0): 0.958,
      (fuel-level plane1 fl1): 0.958}
  (zoom plane1 city0 city2 fl0 fl4 fl2):
    success: 0.98
    effects: {(at plane1 city0): 0.951, (at plane1 city2): 0.951, (fuel-level plane1 fl0): 0.959,
      (fuel-level plane1 fl2): 0.959}
  (zoom plane1 city0 city2 fl0 fl4 fl3):
    success: 0.984
    effects: {(at plane1 city0): 0.991, (at plane1 city2): 0.991, (fuel-level plane1 fl0): 0.962,
      (fuel-level plane1 fl3): 0.962}
  (zoom plane1 city0 city2 fl0 fl4 fl4):
    success: 0.902
    effects: {(at plane1 city0): 0.993, (at plane1 city2): 0.993, (fuel-level plane1 fl0): 0.993,
      (fuel-level plane1 fl4): 0.993}
  (zoom plane1 city0 city2 fl0 fl4 fl5):
    success: 0.914
    effects: {(at plane1 city0): 0.991, (at plane1 city2): 0.991, (fuel-level plane1 fl0): 0.966,
      (fuel-level plane1 fl5): 0.966}
  (zoom plane1 city0 city2 fl0 fl4 fl6):
    success: 0.916
    effects: {(at plane1 city0): 0.967, (at plane1 city2): 0.967, (fuel-level plane1 fl0): 0.997,
      (fuel-level plane1 fl6): 0.997}
  (zoom plane1 city0 city2 fl0 fl5 fl0):
    success: 0.966
    effects: {(at plane1 city0): 0.966, (at plane1 city2): 0.966, (fuel-level plane1 fl0): 0.976}
  (zoom plane1 city0 city2 fl0 fl5 fl1):
    success: 0.941
    effects: {(at plane1 city0): 0.971, (at plane1 city2): 0.971, (fuel-level plane1 fl0): 0.988,
      (fuel-level plane1 fl1): 0.988}
  (zoom plane1 city0 city2 fl0 fl5 fl2):
    success: 0.926
    effects: {(at plane1 city0): 0.998, (at plane1 city2): 0.998, (fuel-level plane1 fl0): 0.988,
      (fuel-level plane1 fl2): 0.988}
  (zoom plane1 city0 city2 fl0 fl5 fl3):
    success: 0.969
    effects: {(fuel-level plane1 fl0): 0.965, (fuel-level plane1 fl3): 0.965}
  (zoom plane1 city0 city2 fl0 fl5 fl4):
    success: 0.925
    effects: {(at plane1 city0): 0.984, (at plane1 city2): 0.984, (fuel-level plane1 fl0): 0.975,
      (fuel-level plane1 fl4): 0.975}
  (zoom plane1 city0 city2 fl0 fl5 fl5):
    success: 0.937
    effects: {(at plane1 city0): 0.978, (at plane1 city2): 0.978, (fuel-level plane1 fl0): 0.956,
      (fuel-level plane1 fl5): 0.956}
  (zoom plane1 city0 city2 fl0 fl5 fl6):
    success: 0.928
    effects: {(at plane1 city0): 0.97, (at plane1 city2): 0.97, (fuel-level plane1 fl0): 0.991,
      (fuel-level plane1 fl6): 0.991}
  (zoom plane1 city0 city2 fl0 fl6 fl0):
    success: 0.905
    effects: {(at plane1 city0): 0.988, (at plane1 city2): 0.988, (fuel-level plane1 fl0): 0.995}
  (zoom plane1 city0 city2 fl0 fl6 fl1):
    success: 0.936
    effects: {(at plane1 city0): 0.96, (at plane1 city2): 0.96, (fuel-level plane1 fl0): 0.967,
      (fuel-level plane1 fl1): 0.967}
  (zoom plane1 city0 city2 fl0 fl6 fl2):
    success: 0.949
    effects: {(at plane1 city0): 0.989, (at plane1 city2): 0.989, (fuel-level plane1 fl0): 0.954,
      (fuel-level plane1 fl2): 0.954}
  (zoom plane1 city0 city2 fl0 fl6 fl3):
    success: 0.971
    effects: {(at plane1 city0): 0.985, (at plane1 city2): 0.985, (fuel-level plane1 fl0): 0.97,
      (fuel-level plane1 fl3): 0.97}
  (zoom plane1 city0 city2 fl0 fl6 fl4):
    success: 0.976
    effects: {(at plane1 city0): 0.99, (at plane1 city2): 0.99, (fuel-level plane1 fl0): 0.962,
      (fuel-level plane1 fl4): 0.962}
  (zoom plane1 city0 city2 fl0 fl6 fl5):
    success: 0.977
    effects: {(at plane1 city0): 0.975, (at plane1 city2): 0.975, (fuel-level plane1 fl0): 0.957,
      (fuel-level plane1 fl5): 0.957}
  (zoom plane1 city0 city2 fl0 fl6 fl6):
    success: 0.971
    effects: {(at plane1 city0): 0.963, (at plane1 city2): 0.963}
  (zoom plane1 city0 city2 fl1 fl0 fl0):
    success: 0.976
    effects: {(at plane1 city0): 0.984, (at plane1 city2): 0.984, (fuel-level plane1 fl1): 0.982,
      (fuel-level plane1 fl0): 0.982}
  (zoom plane1 city0 city2 fl1 fl0 fl1):
    success: 0.99
    effects: {(at plane1 city0): 0.96, (at plane1 city2): 0.96, (fuel-level plane1 fl1): 0.996}
  (zoom plane1 city0 city2 fl1 fl0 fl2):
    success: 0.95
    effects: {(at plane1 city0): 0.954, (at plane1 city2): 0.954, (fuel-level plane1 fl1): 0.976,
      (fuel-level plane1 fl2): 0.976}
  (zoom plane1 city0 city2 fl1 fl0 fl3):
    success: 0.989
    effects: {(at plane1 city0): 0.991, (at plane1 city2): 0.991, (fuel-level plane1 fl1): 0.955,
      (fuel-level plane1 fl3): 0.955}
  (zoom plane1 city0 city2 fl1 fl0 fl4):
    success: 0.901
    effects: {(at plane1 city0): 0.967, (at plane1 city2): 0.967, (fuel-level plane1 fl1): 0.954,
      (fuel-level plane1 fl4): 0.954}
  (zoom plane1 city0 city2 fl1 fl0 fl5):
    success: 0.963
    effects: {(at plane1 city0): 0.968, (at plane1 city2): 0.968, (fuel-level plane1 fl1): 0.958,
      (fuel-level plane1 fl5): 0.958}
  (zoom plane1 city0 city2 fl1 fl0 fl6):
    success: 0.938
    effects: {(at plane1 city0): 0.972, (at plane1 city2): 0.972, (fuel-level plane1 fl1): 0.991,
      (fuel-level plane1 fl6): 0.991}
  (zoom plane1 city0 city2 fl1 fl1 fl0):
    success: 0.902
    effects: {(at plane1 city0): 0.955, (at plane1 city2): 0.955, (fuel-level plane1 fl1): 0.984,
      (fuel-level plane1 fl0): 0.984}
  (zoom plane1 city0 city2 fl1 fl1 fl1):
    success: 0.964
    effects: {(at plane1 city0): 0.981, (at plane1 city2): 0.981, (fuel-level plane1 fl1): 0.962}
  (zoom plane1 city0 city2 fl1 fl1 fl2):
    success: 0.935
    effects: {(at plane1 city0): 0.951, (at plane1 city2): 0.951, (fuel-level plane1 fl1): 0.998,
      (fuel-level plane1 fl2): 0.998}
  (zoom plane1 city0 city2 fl1 fl1 fl3):
    success: 0.95
    effects: {(at plane1 city0): 0.974, (at plane1 city2): 0.974, (fuel-level plane1 fl1): 0.961,
      (fuel-level plane1 fl3): 0.961}
  (zoom plane1 city0 city2 fl1 fl1 fl4):
    success: 0.962
    effects: {(at plane1 city0): 0.982, (at plane1 city2): 0.982, (fuel-level plane1 fl1): 0.969,
      (fuel-level plane1 fl4): 0.969}
  (zoom plane1 city0 city2 fl1 fl1 fl5):
    success: 0.944
    effects: {(at plane1 city0): 0.954, (at plane1 city2): 0.954, (fuel-level plane1 fl1): 0.956,
      (fuel-level plane1 fl5): 0.956}
  (zoom plane1 city0 city2 fl1 fl1 fl6):
    success: 0.913
    effects: {(at plane1 city0): 0.977, (at plane1 city2): 0.977, (fuel-level plane1 fl1): 0.999,
      (fuel-level plane1 fl6): 0.999}
  (zoom plane1 city0 city2 fl1 fl2 fl0):
    success: 0.901
    effects: {(at plane1 city0): 0.959, (at plane1 city2): 0.959, (fuel-level plane1 fl1): 0.975,
      (fuel-level plane1 fl0): 0.975}
  (zoom plane1 city0 city2 fl1 fl2 fl1):
    success: 0.979
    effects: {(at plane1 city0): 0.971, (at plane1 city2): 0.971, (fuel-level plane1 fl1): 0.993}
  (zoom plane1 city0 city2 fl1 fl2 fl2):
    success: 0.909
    effects: {(at plane1 city0): 0.984, (at plane1 city2): 0.984, (fuel-level plane1 fl1): 0.984,
      (fuel-level plane1 fl2): 0.984}
  (zoom plane1 city0 city2 fl1 fl2 fl3):
    success: 0.902
    effects: {(at plane1 city0): 0.983, (at plane1 city2): 0.983, (fuel-level plane1 fl1): 0.961,
      (fuel-level plane1 fl3): 0.961}
  (zoom plane1 city0 city2 fl1 fl2 fl4):
    success: 0.941
    effects: {(fuel-level plane1 fl1): 0.955, (fuel-level plane1 fl4): 0.955}
  (zoom plane1 city0 city2 fl1 fl2 fl5):
    success: 0.96
    effects: {(at plane1 city0): 0.983, (at plane1 city2): 0.983, (fuel-level plane1 fl1): 0.988,
      (fuel-level plane1 fl5): 0.988}
  (zoom plane1 city0 city2 fl1 fl2 fl6):
    success: 0.916
    effects: {(at plane1 city0): 0.952, (at plane1 city2): 0.952}
  (zoom plane1 city0 city2 fl1 fl3 fl0):
    success: 0.945
    effects: {(at plane1 city0): 0.994, (at plane1 city2): 0.994, (fuel-level plane1 fl1): 0.998,
      (fuel-level plane1 fl0): 0.998}
  (zoom plane1 city0 city2 fl1 fl3 fl1):
    success: 0.989
    effects: {(at plane1 city0): 0.994, (at plane1 city2): 0.994, (fuel-level plane1 fl1): 0.972}
  (zoom plane1 city0 city2 fl1 fl3 fl2):
    success: 0.981
    effects: {(at plane1 city0): 0.972, (at plane1 city2): 0.972, (fuel-level plane1 fl1): 0.987,
      (fuel-level plane1 fl2): 0.987}
  (zoom plane1 city0 city2 fl1 fl3 fl3):
    success: 0.922
    effects: {(at plane1 city0): 0.983, (at plane1 city2): 0.983, (fuel-level plane1 fl1): 0.981,
      (fuel-level plane1 fl3): 0.981}
  (zoom plane1 city0 city2 fl1 fl3 fl4):
    success: 0.97
    effects: {(at plane1 city0): 0.95, (at plane1 city2): 0.95, (fuel-level plane1 fl1): 0.968,
      (fuel-level plane1 fl4): 0.968}
  (zoom plane1 city0 city2 fl1 fl3 fl5):
    success: 0.936
    effects: {(at plane1 city0): 0.999, (at plane1 city2): 0.999, (fuel-level plane1 fl1): 0.97,
      (fuel-level plane1 fl5): 0.97}
  (zoom plane1 city0 city2 fl1 fl3 fl6):
    success: 0.93
    effects: {(at plane1 city0): 0.971, (at plane1 city2): 0.971, (fuel-level plane1 fl1): 0.973,
      (fuel-level plane1 fl6): 0.973}
  (zoom plane1 city0 city2 fl1 fl4 fl0):
    success: 0.962
    effects: {(at plane1 city0): 0.973, (at plane1 city2): 0.973, (fuel-level plane1 fl1): 0.974,
      (fuel-level plane1 fl0): 0.974}
  (zoom plane1 city0 city2 fl1 fl4 fl1):
    success: 0.965
    effects: {(at plane1 city0): 0.995, (at plane1 city2): 0.995, (fuel-level plane1 fl1): 0.957}
  (zoom plane1 city0 city2 fl1 fl4 fl2):
    success: 0.916
    effects: {(at plane1 city0): 0.968, (at plane1 city2): 0.968, (fuel-level plane1 fl1): 0.98,
      (fuel-level plane1 fl2): 0.98}
  (zoom plane1 city0 city2 fl1 fl4 fl3):
    success: 0.94
    effects: {(at plane1 city0): 0.979, (at plane1 city2): 0.979, (fuel-level plane1 fl1): 0.973,
      (fuel-level plane1 fl3): 0.973}
  (zoom plane1 city0 city2 fl1 fl4 fl4):
    success: 0.912
    effects: {(at plane1 city0): 0.982, (at plane1 city2): 0.982, (fuel-level plane1 fl1): 0.975,
      (fuel-level plane1 fl4): 0.975}
  (zoom plane1 city0 city2 fl1 fl4 fl5):
    success: 0.976
    effects: {(at plane1 city0): 0.98, (at plane1 city2): 0.98, (fuel-level plane1 fl1): 0.999,
      (fuel-level plane1 fl5): 0.999}
  (zoom plane1 city0 city2 fl1 fl4 fl6):
    success: 0.989
    effects: {(at plane1 city0): 0.961, (at plane1 city2): 0.961, (fuel-level plane1 fl1): 0.995,
      (fuel-level plane1 fl6): 0.995}
  (zoom plane1 city0 city2 fl1 fl5 fl0):
    success: 0.97
    effects: {(at plane1 city0): 0.973, (at plane1 city2): 0.973, (fuel-level plane1 fl1): 0.988,
      (fuel-level plane1 fl0): 0.988}
  (zoom plane1 city0 city2 fl1 fl5 fl1):
    success: 0.933
    effects: {(at plane1 city0): 0.973, (at plane1 city2): 0.973, (fuel-level plane1 fl1): 0.989}
  (zoom plane1 city0 city2 fl1 fl5 fl2):
    success: 0.966
    effects: {(at plane1 city0): 0.973, (at plane1 city2): 0.973, (fuel-level plane1 fl1): 0.976,
      (fuel-level plane1 fl2): 0.976}
  (zoom plane1 city0 city2 fl1 fl5 fl3):
    success: 0.929
    effects: {(at plane1 city0): 0.985, (at plane1 city2): 0.985, (fuel-level plane1 fl1): 0.963,
      (fuel-level plane1 fl3): 0.963}
  (zoom plane1 city0 city2 fl1 fl5 fl4):
    success: 0.916
    effects: {(at plane1 city0): 0.98, (at plane1 city2): 0.98, (fuel-level plane1 fl1): 0.987,
      (fuel-level plane1 fl4): 0.987}
  (zoom plane1 city0 city2 fl1 fl5 fl5):
    success: 0.982
    effects: {(at plane1 city0): 0.973, (at plane1 city2): 0.973, (fuel-level plane1 fl1): 0.987,
      (fuel-level plane1 fl5): 0.987}
  (zoom plane1 city0 city2 fl1 fl5 fl6):
    success: 0.962
    effects: {(at plane1 city0): 0.991, (at plane1 city2): 0.991, (fuel-level plane1 fl1): 0.973,
      (fuel-level plane1 fl6): 0.973}
  (zoom plane1 city0 city2 fl1 fl6 fl0):
    success: 0.907
    effects: {(at plane1 city0): 0.967, (at plane1 city2): 0.967, (fuel-level plane1 fl1): 0.983,
      (fuel-level plane1 fl0): 0.983}
  (zoom plane1 city0 city2 fl1 fl6 fl1):
    success: 0.97
    effects: {(at plane1 city0): 0.975, (at plane1 city2): 0.975, (fuel-level plane1 fl1): 0.968}
  (zoom plane1 city0 city2 fl1 fl6 fl2):
    success: 0.942
    effects: {(at plane1 city0): 0.972, (at plane1 city2): 0.972, (fuel-level plane1 fl1): 0.989,
      (fuel-level plane1 fl2): 0.989}
  (zoom plane1 city0 city2 fl1 fl6 fl3):
    success: 0.917
    effects: {(at plane1 city0): 0.97, (at plane1 city2): 0.97, (fuel-level plane1 fl1): 0.994,
      (fuel-level plane1 fl3): 0.994}
  (zoom plane1 city0 city2 fl1 fl6 fl4):
    success: 0.947
    effects: {(at plane1 city0): 0.977, (at plane1 city2): 0.977, (fuel-level plane1 fl1): 0.997,
      (fuel-level plane1 fl4): 0.997}
  (zoom plane1 city0 city2 fl1 fl6 fl5):
    success: 0.902
    effects: {(at plane1 city0): 0.971, (at plane1 city2): 0.971, (fuel-level plane1 fl1): 0.963,
      (fuel-level plane1 fl5): 0.963}
  (zoom plane1 city0 city2 fl1 fl6 fl6):
    success: 0.928
    effects: {(at plane1 city0): 0.995, (at plane1 city2): 0.995, (fuel-level plane1 fl1): 0.956,
      (fuel-level plane1 fl6): 0.956}
  (zoom plane1 city0 city2 fl2 fl0 fl0):
    success: 0.988
    effects: {(at plane1 city0): 0.961, (at plane1 city2): 0.961, (fuel-level plane1 fl2): 0.991,
      (fuel-level plane1 fl0): 0.991}
  (zoom plane1 city0 city2 fl2 fl0 fl1):
    success: 0.965
    effects: {(at plane1 city0): 0.979, (at plane1 city2): 0.979, (fuel-level plane1 fl2): 0.99,
      (fuel-level plane1 fl1): 0.99}
  (zoom plane1 city0 city2 fl2 fl0 fl2):
    success: 0.977
    effects: {(at plane1 city0): 0.995, (at plane1 city2): 0.995, (fuel-level plane1 fl2): 0.965}
  (zoom plane1 city0 city2 fl2 fl0 fl3):
    success: 0.934
    effects: {(at plane1 city0): 0.983, (at plane1 city2): 0.983, (fuel-level plane1 fl2): 0.985,
      (fuel-level plane1 fl3): 0.985}
  (zoom plane1 city0 city2 fl2 fl0 fl4):
    success: 0.945
    effects: {(at plane1 city0): 0.973, (at plane1 city2): 0.973, (fuel-level plane1 fl2): 0.966,
      (fuel-level plane1 fl4): 0.966}
  (zoom plane1 city0 city2 fl2 fl0 fl5):
    success: 0.92
    effects: {(at plane1 city0): 0.971, (at plane1 city2): 0.971, (fuel-level plane1 fl2): 0.959,
      (fuel-level plane1 fl5): 0.959}
  (zoom plane1 city0 city2 fl2 fl0 fl6):
    success: 0.966
    effects: {(at plane1 city0): 0.988, (at plane1 city2): 0.988, (fuel-level plane1 fl2): 0.967,
      (fuel-level plane1 fl6): 0.967}
  (zoom plane1 city0 city2 fl2 fl1 fl0):
    success: 0.916
    effects: {(at plane1 city0): 0.987, (at plane1 city2): 0.987, (fuel-level plane1 fl2): 0.977,
      (fuel-level plane1 fl0): 0.977}
  (zoom plane1 city0 city2 fl2 fl1 fl1):
    success: 0.937
    effects: {(at plane1 city0): 0.979, (at plane1 city2): 0.979, (fuel-level plane1 fl2): 0.998,
      (fuel-level plane1 fl1): 0.998}
  (zoom plane1 city0 city2 fl2 fl1 fl2):
    success: 0.978
    effects: {(at plane1 city0): 0.986, (at plane1 city2): 0.986, (fuel-level plane1 fl2): 0.956}
  (zoom plane1 city0 city2 fl2 fl1 fl3):
    success: 0.985
    effects: {(at plane1 city0): 0.992, (at plane1 city2): 0.992, (fuel-level plane1 fl2): 0.984,
      (fuel-level plane1 fl3): 0.984}
  (zoom plane1 city0 city2 fl2 fl1 fl4):
    success: 0.934
    effects: {(at plane1 city0): 0.987, (at plane1 city2): 0.987, (fuel-level plane1 fl2): 0.972,
      (fuel-level plane1 fl4): 0.972}
  (zoom plane1 city0 city2 fl2 fl1 fl5):
    success: 0.949
    effects: {(at plane1 city0): 0.978, (at plane1 city2): 0.978, (fuel-level plane1 fl2): 0.952,
      (fuel-level plane1 fl5): 0.952}
  (zoom plane1 city0 city2 fl2 fl1 fl6):
    success: 0.972
    effects: {(at plane1 city0): 0.998, (at plane1 city2): 0.998, (fuel-level plane1 fl2): 0.989,
      (fuel-level plane1 fl6): 0.989}
  (zoom plane1 city0 city2 fl2 fl2 fl0):
    success: 0.935
    effects: {(at plane1 city0): 0.965, (at plane1 city2): 0.965, (fuel-level plane1 fl2): 0.966,
      (fuel-level plane1 fl0): 0.966}
  (zoom plane1 city0 city2 fl2 fl2 fl1):
    success: 0.943
    effects: {(at plane1 city0): 0.971, (at plane1 city2): 0.971}
  (zoom plane1 city0 city2 fl2 fl2 fl2):
    success: 0.907
    effects: {(at plane1 city0): 0.963, (at plane1 city2): 0.963, (fuel-level plane1 fl2): 0.971}
  (zoom plane1 city0 city2 fl2 fl2 fl3):
    success: 0.928
    effects: {(at plane1 city0): 0.979, (at plane1 city2): 0.979, (fuel-level plane1 fl2): 0.967,
      (fuel-level plane1 fl3): 0.967}
  (zoom plane1 city0 city2 fl2 fl2 fl4):
    success: 0.963
    effects: {(at plane1 city0): 0.978, (at plane1 city2): 0.978, (fuel-level plane1 fl2): 0.998,
      (fuel-level plane1 fl4): 0.998}
  (zoom plane1 city0 city2 fl2 fl2 fl5):
    success: 0.924
    effects: {(at plane1 city0): 0.955, (at plane1 city2): 0.955, (fuel-level plane1 fl2): 0.984,
      (fuel-level plane1 fl5): 0.984}
  (zoom plane1 city0 city2 fl2 fl2 fl6):
    success: 0.914
    effects: {(at plane1 city0): 0.996, (at plane1 city2): 0.996, (fuel-level plane1 fl2): 0.993,
      (fuel-level plane1 fl6): 0.993}
  (zoom plane1 city0 city2 fl2 fl3 fl0):
    success: 0.903
    effects: {(at plane1 city0): 0.977, (at plane1 city2): 0.977, (fuel-level plane1 fl2): 0.997,
      (fuel-level plane1 fl0): 0.997}
  (zoom plane1 city0 city2 fl2 fl3 fl1):
    success: 0.953
    effects: {(at plane1 city0): 0.96, (at plane1 city2): 0.96, (fuel-level plane1 fl2): 0.986,
      (fuel-level plane1 fl1): 0.986}
  (zoom plane1 city0 city2 fl2 fl3 fl2):
    success: 0.968
    effects: {(at plane1 city0): 0.998, (at plane1 city2): 0.998, (fuel-level plane1 fl2): 0.967}
  (zoom plane1 city0 city2 fl2 fl3 fl3):
    success: 0.956
    effects: {(at plane1 city0): 0.993, (at plane1 city2): 0.993, (fuel-level plane1 fl2): 0.958,
      (fuel-level plane1 fl3): 0.958}
  (zoom plane1 city0 city2 fl2 fl3 fl4):
    success: 0.916
    effects: {(at plane1 city0): 0.951, (at plane1 city2): 0.951, (fuel-level plane1 fl2): 0.963,
      (fuel-level plane1 fl4): 0.963}
  (zoom plane1 city0 city2 fl2 fl3 fl5):
    success: 0.954
    effects: {(at plane1 city0): 0.983, (at plane1 city2): 0.983, (fuel-level plane1 fl2): 0.99,
      (fuel-level plane1 fl5): 0.99}
  (zoom plane1 city0 city2 fl2 fl3 fl6):
    success: 0.966
    effects: {(at plane1 city0): 0.974, (at plane1 city2): 0.974}
  (zoom plane1 city0 city2 fl2 fl4 fl0):
    success: 0.915
    effects: {(at plane1 city0): 0.989, (at plane1 city2): 0.989, (fuel-level plane1 fl2): 0.954,
      (fuel-level plane1 fl0): 0.954}
  (zoom plane1 city0 city2 fl2 fl4 fl1):
    success: 0.96
    effects: {(at plane1 city0): 0.985, (at plane1 city2): 0.985, (fuel-level plane1 fl2): 0.976,
      (fuel-level plane1 fl1): 0.976}
  (zoom plane1 city0 city2 fl2 fl4 fl2):
    success: 0.98
    effects: {(at plane1 city0): 0.957, (at plane1 city2): 0.957, (fuel-level plane1 fl2): 0.998}
  (zoom plane1 city0 city2 fl2 fl4 fl3):
    success: 0.94
    effects: {(at plane1 city0): 0.982, (at plane1 city2): 0.982, (fuel-level plane1 fl2): 0.972,
      (fuel-level plane1 fl3): 0.972}
  (zoom plane1 city0 city2 fl2 fl4 fl4):
    success: 0.971
    effects: {(at plane1 city0): 0.98, (at plane1 city2): 0.98, (fuel-level plane1 fl2): 0.972,
      (fuel-level plane1 fl4): 0.972}
  (zoom plane1 city0 city2 fl2 fl4 fl5):
    success: 0.938
    effects: {(at plane1 city0): 0.969, (at plane1 city2): 0.969, (fuel-level plane1 fl2): 0.999,
      (fuel-level plane1 fl5): 0.999}
  (zoom plane1 city0 city2 fl2 fl4 fl6):
    success: 0.984
    effects: {(at plane1 city0): 0.995, (at plane1 city2): 0.995, (fuel-level plane1 fl2): 0.996,
      (fuel-level plane1 fl6): 0.996}
  (zoom plane1 city0 city2 fl2 fl5 fl0):
    success: 0.98
    effects: {(at plane1 city0): 0.955, (at plane1 city2): 0.955, (fuel-level plane1 fl2): 0.963,
      (fuel-level plane1 fl0): 0.963}
  (zoom plane1 city0 city2 fl2 fl5 fl1):
    success: 0.934
    effects: {(at plane1 city0): 0.978, (at plane1 city2): 0.978, (fuel-level plane1 fl2): 0.956,
      (fuel-level plane1 fl1): 0.956}
  (zoom plane1 city0 city2 fl2 fl5 fl2):
    success: 0.922
    effects: {(at plane1 city0): 0.99, (at plane1 city2): 0.99, (fuel-level plane1 fl2): 0.97}
  (zoom plane1 city0 city2 fl2 fl5 fl3):
    success: 0.967
    effects: {(at plane1 city0): 0.99, (at plane1 city2): 0.99, (fuel-level plane1 fl2): 0.97,
      (fuel-level plane1 fl3): 0.97}
  (zoom plane1 city0 city2 fl2 fl5 fl4):
    success: 0.983
    effects: {(at plane1 city0): 0.979, (at plane1 city2): 0.979, (fuel-level plane1 fl2): 0.966,
      (fuel-level plane1 fl4): 0.966}
  (zoom plane1 city0 city2 fl2 fl5 fl5):
    success: 0.956
    effects: {(at plane1 city0): 0.991, (at plane1 city2): 0.991, (fuel-level plane1 fl2): 0.97,
      (fuel-level plane1 fl5): 0.97}
  (zoom plane1 city0 city2 fl2 fl5 fl6):
    success: 0.988
    effects: {(at plane1 city0): 0.963, (at plane1 city2): 0.963, (fuel-level plane1 fl2): 0.995,
      (fuel-level plane1 fl6): 0.995}
  (zoom plane1 city0 city2 fl2 fl6 fl0):
    success: 0.938
    effects: {(at plane1 city0): 0.954, (at plane1 city2): 0.954, (fuel-level plane1 fl2): 0.978,
      (fuel-level plane1 fl0): 0.978}
  (zoom plane1 city0 city2 fl2 fl6 fl1):
    success: 0.947
    effects: {(at plane1 city0): 0.978, (at plane1 city2): 0.978, (fuel-level plane1 fl2): 0.982,
      (fuel-level plane1 fl1): 0.982}
  (zoom plane1 city0 city2 fl2 fl6 fl2):
    success: 0.933
    effects: {(at plane1 city0): 0.99, (at plane1 city2): 0.99, (fuel-level plane1 fl2): 0.989}
  (zoom plane1 city0 city2 fl2 fl6 fl3):
    success: 0.912
    effects: {(at plane1 city0): 0.963, (at plane1 city2): 0.963, (fuel-level plane1 fl2): 0.985,
      (fuel-level plane1 fl3): 0.985}
  (zoom plane1 city0 city2 fl2 fl6 fl4):
    success: 0.934
    effects: {(at plane1 city0): 0.972, (at plane1 city2): 0.972, (fuel-level plane1 fl2): 0.979,
      (fuel-level plane1 fl4): 0.979}
  (zoom plane1 city0 city2 fl2 fl6 fl5):
    success: 0.967
    effects: {(at plane1 city0): 0.987, (at plane1 city2): 0.987, (fuel-level plane1 fl2): 0.962,
      (fuel-level plane1 fl5): 0.962}
  (zoom plane1 city0 city2 fl2 fl6 fl6):
    success: 0.943
    effects: {(at plane1 city0): 0.995, (at plane1 city2): 0.995, (fuel-level plane1 fl2): 0.987,
      (fuel-level plane1 fl6): 0.987}
  (zoom plane1 city0 city2 fl3 fl0 fl0):
    success: 0.948
    effects: {(at plane1 city0): 0.972, (at plane1 city2): 0.972, (fuel-level plane1 fl3): 0.97,
      (fuel-level plane1 fl0): 0.97}
  (zoom plane1 city0 city2 fl3 fl0 fl1):
    success: 0.978
    effects: {(at plane1 city0): 0.982, (at plane1 city2): 0.982, (fuel-level plane1 fl3): 0.998,
      (fuel-level plane1 fl1): 0.998}
  (zoom plane1 city0 city2 fl3 fl0 fl2):
    success: 0.959
    effects: {(at plane1 city0): 0.989, (at plane1 city2): 0.989, (fuel-level plane1 fl3): 0.992,
      (fuel-level plane1 fl2): 0.992}
  (zoom plane1 city0 city2 fl3 fl0 fl3):
    success: 0.944
    effects: {(at plane1 city0): 0.987, (at plane1 city2): 0.987, (fuel-level plane1 fl3): 0.953}
  (zoom plane1 city0 city2 fl3 fl0 fl4):
    success: 0.986
    effects: {(at plane1 city0): 0.965, (at plane1 city2): 0.965, (fuel-level plane1 fl3): 0.972,
      (fuel-level plane1 fl4): 0.972}
  (zoom plane1 city0 city2 fl3 fl0 fl5):
    success: 0.937
    effects: {(at plane1 city0): 0.983, (at plane1 city2): 0.983, (fuel-level plane1 fl3): 0.999,
      (fuel-level plane1 fl5): 0.999}
  (zoom plane1 city0 city2 fl3 fl0 fl6):
    success: 0.951
    effects: {(at plane1 city0): 0.974, (at plane1 city2): 0.974, (fuel-level plane1 fl3): 0.96,
      (fuel-level plane1 fl6): 0.96}
  (zoom plane1 city0 city2 fl3 fl1 fl0):
    success: 0.925
    effects: {(at plane1 city0): 0.96, (at plane1 city2): 0.96, (fuel-level plane1 fl3): 0.974,
      (fuel-level plane1 fl0): 0.974}
  (zoom plane1 city0 city2 fl3 fl1 fl1):
    success: 0.936
    effects: {(at plane1 city0): 0.979, (at plane1 city2): 0.979, (fuel-level plane1 fl3): 0.992,
      (fuel-level plane1 fl1): 0.992}
  (zoom plane1 city0 city2 fl3 fl1 fl2):
    success: 0.911
    effects: {(at plane1 city0): 0.979, (at plane1 city2): 0.979, (fuel-level plane1 fl3): 0.958,
      (fuel-level plane1 fl2): 0.958}
  (zoom plane1 city0 city2 fl3 fl1 fl3):
    success: 0.927
    effects: {(at plane1 city0): 0.974, (at plane1 city2): 0.974, (fuel-level plane1 fl3): 0.991}
  (zoom plane1 city0 city2 fl3 fl1 fl4):
    success: 0.975
    effects: {(at plane1 city0): 0.979, (at plane1 city2): 0.979, (fuel-level plane1 fl3): 0.956,
      (fuel-level plane1 fl4): 0.956}
  (zoom plane1 city0 city2 fl3 fl1 fl5):
    success: 0.947
    effects: {(at plane1 city0): 0.994, (at plane1 city2): 0.994, (fuel-level plane1 fl3): 0.967,
      (fuel-level plane1 fl5): 0.967}
  (zoom plane1 city0 city2 fl3 fl1 fl6):
    success: 0.928
    effects: {(at plane1 city0): 0.985, (at plane1 city2): 0.985, (fuel-level plane1 fl3): 0.976,
      (fuel-level plane1 fl6): 0.976}
  (zoom plane1 city0 city2 fl3 fl2 fl0):
    success: 0.973
    effects: {(at plane1 city0): 0.958, (at plane1 city2): 0.958, (fuel-level plane1 fl3): 0.993,
      (fuel-level plane1 fl0): 0.993}
  (zoom plane1 city0 city2 fl3 fl2 fl1):
    success: 0.962
    effects: {(at plane1 city0): 0.97, (at plane1 city2): 0.97, (fuel-level plane1 fl3): 0.999,
      (fuel-level plane1 fl1): 0.999}
  (zoom plane1 city0 city2 fl3 fl2 fl2):
    success: 0.919
    effects: {(at plane1 city0): 0.957, (at plane1 city2): 0.957, (fuel-level plane1 fl3): 0.965,
      (fuel-level plane1 fl2): 0.965}
  (zoom plane1 city0 city2 fl3 fl2 fl3):
    success: 0.956
    effects: {(at plane1 city0): 0.995, (at plane1 city2): 0.995, (fuel-level plane1 fl3): 0.973}
  (zoom plane1 city0 city2 fl3 fl2 fl4):
    success: 0.982
    effects: {(at plane1 city0): 0.979, (at plane1 city2): 0.979, (fuel-level plane1 fl3): 0.973,
      (fuel-level plane1 fl4): 0.973}
  (zoom plane1 city0 city2 fl3 fl2 fl5):
    success: 0.965
    effects: {(at plane1 city0): 0.985, (at plane1 city2): 0.985, (fuel-level plane1 fl3): 0.984,
      (fuel-level plane1 fl5): 0.984}
  (zoom plane1 city0 city2 fl3 fl2 fl6):
    success: 0.953
    effects: {(at plane1 city0): 0.978, (at plane1 city2): 0.978, (fuel-level plane1 fl3): 0.982,
      (fuel-level plane1 fl6): 0.982}
  (zoom plane1 city0 city2 fl3 fl3 fl0):
    success: 0.936
    effects: {(at plane1 city0): 0.955, (at plane1 city2): 0.955, (fuel-level plane1 fl3): 0.982,
      (fuel-level plane1 fl0): 0.982}
  (zoom plane1 city0 city2 fl3 fl3 fl1):
    success: 0.941
    effects: {(at plane1 city0): 0.978, (at plane1 city2): 0.978, (fuel-level plane1 fl3): 0.985,
      (fuel-level plane1 fl1): 0.985}
  (zoom plane1 city0 city2 fl3 fl3 fl2):
    success: 0.99
    effects: {(at plane1 city0): 0.955, (at plane1 city2): 0.955, (fuel-level plane1 fl3): 0.998,
      (fuel-level plane1 fl2): 0.998}
  (zoom plane1 city0 city2 fl3 fl3 fl3):
    success: 0.911
    effects: {(at plane1 city0): 0.984, (at plane1 city2): 0.984, (fuel-level plane1 fl3): 0.974}
  (zoom plane1 city0 city2 fl3 fl3 fl4):
    success: 0.917
    effects: {(at plane1 city0): 0.998, (at plane1 city2): 0.998, (fuel-level plane1 fl3): 0.991,
      (fuel-level plane1 fl4): 0.991}
  (zoom plane1 city0 city2 fl3 fl3 fl5):
    success: 0.923
    effects: {(at plane1 city0): 0.97, (at plane1 city2): 0.97, (fuel-level plane1 fl3): 0.974,
      (fuel-level plane1 fl5): 0.974}
  (zoom plane1 city0 city2 fl3 fl3 fl6):
    success: 0.982
    effects: {(at plane1 city0): 0.955, (at plane1 city2): 0.955, (fuel-level plane1 fl3): 0.951,
      (fuel-level plane1 fl6): 0.951}
  (zoom plane1 city0 city2 fl3 fl4 fl0):
    success: 0.946
    effects: {(at plane1 city0): 0.988, (at plane1 city2): 0.988, (fuel-level plane1 fl3): 0.996,
      (fuel-level plane1 fl0): 0.996}
  (zoom plane1 city0 city2 fl3 fl4 fl1):
    success: 0.936
    effects: {(at plane1 city0): 0.98, (at plane1 city2): 0.98, (fuel-level plane1 fl3): 0.968,
      (fuel-level plane1 fl1): 0.968}
  (zoom plane1 city0 city2 fl3 fl4 fl2):
    success: 0.961
    effects: {(at plane1 city0): 0.989, (at plane1 city2): 0.989, (fuel-level plane1 fl3): 0.963,
      (fuel-level plane1 fl2): 0.963}
  (zoom plane1 city0 city2 fl3 fl4 fl3):
    success: 0.901
    effects: {(at plane1 city0): 0.951, (at plane1 city2): 0.951, (fuel-level plane1 fl3): 0.973}
  (zoom plane1 city0 city2 fl3 fl4 fl4):
    success: 0.958
    effects: {(at plane1 city0): 0.968, (at plane1 city2): 0.968, (fuel-level plane1 fl3): 0.959,
      (fuel-level plane1 fl4): 0.959}
  (zoom plane1 city0 city2 fl3 fl4 fl5):
    success: 0.951
    effects: {(at plane1 city0): 0.994, (at plane1 city2): 0.994, (fuel-level plane1 fl3): 0.964,
      (fuel-level plane1 fl5): 0.964}
  (zoom plane1 city0 city2 fl3 fl4 fl6):
    success: 0.956
    effects: {(at plane1 city0): 0.98, (at plane1 city2): 0.98, (fuel-level plane1 fl3): 0.988,
      (fuel-level plane1 fl6): 0.988}
  (zoom plane1 city0 city2 fl3 fl5 fl0):
    success: 0.906
    effects: {(at plane1 city0): 0.997, (at plane1 city2): 0.997, (fuel-level plane1 fl3): 0.965,
      (fuel-level plane1 fl0): 0.965}
  (zoom plane1 city0 city2 fl3 fl5 fl1):
    success: 0.945
    effects: {(at plane1 city0): 0.996, (at plane1 city2): 0.996, (fuel-level plane1 fl3): 0.98,
      (fuel-level plane1 fl1): 0.98}
  (zoom plane1 city0 city2 fl3 fl5 fl2):
    success: 0.938
    effects: {(at plane1 city0): 0.967, (at plane1 city2): 0.967, (fuel-level plane1 fl3): 0.995,
      (fuel-level plane1 fl2): 0.995}
  (zoom plane1 city0 city2 fl3 fl5 fl3):
    success: 0.961
    effects: {(at plane1 city0): 0.996, (at plane1 city2): 0.996, (fuel-level plane1 fl3): 0.983}
  (zoom plane1 city0 city2 fl3 fl5 fl4):
    success: 0.91
    effects: {(at plane1 city0): 0.978, (at plane1 city2): 0.978, (fuel-level plane1 fl3): 0.952,
      (fuel-level plane1 fl4): 0.952}
  (zoom plane1 city0 city2 fl3 fl5 fl5):
    success: 0.923
    effects: {(at plane1 city0): 0.956, (at plane1 city2): 0.956, (fuel-level plane1 fl3): 0.97,
      (fuel-level plane1 fl5): 0.97}
  (zoom plane1 city0 city2 fl3 fl5 fl6):
    success: 0.935
    effects: {(at plane1 city0): 0.973, (at plane1 city2): 0.973, (fuel-level plane1 fl3): 0.986,
      (fuel-level plane1 fl6): 0.986}
  (zoom plane1 city0 city2 fl3 fl6 fl0):
    success: 0.983
    effects: {(at plane1 city0): 0.973, (at plane1 city2): 0.973, (fuel-level plane1 fl3): 0.959,
      (fuel-level plane1 fl0): 0.959}
  (zoom plane1 city0 city2 fl3 fl6 fl1):
    success: 0.906
    effects: {(at plane1 city0): 0.966, (at plane1 city2): 0.966, (fuel-level plane1 fl3): 0.957,
      (fuel-level plane1 fl1): 0.957}
  (zoom plane1 city0 city2 fl3 fl6 fl2):
    success: 0.969
    effects: {(at plane1 city0): 0.979, (at plane1 city2): 0.979, (fuel-level plane1 fl3): 0.967,
      (fuel-level plane1 fl2): 0.967}
  (zoom plane1 city0 city2 fl3 fl6 fl3):
    success: 0.963
    effects: {(at plane1 city0): 0.989, (at plane1 city2): 0.989, (fuel-level plane1 fl3): 0.999}
  (zoom plane1 city0 city2 fl3 fl6 fl4):
    success: 0.958
    effects: {(at plane1 city0): 0.964, (at plane1 city2): 0.964, (fuel-level plane1 fl3): 0.977,
      (fuel-level plane1 fl4): 0.977}
  (zoom plane1 city0 city2 fl3 fl6 fl5):
    success: 0.925
    effects: {(at plane1 city0): 0.972, (at plane1 city2): 0.972, (fuel-level plane1 fl3): 0.968,
      (fuel-level plane1 fl5): 0.968}
  (zoom plane1 city0 city2 fl3 fl6 fl6):
    success: 0.959
    effects: {(at plane1 city0): 0.985, (at plane1 city2): 0.985, (fuel-level plane1 fl3): 0.977,
      (fuel-level plane1 fl6): 0.977}
  (zoom plane1 city0 city2 fl4 fl0 fl0):
    success: 0.949
    effects: {(at plane1 city0): 0.985, (at plane1 city2): 0.985, (fuel-level plane1 fl4): 0.967,
      (fuel-level plane1 fl0): 0.967}
  (zoom plane1 city0 city2 fl4 fl0 fl1):
    success: 0.911
    effects: {(at plane1 city0): 0.97, (at plane1 city2): 0.97, (fuel-level plane1 fl4): 0.96,
      (fuel-level plane1 fl1): 0.96}
  (zoom plane1 city0 city2 fl4 fl0 fl2):
    success: 0.939
    effects: {(at plane1 city0): 0.981, (at plane1 city2): 0.981, (fuel-level plane1 fl4): 0.987,
      (fuel-level plane1 fl2): 0.987}
  (zoom plane1 city0 city2 fl4 fl0 fl3):
    success: 0.943
    effects: {(at plane1 city0): 0.951, (at plane1 city2): 0.951, (fuel-level plane1 fl4): 0.956,
      (fuel-level plane1 fl3): 0.956}
  (zoom plane1 city0 city2 fl4 fl0 fl4):
    success: 0.981
    effects: {(at plane1 city0): 0.961, (at plane1 city2): 0.961, (fuel-level plane1 fl4): 0.993}
  (zoom plane1 city0 city2 fl4 fl0 fl5):
    success: 0.941
    effects: {(at plane1 city0): 0.956, (at plane1 city2): 0.956, (fuel-level plane1 fl4): 0.953,
      (fuel-level plane1 fl5): 0.953}
  (zoom plane1 city0 city2 fl4 fl0 fl6):
    success: 0.939
    effects: {(at plane1 city0): 0.993, (at plane1 city2): 0.993, (fuel-level plane1 fl4): 0.998,
      (fuel-level plane1 fl6): 0.998}
  (zoom plane1 city0 city2 fl4 fl1 fl0):
    success: 0.962
    effects: {(at plane1 city0): 0.99, (at plane1 city2): 0.99, (fuel-level plane1 fl4): 0.957,
      (fuel-level plane1 fl0): 0.957}
  (zoom plane1 city0 city2 fl4 fl1 fl1):
    success: 0.917
    effects: {(at plane1 city0): 0.957, (at plane1 city2): 0.957, (fuel-level plane1 fl4): 0.999,
      (fuel-level plane1 fl1): 0.999}
  (zoom plane1 city0 city2 fl4 fl1 fl2):
    success: 0.91
    effects: {(at plane1 city0): 0.952, (at plane1 city2): 0.952, (fuel-level plane1 fl4): 0.959,
      (fuel-level plane1 fl2): 0.959}
  (zoom plane1 city0 city2 fl4 fl1 fl3):
    success: 0.977
    effects: {(at plane1 city0): 0.965, (at plane1 city2): 0.965, (fuel-level plane1 fl4): 0.955,
      (fuel-level plane1 fl3): 0.955}
  (zoom plane1 city0 city2 fl4 fl1 fl4):
    success: 0.923
    effects: {(at plane1 city0): 0.965, (at plane1 city2): 0.965, (fuel-level plane1 fl4): 0.962}
  (zoom plane1 city0 city2 fl4 fl1 fl5):
    success: 0.949
    effects: {(at plane1 city0): 0.976, (at plane1 city2): 0.976, (fuel-level plane1 fl4): 0.96,
      (fuel-level plane1 fl5): 0.96}
  (zoom plane1 city0 city2 fl4 fl1 fl6):
    success: 0.985
    effects: {(at plane1 city0): 0.979, (at plane1 city2): 0.979, (fuel-level plane1 fl4): 0.98,
      (fuel-level plane1 fl6): 0.98}
  (zoom plane1 city0 city2 fl4 fl2 fl0):
    success: 0.937
    effects: {(at plane1 city0): 0.99, (at plane1 city2): 0.99, (fuel-level plane1 fl4): 0.968,
      (fuel-level plane1 fl0): 0.968}
  (zoom plane1 city0 city2 fl4 fl2 fl1):
    success: 0.97
    effects: {(at plane1 city0): 0.96, (at plane1 city2): 0.96, (fuel-level plane1 fl4): 0.993,
      (fuel-level plane1 fl1): 0.993}
  (zoom plane1 city0 city2 fl4 fl2 fl2):
    success: 0.916
    effects: {(at plane1 city0): 0.973, (at plane1 city2): 0.973, (fuel-level plane1 fl4): 0.983,
      (fuel-level plane1 fl2): 0.983}
  (zoom plane1 city0 city2 fl4 fl2 fl3):
    success: 0.974
    effects: {(at plane1 city0): 0.965, (at plane1 city2): 0.965, (fuel-level plane1 fl4): 0.959,
      (fuel-level plane1 fl3): 0.959}
  (zoom plane1 city0 city2 fl4 fl2 fl4):
    success: 0.975
    effects: {(at plane1 city0): 0.962, (at plane1 city2): 0.962, (fuel-level plane1 fl4): 0.976}
  (zoom plane1 city0 city2 fl4 fl2 fl5):
    success: 0.959
    effects: {(at plane1 city0): 0.98, (at plane1 city2): 0.98, (fuel-level plane1 fl4): 0.979,
      (fuel-level plane1 fl5): 0.979}
  (zoom plane1 city0 city2 fl4 fl2 fl6):
    success: 0.915
    effects: {(at plane1 city0): 0.978, (at plane1 city2): 0.978, (fuel-level plane1 fl4): 0.98,
      (fuel-level plane1 fl6): 0.98}
  (zoom plane1 city0 city2 fl4 fl3 fl0):
    success: 0.932
    effects: {(fuel-level plane1 fl4): 0.964, (fuel-level plane1 fl0): 0.964}
  (zoom plane1 city0 city2 fl4 fl3 fl1):
    success: 0.946
    effects: {(at plane1 city0): 0.966, (at plane1 city2): 0.966, (fuel-level plane1 fl4): 0.958,
      (fuel-level plane1 fl1): 0.958}
  (zoom plane1 city0 city2 fl4 fl3 fl2):
    success: 0.901
    effects: {(at plane1 city0): 0.978, (at plane1 city2): 0.978, (fuel-level plane1 fl4): 0.967,
      (fuel-level plane1 fl2): 0.967}
  (zoom plane1 city0 city2 fl4 fl3 fl3):
    success: 0.982
    effects: {(at plane1 city0): 0.976, (at plane1 city2): 0.976, (fuel-level plane1 fl4): 0.997,
      (fuel-level plane1 fl3): 0.997}
  (zoom plane1 city0 city2 fl4 fl3 fl4):
    success: 0.967
    effects: {(at plane1 city0): 0.998, (at plane1 city2): 0.998, (fuel-level plane1 fl4): 0.967}
  (zoom plane1 city0 city2 fl4 fl3 fl5):
    success: 0.986
    effects: {(fuel-level plane1 fl4): 0.97, (fuel-level plane1 fl5): 0.97}
  (zoom plane1 city0 city2 fl4 fl3 fl6):
    success: 0.945
    effects: {(at plane1 city0): 0.963, (at plane1 city2): 0.963, (fuel-level plane1 fl4): 0.979,
      (fuel-level plane1 fl6): 0.979}
  (zoom plane1 city0 city2 fl4 fl4 fl0):
    success: 0.928
    effects: {(at plane1 city0): 0.959, (at plane1 city2): 0.959, (fuel-level plane1 fl4): 0.992,
      (fuel-level plane1 fl0): 0.992}
  (zoom plane1 city0 city2 fl4 fl4 fl1):
    success: 0.926
    effects: {(at plane1 city0): 0.951, (at plane1 city2): 0.951, (fuel-level plane1 fl4): 0.983,
      (fuel-level plane1 fl1): 0.983}
  (zoom plane1 city0 city2 fl4 fl4 fl2):
    success: 0.929
    effects: {(at plane1 city0): 0.98, (at plane1 city2): 0.98, (fuel-level plane1 fl4): 0.983,
      (fuel-level plane1 fl2): 0.983}
  (zoom plane1 city0 city2 fl4 fl4 fl3):
    success: 0.957
    effects: {(at plane1 city0): 0.958, (at plane1 city2): 0.958, (fuel-level plane1 fl4): 0.962,
      (fuel-level plane1 fl3): 0.962}
  (zoom plane1 city0 city2 fl4 fl4 fl4):
    success: 0.911
    effects: {(at plane1 city0): 0.978, (at plane1 city2): 0.978, (fuel-level plane1 fl4): 0.987}
  (zoom plane1 city0 city2 fl4 fl4 fl5):
    success: 0.935
    effects: {(at plane1 city0): 0.966, (at plane1 city2): 0.966, (fuel-level plane1 fl4): 0.981,
      (fuel-level plane1 fl5): 0.981}
  (zoom plane1 city0 city2 fl4 fl4 fl6):
    success: 0.923
    effects: {(fuel-level plane1 fl4): 0.99, (fuel-level plane1 fl6): 0.99}
  (zoom plane1 city0 city2 fl4 fl5 fl0):
    success: 0.935
    effects: {(at plane1 city0): 0.983, (at plane1 city2): 0.983, (fuel-level plane1 fl4): 0.984,
      (fuel-level plane1 fl0): 0.984}
  (zoom plane1 city0 city2 fl4 fl5 fl1):
    success: 0.985
    effects: {(at plane1 city0): 0.983, (at plane1 city2): 0.983, (fuel-level plane1 fl4): 0.994,
      (fuel-level plane1 fl1): 0.994}
  (zoom plane1 city0 city2 fl4 fl5 fl2):
    success: 0.962
    effects: {(at plane1 city0): 0.991, (at plane1 city2): 0.991, (fuel-level plane1 fl4): 0.951,
      (fuel-level plane1 fl2): 0.951}
  (zoom plane1 city0 city2 fl4 fl5 fl3):
    success: 0.917
    effects: {(at plane1 city0): 0.955, (at plane1 city2): 0.955, (fuel-level plane1 fl4): 0.963,
      (fuel-level plane1 fl3): 0.963}
  (zoom plane1 city0 city2 fl4 fl5 fl4):
    success: 0.984
    effects: {(at plane1 city0): 0.991, (at plane1 city2): 0.991, (fuel-level plane1 fl4): 0.982}
  (zoom plane1 city0 city2 fl4 fl5 fl5):
    success: 0.951
    effects: {(at plane1 city0): 0.979, (at plane1 city2): 0.979, (fuel-level plane1 fl4): 0.998,
      (fuel-level plane1 fl5): 0.998}
  (zoom plane1 city0 city2 fl4 fl5 fl6):
    success: 0.987
    effects: {(at plane1 city0): 0.998, (at plane1 city2): 0.998, (fuel-level plane1 fl4): 0.976,
      (fuel-level plane1 fl6): 0.976}
  (zoom plane1 city0 city2 fl4 fl6 fl0):
    success: 0.945
    effects: {(at plane1 city0): 0.958, (at plane1 city2): 0.958, (fuel-level plane1 fl4): 0.988,
      (fuel-level plane1 fl0): 0.988}
  (zoom plane1 city0 city2 fl4 fl6 fl1):
    success: 0.989
    effects: {(at plane1 city0): 0.961, (at plane1 city2): 0.961, (fuel-level plane1 fl4): 0.952,
      (fuel-level plane1 fl1): 0.952}
  (zoom plane1 city0 city2 fl4 fl6 fl2):
    success: 0.94
    effects: {(at plane1 city0): 0.999, (at plane1 city2): 0.999, (fuel-level plane1 fl4): 0.989,
      (fuel-level plane1 fl2): 0.989}
  (zoom plane1 city0 city2 fl4 fl6 fl3):
    success: 0.96
    effects: {(at plane1 city0): 0.977, (at plane1 city2): 0.977}
  (zoom plane1 city0 city2 fl4 fl6 fl4):
    success: 0.913
    effects: {(at plane1 city0): 0.996, (at plane1 city2): 0.996, (fuel-level plane1 fl4): 0.954}
  (zoom plane1 city0 city2 fl4 fl6 fl5):
    success: 0.965
    effects: {(at plane1 city0): 0.975, (at plane1 city2): 0.975, (fuel-level plane1 fl4): 0.993,
      (fuel-level plane1 fl5): 0.993}
  (zoom plane1 city0 city2 fl4 fl6 fl6):
    success: 0.95
    effects: {(at plane1 city0): 0.977, (at plane1 city2): 0.977, (fuel-level plane1 fl4): 0.974,
      (fuel-level plane1 fl6): 0.974}
  (zoom plane1 city0 city2 fl5 fl0 fl0):
    success: 0.952
    effects: {(at plane1 city0): 0.965, (at plane1 city2): 0.965, (fuel-level plane1 fl5): 0.996,
      (fuel-level plane1 fl0): 0.996}
  (zoom plane1 city0 city2 fl5 fl0 fl1):
    success: 0.909
    effects: {(at plane1 city0): 0.983, (at plane1 city2): 0.983, (fuel-level plane1 fl5): 0.959,
      (fuel-level plane1 fl1): 0.959}
  (zoom plane1 city0 city2 fl5 fl0 fl2):
    success: 0.927
    effects: {(at plane1 city0): 0.996, (at plane1 city2): 0.996, (fuel-level plane1 fl5): 0.964,
      (fuel-level plane1 fl2): 0.964}
  (zoom plane1 city0 city2 fl5 fl0 fl3):
    success: 0.924
    effects: {(at plane1 city0): 0.959, (at plane1 city2): 0.959, (fuel-level plane1 fl5): 0.991,
      (fuel-level plane1 fl3): 0.991}
  (zoom plane1 city0 city2 fl5 fl0 fl4):
    success: 0.919
    effects: {(at plane1 city0): 0.975, (at plane1 city2): 0.975, (fuel-level plane1 fl5): 0.962,
      (fuel-level plane1 fl4): 0.962}
  (zoom plane1 city0 city2 fl5 fl0 fl5):
    success: 0.965
    effects: {(fuel-level plane1 fl5): 0.955}
  (zoom plane1 city0 city2 fl5 fl0 fl6):
    success: 0.961
    effects: {(at plane1 city0): 0.988, (at plane1 city2): 0.988, (fuel-level plane1 fl5): 0.984,
      (fuel-level plane1 fl6): 0.984}
  (zoom plane1 city0 city2 fl5 fl1 fl0):
    success: 0.976
    effects: {(at plane1 city0): 0.95, (at plane1 city2): 0.95, (fuel-level plane1 fl5): 0.977,
      (fuel-level plane1 fl0): 0.977}
  (zoom plane1 city0 city2 fl5 fl1 fl1):
    success: 0.931
    effects: {(at plane1 city0): 0.976, (at plane1 city2): 0.976, (fuel-level plane1 fl5): 0.985,
      (fuel-level plane1 fl1): 0.985}
  (zoom plane1 city0 city2 fl5 fl1 fl2):
    success: 0.916
    effects: {(at plane1 city0): 0.96, (at plane1 city2): 0.96, (fuel-level plane1 fl5): 0.989,
      (fuel-level plane1 fl2): 0.989}
  (zoom plane1 city0 city2 fl5 fl1 fl3):
    success: 0.905
    effects: {(at plane1 city0): 0.997, (at plane1 city2): 0.997, (fuel-level plane1 fl5): 0.967,
      (fuel-level plane1 fl3): 0.967}
  (zoom plane1 city0 city2 fl5 fl1 fl4):
    success: 0.962
    effects: {(at plane1 city0): 0.958, (at plane1 city2): 0.958, (fuel-level plane1 fl5): 0.977,
      (fuel-level plane1 fl4): 0.977}
  (zoom plane1 city0 city2 fl5 fl1 fl5):
    success: 0.929
    effects: {(at plane1 city0): 0.997, (at plane1 city2): 0.997, (fuel-level plane1 fl5): 0.95}
  (zoom plane1 city0 city2 fl5 fl1 fl6):
    success: 0.909
    effects: {(at plane1 city0): 0.971, (at plane1 city2): 0.971, (fuel-level plane1 fl5): 0.966,
      (fuel-level plane1 fl6): 0.966}
  (zoom plane1 city0 city2 fl5 fl2 fl0):
    success: 0.975
    effects: {(at plane1 city0): 0.982, (at plane1 city2): 0.982, (fuel-level plane1 fl5): 0.99,
      (fuel-level plane1 fl0): 0.99}
  (zoom plane1 city0 city2 fl5 fl2 fl1):
    success: 0.954
    effects: {(at plane1 city0): 0.951, (at plane1 city2): 0.951, (fuel-level plane1 fl5): 0.956,
      (fuel-level plane1 fl1): 0.956}
  (zoom plane1 city0 city2 fl5 fl2 fl2):
    success: 0.976
    effects: {(at plane1 city0): 0.981, (at plane1 city2): 0.981, (fuel-level plane1 fl5): 0.981,
      (fuel-level plane1 fl2): 0.981}
  (zoom plane1 city0 city2 fl5 fl2 fl3):
    success: 0.907
    effects: {(at plane1 city0): 0.978, (at plane1 city2): 0.978, (fuel-level plane1 fl5): 0.984,
      (fuel-level plane1 fl3): 0.984}
  (zoom plane1 city0 city2 fl5 fl2 fl4):
    success: 0.915
    effects: {(at plane1 city0): 0.957, (at plane1 city2): 0.957, (fuel-level plane1 fl5): 0.977,
      (fuel-level plane1 fl4): 0.977}
  (zoom plane1 city0 city2 fl5 fl2 fl5):
    success: 0.956
    effects: {(at plane1 city0): 0.98, (at plane1 city2): 0.98, (fuel-level plane1 fl5): 0.961}
  (zoom plane1 city0 city2 fl5 fl2 fl6):
    success: 0.95
    effects: {(at plane1 city0): 0.987, (at plane1 city2): 0.987, (fuel-level plane1 fl5): 0.955,
      (fuel-level plane1 fl6): 0.955}
  (zoom plane1 city0 city2 fl5 fl3 fl0):
    success: 0.941
    effects: {(at plane1 city0): 0.973, (at plane1 city2): 0.973, (fuel-level plane1 fl5): 0.972,
      (fuel-level plane1 fl0): 0.972}
  (zoom plane1 city0 city2 fl5 fl3 fl1):
    success: 0.955
    effects: {(at plane1 city0): 0.972, (at plane1 city2): 0.972, (fuel-level plane1 fl5): 0.986,
      (fuel-level plane1 fl1): 0.986}
  (zoom plane1 city0 city2 fl5 fl3 fl2):
    success: 0.924
    effects: {(at plane1 city0): 0.991, (at plane1 city2): 0.991, (fuel-level plane1 fl5): 0.984,
      (fuel-level plane1 fl2): 0.984}
  (zoom plane1 city0 city2 fl5 fl3 fl3):
    success: 0.968
    effects: {(at plane1 city0): 0.963, (at plane1 city2): 0.963, (fuel-level plane1 fl5): 0.977,
      (fuel-level plane1 fl3): 0.977}
  (zoom plane1 city0 city2 fl5 fl3 fl4):
    success: 0.951
    effects: {(at plane1 city0): 0.958, (at plane1 city2): 0.958, (fuel-level plane1 fl5): 0.987,
      (fuel-level plane1 fl4): 0.987}
  (zoom plane1 city0 city2 fl5 fl3 fl5):
    success: 0.984
    effects: {(at plane1 city0): 0.989, (at plane1 city2): 0.989, (fuel-level plane1 fl5): 0.962}
  (zoom plane1 city0 city2 fl5 fl3 fl6):
    success: 0.926
    effects: {(at plane1 city0): 0.991, (at plane1 city2): 0.991, (fuel-level plane1 fl5): 0.964,
      (fuel-level plane1 fl6): 0.964}
  (zoom plane1 city0 city2 fl5 fl4 fl0):
    success: 0.987
    effects: {(at plane1 city0): 0.988, (at plane1 city2): 0.988, (fuel-level plane1 fl5): 0.983,
      (fuel-level plane1 fl0): 0.983}
  (zoom plane1 city0 city2 fl5 fl4 fl1):
    success: 0.939
    effects: {(at plane1 city0): 0.994, (at plane1 city2): 0.994, (fuel-level plane1 fl5): 0.955,
      (fuel-level plane1 fl1): 0.955}
  (zoom plane1 city0 city2 fl5 fl4 fl2):
    success: 0.902
    effects: {(at plane1 city0): 0.962, (at plane1 city2): 0.962, (fuel-level plane1 fl5): 0.97,
      (fuel-level plane1 fl2): 0.97}
  (zoom plane1 city0 city2 fl5 fl4 fl3):
    success: 0.954
    effects: {(at plane1 city0): 0.972, (at plane1 city2): 0.972, (fuel-level plane1 fl5): 0.977,
      (fuel-level plane1 fl3): 0.977}
  (zoom plane1 city0 city2 fl5 fl4 fl4):
    success: 0.962
    effects: {(at plane1 city0): 0.994, (at plane1 city2): 0.994, (fuel-level plane1 fl5): 0.989,
      (fuel-level plane1 fl4): 0.989}
  (zoom plane1 city0 city2 fl5 fl4 fl5):
    success: 0.905
    effects: {(at plane1 city0): 0.976, (at plane1 city2): 0.976, (fuel-level plane1 fl5): 0.976}
  (zoom plane1 city0 city2 fl5 fl4 fl6):
    success: 0.929
    effects: {(at plane1 city0): 0.99, (at plane1 city2): 0.99, (fuel-level plane1 fl5): 0.987,
      (fuel-level plane1 fl6): 0.987}
  (zoom plane1 city0 city2 fl5 fl5 fl0):
    success: 0.985
    effects: {(at plane1 city0): 0.963, (at plane1 city2): 0.963, (fuel-level plane1 fl5): 0.989,
      (fuel-level plane1 fl0): 0.989}
  (zoom plane1 city0 city2 fl5 fl5 fl1):
    success: 0.915
    effects: {(at plane1 city0): 0.987, (at plane1 city2): 0.987, (fuel-level plane1 fl5): 0.974,
      (fuel-level plane1 fl1): 0.974}
  (zoom plane1 city0 city2 fl5 fl5 fl2):
    success: 0.981
    effects: {(at plane1 city0): 0.972, (at plane1 city2): 0.972, (fuel-level plane1 fl5): 0.978,
      (fuel-level plane1 fl2): 0.978}
  (zoom plane1 city0 city2 fl5 fl5 fl3):
    success: 0.908
    effects: {(at plane1 city0): 0.964, (at plane1 city2): 0.964, (fuel-level plane1 fl5): 0.953,
      (fuel-level plane1 fl3): 0.953}
  (zoom plane1 city0 city2 fl5 fl5 fl4):
    success: 0.933
    effects: {(at plane1 city0): 0.992, (at plane1 city2): 0.992, (fuel-level plane1 fl5): 0.979,
      (fuel-level plane1 fl4): 0.979}
  (zoom plane1 city0 city2 fl5 fl5 fl5):
    success: 0.91
    effects: {(at plane1 city0): 0.975, (at plane1 city2): 0.975, (fuel-level plane1 fl5): 0.975}
  (zoom plane1 city0 city2 fl5 fl5 fl6):
    success: 0.927
    effects: {(at plane1 city0): 0.968, (at plane1 city2): 0.968, (fuel-level plane1 fl5): 0.951,
      (fuel-level plane1 fl6): 0.951}
  (zoom plane1 city0 city2 fl5 fl6 fl0):
    success: 0.958
    effects: {(at plane1 city0): 0.961, (at plane1 city2): 0.961, (fuel-level plane1 fl5): 0.997,
      (fuel-level plane1 fl0): 0.997}
  (zoom plane1 city0 city2 fl5 fl6 fl1):
    success: 0.915
    effects: {(at plane1 city0): 0.956, (at plane1 city2): 0.956, (fuel-level plane1 fl5): 0.986,
      (fuel-level plane1 fl1): 0.986}
  (zoom plane1 city0 city2 fl5 fl6 fl2):
    success: 0.978
    effects: {(at plane1 city0): 0.981, (at plane1 city2): 0.981, (fuel-level plane1 fl5): 0.981,
      (fuel-level plane1 fl2): 0.981}
  (zoom plane1 city0 city2 fl5 fl6 fl3):
    success: 0.931
    effects: {(at plane1 city0): 0.959, (at plane1 city2): 0.959, (fuel-level plane1 fl5): 0.968,
      (fuel-level plane1 fl3): 0.968}
  (zoom plane1 city0 city2 fl5 fl6 fl4):
    success: 0.96
    effects: {(at plane1 city0): 0.986, (at plane1 city2): 0.986, (fuel-level plane1 fl5): 0.968,
      (fuel-level plane1 fl4): 0.968}
  (zoom plane1 city0 city2 fl5 fl6 fl5):
    success: 0.978
    effects: {(at plane1 city0): 0.998, (at plane1 city2): 0.998, (fuel-level plane1 fl5): 0.991}
  (zoom plane1 city0 city2 fl5 fl6 fl6):
    success: 0.968
    effects: {(at plane1 city0): 0.968, (at plane1 city2): 0.968, (fuel-level plane1 fl5): 0.951,
      (fuel-level plane1 fl6): 0.951}
  (zoom plane1 city0 city2 fl6 fl0 fl0):
    success: 0.984
    effects: {(at plane1 city0): 0.986, (at plane1 city2): 0.986, (fuel-level plane1 fl6): 0.99,
      (fuel-level plane1 fl0): 0.99}
  (zoom plane1 city0 city2 fl6 fl0 fl1):
    success: 0.984
    effects: {(at plane1 city0): 0.989, (at plane1 city2): 0.989, (fuel-level plane1 fl6): 0.997,
      (fuel-level plane1 fl1): 0.997}
  (zoom plane1 city0 city2 fl6 fl0 fl2):
    success: 0.977
    effects: {(at plane1 city0): 0.958, (at plane1 city2): 0.958, (fuel-level plane1 fl6): 0.993,
      (fuel-level plane1 fl2): 0.993}
  (zoom plane1 city0 city2 fl6 fl0 fl3):
    success: 0.963
    effects: {(fuel-level plane1 fl6): 0.994, (fuel-level plane1 fl3): 0.994}
  (zoom plane1 city0 city2 fl6 fl0 fl4):
    success: 0.9
    effects: {(at plane1 city0): 0.956, (at plane1 city2): 0.956, (fuel-level plane1 fl6): 0.997,
      (fuel-level plane1 fl4): 0.997}
  (zoom plane1 city0 city2 fl6 fl0 fl5):
    success: 0.968
    effects: {(at plane1 city0): 0.952, (at plane1 city2): 0.952, (fuel-level plane1 fl6): 0.955,
      (fuel-level plane1 fl5): 0.955}
  (zoom plane1 city0 city2 fl6 fl0 fl6):
    success: 0.931
    effects: {(at plane1 city0): 0.978, (at plane1 city2): 0.978, (fuel-level plane1 fl6): 0.953}
  (zoom plane1 city0 city2 fl6 fl1 fl0):
    success: 0.908
    effects: {(at plane1 city0): 0.955, (at plane1 city2): 0.955, (fuel-level plane1 fl6): 0.978,
      (fuel-level plane1 fl0): 0.978}
  (zoom plane1 city0 city2 fl6 fl1 fl1):
    success: 0.915
    effects: {(at plane1 city0): 0.984, (at plane1 city2): 0.984, (fuel-level plane1 fl6): 0.977,
      (fuel-level plane1 fl1): 0.977}
  (zoom plane1 city0 city2 fl6 fl1 fl2):
    success: 0.985
    effects: {(at plane1 city0): 0.95, (at plane1 city2): 0.95, (fuel-level plane1 fl6): 0.972,
      (fuel-level plane1 fl2): 0.972}
  (zoom plane1 city0 city2 fl6 fl1 fl3):
    success: 0.921
    effects: {(at plane1 city0): 0.99, (at plane1 city2): 0.99, (fuel-level plane1 fl6): 0.977,
      (fuel-level plane1 fl3): 0.977}
  (zoom plane1 city0 city2 fl6 fl1 fl4):
    success: 0.923
    effects: {(at plane1 city0): 0.978, (at plane1 city2): 0.978, (fuel-level plane1 fl6): 0.996,
      (fuel-level plane1 fl4): 0.996}
  (zoom plane1 city0 city2 fl6 fl1 fl5):
    success: 0.962
    effects: {(at plane1 city0): 0.97, (at plane1 city2): 0.97, (fuel-level plane1 fl6): 0.966,
      (fuel-level plane1 fl5): 0.966}
  (zoom plane1 city0 city2 fl6 fl1 fl6):
    success: 0.972
    effects: {(at plane1 city0): 0.96, (at plane1 city2): 0.96, (fuel-level plane1 fl6): 0.969}
  (zoom plane1 city0 city2 fl6 fl2 fl0):
    success: 0.962
    effects: {(at plane1 city0): 0.953, (at plane1 city2): 0.953, (fuel-level plane1 fl6): 0.963,
      (fuel-level plane1 fl0): 0.963}
  (zoom plane1 city0 city2 fl6 fl2 fl1):
    success: 0.969
    effects: {(at plane1 city0): 0.994, (at plane1 city2): 0.994, (fuel-level plane1 fl6): 0.99,
      (fuel-level plane1 fl1): 0.99}
  (zoom plane1 city0 city2 fl6 fl2 fl2):
    success: 0.974
    effects: {(at plane1 city0): 0.969, (at plane1 city2): 0.969, (fuel-level plane1 fl6): 0.988,
      (fuel-level plane1 fl2): 0.988}
  (zoom plane1 city0 city2 fl6 fl2 fl3):
    success: 0.94
    effects: {(at plane1 city0): 0.951, (at plane1 city2): 0.951, (fuel-level plane1 fl6): 0.989,
      (fuel-level plane1 fl3): 0.989}
  (zoom plane1 city0 city2 fl6 fl2 fl4):
    success: 0.96
    effects: {(at plane1 city0): 0.951, (at plane1 city2): 0.951, (fuel-level plane1 fl6): 0.966,
      (fuel-level plane1 fl4): 0.966}
  (zoom plane1 city0 city2 fl6 fl2 fl5):
    success: 0.917
    effects: {(at plane1 city0): 0.958, (at plane1 city2): 0.958, (fuel-level plane1 fl6): 0.958,
      (fuel-level plane1 fl5): 0.958}
  (zoom plane1 city0 city2 fl6 fl2 fl6):
    success: 0.91
    effects: {(at plane1 city0): 0.962, (at plane1 city2): 0.962, (fuel-level plane1 fl6): 0.985}
  (zoom plane1 city0 city2 fl6 fl3 fl0):
    success: 0.963
    effects: {(at plane1 city0): 0.973, (at plane1 city2): 0.973, (fuel-level plane1 fl6): 0.972,
      (fuel-level plane1 fl0): 0.972}
  (zoom plane1 city0 city2 fl6 fl3 fl1):
    success: 0.911
    effects: {(at plane1 city0): 0.97, (at plane1 city2): 0.97, (fuel-level plane1 fl6): 0.983,
      (fuel-level plane1 fl1): 0.983}
  (zoom plane1 city0 city2 fl6 fl3 fl2):
    success: 0.977
    effects: {(at plane1 city0): 0.954, (at plane1 city2): 0.954, (fuel-level plane1 fl6): 0.953,
      (fuel-level plane1 fl2): 0.953}
  (zoom plane1 city0 city2 fl6 fl3 fl3):
    success: 0.905
    effects: {(at plane1 city0): 0.983, (at plane1 city2): 0.983, (fuel-level plane1 fl6): 0.961,
      (fuel-level plane1 fl3): 0.961}
  (zoom plane1 city0 city2 fl6 fl3 fl4):
    success: 0.978
    effects: {(at plane1 city0): 0.97, (at plane1 city2): 0.97, (fuel-level plane1 fl6): 0.963,
      (fuel-level plane1 fl4): 0.963}
  (zoom plane1 city0 city2 fl6 fl3 fl5):
    success: 0.938
    effects: {(at plane1 city0): 0.963, (at plane1 city2): 0.963, (fuel-level plane1 fl6): 0.977,
      (fuel-level plane1 fl5): 0.977}
  (zoom plane1 city0 city2 fl6 fl3 fl6):
    success: 0.906
    effects: {(at plane1 city0): 0.993, (at plane1 city2): 0.993, (fuel-level plane1 fl6): 0.953}
  (zoom plane1 city0 city2 fl6 fl4 fl0):
    success: 0.923
    effects: {(at plane1 city0): 0.975, (at plane1 city2): 0.975, (fuel-level plane1 fl6): 0.978,
      (fuel-level plane1 fl0): 0.978}
  (zoom plane1 city0 city2 fl6 fl4 fl1):
    success: 0.984
    effects: {(at plane1 city0): 0.968, (at plane1 city2): 0.968, (fuel-level plane1 fl6): 0.965,
      (fuel-level plane1 fl1): 0.965}
  (zoom plane1 city0 city2 fl6 fl4 fl2):
    success: 0.987
    effects: {(at plane1 city0): 0.985, (at plane1 city2): 0.985, (fuel-level plane1 fl6): 0.992,
      (fuel-level plane1 fl2): 0.992}
  (zoom plane1 city0 city2 fl6 fl4 fl3):
    success: 0.961
    effects: {(at plane1 city0): 0.984, (at plane1 city2): 0.984, (fuel-level plane1 fl6): 0.974,
      (fuel-level plane1 fl3): 0.974}
  (zoom plane1 city0 city2 fl6 fl4 fl4):
    success: 0.975
    effects: {(at plane1 city0): 0.956, (at plane1 city2): 0.956, (fuel-level plane1 fl6): 0.993,
      (fuel-level plane1 fl4): 0.993}
  (zoom plane1 city0 city2 fl6 fl4 fl5):
    success: 0.964
    effects: {(at plane1 city0): 0.983, (at plane1 city2): 0.983, (fuel-level plane1 fl6): 0.961,
      (fuel-level plane1 fl5): 0.961}
  (zoom plane1 city0 city2 fl6 fl4 fl6):
    success: 0.958
    effects: {(at plane1 city0): 0.967, (at plane1 city2): 0.967, (fuel-level plane1 fl6): 0.976}
  (zoom plane1 city0 city2 fl6 fl5 fl0):
    success: 0.936
    effects: {(at plane1 city0): 0.994, (at plane1 city2): 0.994, (fuel-level plane1 fl6): 0.964,
      (fuel-level plane1 fl0): 0.964}
  (zoom plane1 city0 city2 fl6 fl5 fl1):
    success: 0.924
    effects: {(at plane1 city0): 0.97, (at plane1 city2): 0.97, (fuel-level plane1 fl6): 0.974,
      (fuel-level plane1 fl1): 0.974}
  (zoom plane1 city0 city2 fl6 fl5 fl2):
    success: 0.964
    effects: {(at plane1 city0): 0.978, (at plane1 city2): 0.978, (fuel-level plane1 fl6): 0.982,
      (fuel-level plane1 fl2): 0.982}
  (zoom plane1 city0 city2 fl6 fl5 fl3):
    success: 0.98
    effects: {(at plane1 city0): 0.989, (at plane1 city2): 0.989, (fuel-level plane1 fl6): 0.995,
      (fuel-level plane1 fl3): 0.995}
  (zoom plane1 city0 city2 fl6 fl5 fl4):
    success: 0.964
    effects: {(at plane1 city0): 0.952, (at plane1 city2): 0.952, (fuel-level plane1 fl6): 0.999,
      (fuel-level plane1 fl4): 0.999}
  (zoom plane1 city0 city2 fl6 fl5 fl5):
    success: 0.934
    effects: {(at plane1 city0): 0.968, (at plane1 city2): 0.968, (fuel-level plane1 fl6): 0.997,
      (fuel-level plane1 fl5): 0.997}
  (zoom plane1 city0 city2 fl6 fl5 fl6):
    success: 0.972
    effects: {(at plane1 city0): 0.974, (at plane1 city2): 0.974, (fuel-level plane1 fl6): 0.956}
  (zoom plane1 city0 city2 fl6 fl6 fl0):
    success: 0.955
    effects: {(at plane1 city0): 0.989, (at plane1 city2): 0.989, (fuel-level plane1 fl6): 0.981,
      (fuel-level plane1 fl0): 0.981}
  (zoom plane1 city0 city2 fl6 fl6 fl1):
    success: 0.952
    effects: {(at plane1 city0): 0.958, (at plane1 city2): 0.958, (fuel-level plane1 fl6): 0.995,
      (fuel-level plane1 fl1): 0.995}
  (zoom plane1 city0 city2 fl6 fl6 fl2):
    success: 0.974
    effects: {(at plane1 city0): 0.965, (at plane1 city2): 0.965, (fuel-level plane1 fl6): 0.985,
      (fuel-level plane1 fl2): 0.985}
  (zoom plane1 city0 city2 fl6 fl6 fl3):
    success: 0.974
    effects: {(at plane1 city0): 0.955, (at plane1 city2): 0.955, (fuel-level plane1 fl6): 0.97,
      (fuel-level plane1 fl3): 0.97}
  (zoom plane1 city0 city2 fl6 fl6 fl4):
    success: 0.962
    effects: {(at plane1 city0): 0.956, (at plane1 city2): 0.956, (fuel-level plane1 fl6): 0.96,
      (fuel-level plane1 fl4): 0.96}
  (zoom plane1 city0 city2 fl6 fl6 fl5):
    success: 0.935
    effects: {(at plane1 city0): 0.99, (at plane1 city2): 0.99, (fuel-level plane1 fl6): 0.994,
      (fuel-level plane1 fl5): 0.994}
  (zoom plane1 city0 city2 fl6 fl6 fl6):
    success: 0.97
    effects: {(at plane1 city0): 0.999, (at plane1 city2): 0.999, (fuel-level plane1 fl6): 0.995}
  (zoom plane1 city1 city0 fl0 fl0 fl0):
    success: 0.926
    effects: {(at plane1 city1): 0.965, (at plane1 city0): 0.965, (fuel-level plane1 fl0): 0.99}
  (zoom plane1 city1 city0 fl0 fl0 fl1):
    success: 0.982
    effects: {(at plane1 city1): 0.977, (at plane1 city0): 0.977, (fuel-level plane1 fl0): 0.969,
      (fuel-level plane1 fl1): 0.969}
  (zoom plane1 city1 city0 fl0 fl0 fl2):
    success: 0.989
    effects: {(at plane1 city1): 0.971, (at plane1 city0): 0.971, (fuel-level plane1 fl0): 0.964,
      (fuel-level plane1 fl2): 0.964}
  (zoom plane1 city1 city0 fl0 fl0 fl3):
    success: 0.97
    effects: {(at plane1 city1): 0.962, (at plane1 city0): 0.962, (fuel-level plane1 fl0): 0.952,
      (fuel-level plane1 fl3): 0.952}
  (zoom plane1 city1 city0 fl0 fl0 fl4):
    success: 0.929
    effects: {(at plane1 city1): 0.961, (at plane1 city0): 0.961, (fuel-level plane1 fl0): 0.986,
      (fuel-level plane1 fl4): 0.986}
  (zoom plane1 city1 city0 fl0 fl0 fl5):
    success: 0.987
    effects: {(at plane1 city1): 0.982, (at plane1 city0): 0.982, (fuel-level plane1 fl0): 0.972,
      (fuel-level plane1 fl5): 0.972}
  (zoom plane1 city1 city0 fl0 fl0 fl6):
    success: 0.937
    effects: {(at plane1 city1): 0.967, (at plane1 city0): 0.967, (fuel-level plane1 fl0): 0.95,
      (fuel-level plane1 fl6): 0.95}
  (zoom plane1 city1 city0 fl0 fl1 fl0):
    success: 0.902
    effects: {(at plane1 city1): 0.997, (at plane1 city0): 0.997, (fuel-level plane1 fl0): 0.989}
  (zoom plane1 city1 city0 fl0 fl1 fl1):
    success: 0.914
    effects: {(at plane1 city1): 0.993, (at plane1 city0): 0.993, (fuel-level plane1 fl0): 0.958,
      (fuel-level plane1 fl1): 0.958}
  (zoom plane1 city1 city0 fl0 fl1 fl2):
    success: 0.953
    effects: {(at plane1 city1): 0.959, (at plane1 city0): 0.959, (fuel-level plane1 fl0): 0.967,
      (fuel-level plane1 fl2): 0.967}
  (zoom plane1 city1 city0 fl0 fl1 fl3):
    success: 0.92
    effects: {(at plane1 city1): 0.965, (at plane1 city0): 0.965, (fuel-level plane1 fl0): 0.957,
      (fuel-level plane1 fl3): 0.957}
  (zoom plane1 city1 city0 fl0 fl1 fl4):
    success: 0.919
    effects: {(at plane1 city1): 0.95, (at plane1 city0): 0.95, (fuel-level plane1 fl0): 0.951,
      (fuel-level plane1 fl4): 0.951}
  (zoom plane1 city1 city0 fl0 fl1 fl5):
    success: 0.94
    effects: {(at plane1 city1): 0.981, (at plane1 city0): 0.981, (fuel-level plane1 fl0): 0.987,
      (fuel-level plane1 fl5): 0.987}
  (zoom plane1 city1 city0 fl0 fl1 fl6):
    success: 0.926
    effects: {(at plane1 city1): 0.998, (at plane1 city0): 0.998, (fuel-level plane1 fl0): 0.98,
      (fuel-level plane1 fl6): 0.98}
  (zoom plane1 city1 city0 fl0 fl2 fl0):
    success: 0.913
    effects: {(at plane1 city1): 0.986, (at plane1 city0): 0.986, (fuel-level plane1 fl0): 0.983}
  (zoom plane1 city1 city0 fl0 fl2 fl1):
    success: 0.936
    effects: {(at plane1 city1): 0.993, (at plane1 city0): 0.993, (fuel-level plane1 fl0): 0.998,
      (fuel-level plane1 fl1): 0.998}
  (zoom plane1 city1 city0 fl0 fl2 fl2):
    success: 0.976
    effects: {(at plane1 city1): 0.988, (at plane1 city0): 0.988, (fuel-level plane1 fl0): 0.972,
      (fuel-level plane1 fl2): 0.972}
  (zoom plane1 city1 city0 fl0 fl2 fl3):
    success: 0.926
    effects: {(at plane1 city1): 0.966, (at plane1 city0): 0.966, (fuel-level plane1 fl0): 0.998,
      (fuel-level plane1 fl3): 0.998}
  (zoom plane1 city1 city0 fl0 fl2 fl4):
    success: 0.971
    effects: {(at plane1 city1): 0.96, (at plane1 city0): 0.96, (fuel-level plane1 fl0): 0.987,
      (fuel-level plane1 fl4): 0.987}
  (zoom plane1 city1 city0 fl0 fl2 fl5):
    success: 0.983
    effects: {(at plane1 city1): 0.995, (at plane1 city0): 0.995, (fuel-level plane1 fl0): 0.951,
      (fuel-level plane1 fl5): 0.951}
  (zoom plane1 city1 city0 fl0 fl2 fl6):
    success: 0.918
    effects: {(at plane1 city1): 0.954, (at plane1 city0): 0.954}
  (zoom plane1 city1 city0 fl0 fl3 fl0):
    success: 0.934
    effects: {(at plane1 city1): 0.986, (at plane1 city0): 0.986, (fuel-level plane1 fl0): 0.989}
  (zoom plane1 city1 city0 fl0 fl3 fl1):
    success: 0.904
    effects: {(at plane1 city1): 0.959, (at plane1 city0): 0.959, (fuel-level plane1 fl0): 0.977,
      (fuel-level plane1 fl1): 0.977}
  (zoom plane1 city1 city0 fl0 fl3 fl2):
    success: 0.904
    effects: {(at plane1 city1): 0.969, (at plane1 city0): 0.969, (fuel-level plane1 fl0): 0.963,
      (fuel-level plane1 fl2): 0.963}
  (zoom plane1 city1 city0 fl0 fl3 fl3):
    success: 0.982
    effects: {(at plane1 city1): 0.969, (at plane1 city0): 0.969, (fuel-level plane1 fl0): 0.968,
      (fuel-level plane1 fl3): 0.968}
  (zoom plane1 city1 city0 fl0 fl3 fl4):
    success: 0.962
    effects: {(at plane1 city1): 0.995, (at plane1 city0): 0.995, (fuel-level plane1 fl0): 0.987,
      (fuel-level plane1 fl4): 0.987}
  (zoom plane1 city1 city0 fl0 fl3 fl5):
    success: 0.986
    effects: {(at plane1 city1): 0.995, (at plane1 city0): 0.995, (fuel-level plane1 fl0): 0.962,
      (fuel-level plane1 fl5): 0.962}
  (zoom plane1 city1 city0 fl0 fl3 fl6):
    success: 0.908
    effects: {(at plane1 city1): 0.971, (at plane1 city0): 0.971, (fuel-level plane1 fl0): 0.996,
      (fuel-level plane1 fl6): 0.996}
  (zoom plane1 city1 city0 fl0 fl4 fl0):
    success: 0.981
    effects: {(at plane1 city1): 0.957, (at plane1 city0): 0.957, (fuel-level plane1 fl0): 0.964}
  (zoom plane1 city1 city0 fl0 fl4 fl1):
    success: 0.981
    effects: {(at plane1 city1): 0.999, (at plane1 city0): 0.999, (fuel-level plane1 fl0): 0.959,
      (fuel-level plane1 fl1): 0.959}
  (zoom plane1 city1 city0 fl0 fl4 fl2):
    success: 0.911
    effects: {(at plane1 city1): 0.964, (at plane1 city0): 0.964, (fuel-level plane1 fl0): 0.995,
      (fuel-level plane1 fl2): 0.995}
  (zoom plane1 city1 city0 fl0 fl4 fl3):
    success: 0.977
    effects: {(at plane1 city1): 0.976, (at plane1 city0): 0.976, (fuel-level plane1 fl0): 0.963,
      (fuel-level plane1 fl3): 0.963}
  (zoom plane1 city1 city0 fl0 fl4 fl4):
    success: 0.924
    effects: {(at plane1 city1): 0.968, (at plane1 city0): 0.968, (fuel-level plane1 fl0): 0.97,
      (fuel-level plane1 fl4): 0.97}
  (zoom plane1 city1 city0 fl0 fl4 fl5):
    success: 0.945
    effects: {(at plane1 city1): 0.978, (at plane1 city0): 0.978, (fuel-level plane1 fl0): 0.971,
      (fuel-level plane1 fl5): 0.971}
  (zoom plane1 city1 city0 fl0 fl4 fl6):
    success: 0.933
    effects: {(at plane1 city1): 0.994, (at plane1 city0): 0.994, (fuel-level plane1 fl0): 0.965,
      (fuel-level plane1 fl6): 0.965}
  (zoom plane1 city1 city0 fl0 fl5 fl0):
    success: 0.921
    effects: {(at plane1 city1): 0.969, (at plane1 city0): 0.969, (fuel-level plane1 fl0): 0.999}
  (zoom plane1 city1 city0 fl0 fl5 fl1):
    success: 0.927
    effects: {(at plane1 city1): 0.973, (at plane1 city0): 0.973, (fuel-level plane1 fl0): 0.97,
      (fuel-level plane1 fl1): 0.97}
  (zoom plane1 city1 city0 fl0 fl5 fl2):
    success: 0.958
    effects: {(at plane1 city1): 0.997, (at plane1 city0): 0.997, (fuel-level plane1 fl0): 0.965,
      (fuel-level plane1 fl2): 0.965}
  (zoom plane1 city1 city0 fl0 fl5 fl3):
    success: 0.916
    effects: {(at plane1 city1): 0.981, (at plane1 city0): 0.981, (fuel-level plane1 fl0): 0.994,
      (fuel-level plane1 fl3): 0.994}
  (zoom plane1 city1 city0 fl0 fl5 fl4):
    success: 0.904
    effects: {(at plane1 city1): 0.989, (at plane1 city0): 0.989, (fuel-level plane1 fl0): 0.963,
      (fuel-level plane1 fl4): 0.963}
  (zoom plane1 city1 city0 fl0 fl5 fl5):
    success: 0.913
    effects: {(at plane1 city1): 0.953, (at plane1 city0): 0.953, (fuel-level plane1 fl0): 0.975,
      (fuel-level plane1 fl5): 0.975}
  (zoom plane1 city1 city0 fl0 fl5 fl6):
    success: 0.97
    effects: {(at plane1 city1): 0.962, (at plane1 city0): 0.962, (fuel-level plane1 fl0): 0.983,
      (fuel-level plane1 fl6): 0.983}
  (zoom plane1 city1 city0 fl0 fl6 fl0):
    success: 0.908
    effects: {(at plane1 city1): 0.982, (at plane1 city0): 0.982, (fuel-level plane1 fl0): 0.971}
  (zoom plane1 city1 city0 fl0 fl6 fl1):
    success: 0.924
    effects: {(at plane1 city1): 0.959, (at plane1 city0): 0.959, (fuel-level plane1 fl0): 0.961,
      (fuel-level plane1 fl1): 0.961}
  (zoom plane1 city1 city0 fl0 fl6 fl2):
    success: 0.922
    effects: {(at plane1 city1): 0.979, (at plane1 city0): 0.979, (fuel-level plane1 fl0): 0.987,
      (fuel-level plane1 fl2): 0.987}
  (zoom plane1 city1 city0 fl0 fl6 fl3):
    success: 0.947
    effects: {(at plane1 city1): 0.973, (at plane1 city0): 0.973, (fuel-level plane1 fl0): 0.966,
      (fuel-level plane1 fl3): 0.966}
  (zoom plane1 city1 city0 fl0 fl6 fl4):
    success: 0.931
    effects: {(at plane1 city1): 0.995, (at plane1 city0): 0.995, (fuel-level plane1 fl0): 0.993,
      (fuel-level plane1 fl4): 0.993}
  (zoom plane1 city1 city0 fl0 fl6 fl5):
    success: 0.914
    effects: {(at plane1 city1): 0.997, (at plane1 city0): 0.997, (fuel-level plane1 fl0): 0.955,
      (fuel-level plane1 fl5): 0.955}
  (zoom plane1 city1 city0 fl0 fl6 fl6):
    success: 0.975
    effects: {(at plane1 city1): 0.961, (at plane1 city0): 0.961, (fuel-level plane1 fl0): 0.953,
      (fuel-level plane1 fl6): 0.953}
  (zoom plane1 city1 city0 fl1 fl0 fl0):
    success: 0.959
    effects: {(at plane1 city1): 0.982, (at plane1 city0): 0.982, (fuel-level plane1 fl1): 0.962,
      (fuel-level plane1 fl0): 0.962}
  (zoom plane1 city1 city0 fl1 fl0 fl1):
    success: 0.966
    effects: {(at plane1 city1): 0.993, (at plane1 city0): 0.993, (fuel-level plane1 fl1): 0.992}
  (zoom plane1 city1 city0 fl1 fl0 fl2):
    success: 0.981
    effects: {(at plane1 city1): 0.999, (at plane1 city0): 0.999, (fuel-level plane1 fl1): 0.997,
      (fuel-level plane1 fl2): 0.997}
  (zoom plane1 city1 city0 fl1 fl0 fl3):
    success: 0.957
    effects: {(at plane1 city1): 0.985, (at plane1 city0): 0.985, (fuel-level plane1 fl1): 0.972,
      (fuel-level plane1 fl3): 0.972}
  (zoom plane1 city1 city0 fl1 fl0 fl4):
    success: 0.981
    effects: {(at plane1 city1): 0.989, (at plane1 city0): 0.989, (fuel-level plane1 fl1): 0.971,
      (fuel-level plane1 fl4): 0.971}
  (zoom plane1 city1 city0 fl1 fl0 fl5):
    success: 0.927
    effects: {(at plane1 city1): 0.978, (at plane1 city0): 0.978, (fuel-level plane1 fl1): 0.985,
      (fuel-level plane1 fl5): 0.985}
  (zoom plane1 city1 city0 fl1 fl0 fl6):
    success: 0.968
    effects: {(at plane1 city1): 0.954, (at plane1 city0): 0.954, (fuel-level plane1 fl1): 0.989,
      (fuel-level plane1 fl6): 0.989}
  (zoom plane1 city1 city0 fl1 fl1 fl0):
    success: 0.941
    effects: {(at plane1 city1): 0.972, (at plane1 city0): 0.972, (fuel-level plane1 fl1): 0.975,
      (fuel-level plane1 fl0): 0.975}
  (zoom plane1 city1 city0 fl1 fl1 fl1):
    success: 0.921
    effects: {(at plane1 city1): 0.998, (at plane1 city0): 0.998, (fuel-level plane1 fl1): 0.955}
  (zoom plane1 city1 city0 fl1 fl1 fl2):
    success: 0.928
    effects: {(at plane1 city1): 0.969, (at plane1 city0): 0.969, (fuel-level plane1 fl1): 0.961,
      (fuel-level plane1 fl2): 0.961}
  (zoom plane1 city1 city0 fl1 fl1 fl3):
    success: 0.912
    effects: {(at plane1 city1): 0.983, (at plane1 city0): 0.983, (fuel-level plane1 fl1): 0.965,
      (fuel-level plane1 fl3): 0.965}
  (zoom plane1 city1 city0 fl1 fl1 fl4):
    success: 0.964
    effects: {(at plane1 city1): 0.95, (at plane1 city0): 0.95, (fuel-level plane1 fl1): 0.999,
      (fuel-level plane1 fl4): 0.999}
  (zoom plane1 city1 city0 fl1 fl1 fl5):
    success: 0.908
    effects: {(at plane1 city1): 0.961, (at plane1 city0): 0.961, (fuel-level plane1 fl1): 0.995,
      (fuel-level plane1 fl5): 0.995}
  (zoom plane1 city1 city0 fl1 fl1 fl6):
    success: 0.902
    effects: {(at plane1 city1): 0.97, (at plane1 city0): 0.97, (fuel-level plane1 fl1): 0.953,
      (fuel-level plane1 fl6): 0.953}
  (zoom plane1 city1 city0 fl1 fl2 fl0):
    success: 0.988
    effects: {(at plane1 city1): 0.975, (at plane1 city0): 0.975, (fuel-level plane1 fl1): 0.997,
      (fuel-level plane1 fl0): 0.997}
  (zoom plane1 city1 city0 fl1 fl2 fl1):
    success: 0.962
    effects: {(at plane1 city1): 0.967, (at plane1 city0): 0.967, (fuel-level plane1 fl1): 0.99}
  (zoom plane1 city1 city0 fl1 fl2 fl2):
    success: 0.917
    effects: {(at plane1 city1): 0.993, (at plane1 city0): 0.993, (fuel-level plane1 fl1): 0.986,
      (fuel-level plane1 fl2): 0.986}
  (zoom plane1 city1 city0 fl1 fl2 fl3):
    success: 0.924
    effects: {(fuel-level plane1 fl1): 0.992, (fuel-level plane1 fl3): 0.992}
  (zoom plane1 city1 city0 fl1 fl2 fl4):
    success: 0.955
    effects: {(at plane1 city1): 0.985, (at plane1 city0): 0.985, (fuel-level plane1 fl1): 0.963,
      (fuel-level plane1 fl4): 0.963}
  (zoom plane1 city1 city0 fl1 fl2 fl5):
    success: 0.927
    effects: {(at plane1 city1): 0.997, (at plane1 city0): 0.997, (fuel-level plane1 fl1): 0.957,
      (fuel-level plane1 fl5): 0.957}
  (zoom plane1 city1 city0 fl1 fl2 fl6):
    success: 0.97
    effects: {(at plane1 city1): 0.951, (at plane1 city0): 0.951, (fuel-level plane1 fl1): 0.98,
      (fuel-level plane1 fl6): 0.98}
  (zoom plane1 city1 city0 fl1 fl3 fl0):
    success: 0.98
    effects: {(at plane1 city1): 0.977, (at plane1 city0): 0.977, (fuel-level plane1 fl1): 0.983,
      (fuel-level plane1 fl0): 0.983}
  (zoom plane1 city1 city0 fl1 fl3 fl1):
    success: 0.971
    effects: {(at plane1 city1): 0.978, (at plane1 city0): 0.978, (fuel-level plane1 fl1): 0.965}
  (zoom plane1 city1 city0 fl1 fl3 fl2):
    success: 0.946
    effects: {(at plane1 city1): 0.979, (at plane1 city0): 0.979, (fuel-level plane1 fl1): 0.991,
      (fuel-level plane1 fl2): 0.991}
  (zoom plane1 city1 city0 fl1 fl3 fl3):
    success: 0.944
    effects: {(at plane1 city1): 0.978, (at plane1 city0): 0.978, (fuel-level plane1 fl1): 0.975,
      (fuel-level plane1 fl3): 0.975}
  (zoom plane1 city1 city0 fl1 fl3 fl4):
    success: 0.95
    effects: {(at plane1 city1): 0.968, (at plane1 city0): 0.968, (fuel-level plane1 fl1): 0.997,
      (fuel-level plane1 fl4): 0.997}
  (zoom plane1 city1 city0 fl1 fl3 fl5):
    success: 0.918
    effects: {(at plane1 city1): 0.964, (at plane1 city0): 0.964, (fuel-level plane1 fl1): 0.987,
      (fuel-level plane1 fl5): 0.987}
  (zoom plane1 city1 city0 fl1 fl3 fl6):
    success: 0.98
    effects: {(at plane1 city1): 0.965, (at plane1 city0): 0.965, (fuel-level plane1 fl1): 0.961,
      (fuel-level plane1 fl6): 0.961}
  (zoom plane1 city1 city0 fl1 fl4 fl0):
    success: 0.971
    effects: {(at plane1 city1): 0.97, (at plane1 city0): 0.97, (fuel-level plane1 fl1): 0.967,
      (fuel-level plane1 fl0): 0.967}
  (zoom plane1 city1 city0 fl1 fl4 fl1):
    success: 0.959
    effects: {(at plane1 city1): 0.993, (at plane1 city0): 0.993, (fuel-level plane1 fl1): 0.951}
  (zoom plane1 city1 city0 fl1 fl4 fl2):
    success: 0.956
    effects: {(at plane1 city1): 0.986, (at plane1 city0): 0.986, (fuel-level plane1 fl1): 0.973,
      (fuel-level plane1 fl2): 0.973}
  (zoom plane1 city1 city0 fl1 fl4 fl3):
    success: 0.969
    effects: {(at plane1 city1): 0.968, (at plane1 city0): 0.968, (fuel-level plane1 fl1): 0.951,
      (fuel-level plane1 fl3): 0.951}
  (zoom plane1 city1 city0 fl1 fl4 fl4):
    success: 0.986
    effects: {(at plane1 city1): 0.976, (at plane1 city0): 0.976, (fuel-level plane1 fl1): 0.971,
      (fuel-level plane1 fl4): 0.971}
  (zoom plane1 city1 city0 fl1 fl4 fl5):
    success: 0.914
    effects: {(at plane1 city1): 0.986, (at plane1 city0): 0.986, (fuel-level plane1 fl1): 0.973,
      (fuel-level plane1 fl5): 0.973}
  (zoom plane1 city1 city0 fl1 fl4 fl6):
    success: 0.918
    effects: {(at plane1 city1): 0.996, (at plane1 city0): 0.996, (fuel-level plane1 fl1): 0.975,
      (fuel-level plane1 fl6): 0.975}
  (zoom plane1 city1 city0 fl1 fl5 fl0):
    success: 0.931
    effects: {(at plane1 city1): 0.976, (at plane1 city0): 0.976, (fuel-level plane1 fl1): 0.961,
      (fuel-level plane1 fl0): 0.961}
  (zoom plane1 city1 city0 fl1 fl5 fl1):
    success: 0.961
    effects: {(at plane1 city1): 0.98, (at plane1 city0): 0.98, (fuel-level plane1 fl1): 0.987}
  (zoom plane1 city1 city0 fl1 fl5 fl2):
    success: 0.903
    effects: {(at plane1 city1): 0.951, (at plane1 city0): 0.951, (fuel-level plane1 fl1): 0.983,
      (fuel-level plane1 fl2): 0.983}
  (zoom plane1 city1 city0 fl1 fl5 fl3):
    success: 0.917
    effects: {(at plane1 city1): 0.986, (at plane1 city0): 0.986, (fuel-level plane1 fl1): 0.978,
      (fuel-level plane1 fl3): 0.978}
  (zoom plane1 city1 city0 fl1 fl5 fl4):
    success: 0.978
    effects: {(at plane1 city1): 0.96, (at plane1 city0): 0.96, (fuel-level plane1 fl1): 0.984,
      (fuel-level plane1 fl4): 0.984}
  (zoom plane1 city1 city0 fl1 fl5 fl5):
    success: 0.932
    effects: {(at plane1 city1): 0.996, (at plane1 city0): 0.996, (fuel-level plane1 fl1): 0.975,
      (fuel-level plane1 fl5): 0.975}
  (zoom plane1 city1 city0 fl1 fl5 fl6):
    success: 0.976
    effects: {(at plane1 city1): 0.99, (at plane1 city0): 0.99, (fuel-level plane1 fl1): 0.971,
      (fuel-level plane1 fl6): 0.971}
  (zoom plane1 city1 city0 fl1 fl6 fl0):
    success: 0.944
    effects: {(at plane1 city1): 0.953, (at plane1 city0): 0.953, (fuel-level plane1 fl1): 0.954,
      (fuel-level plane1 fl0): 0.954}
  (zoom plane1 city1 city0 fl1 fl6 fl1):
    success: 0.968
    effects: {(at plane1 city1): 0.963, (at plane1 city0): 0.963, (fuel-level plane1 fl1): 0.951}
  (zoom plane1 city1 city0 fl1 fl6 fl2):
    success: 0.908
    effects: {(at plane1 city1): 0.994, (at plane1 city0): 0.994, (fuel-level plane1 fl1): 0.958,
      (fuel-level plane1 fl2): 0.958}
  (zoom plane1 city1 city0 fl1 fl6 fl3):
    success: 0.988
    effects: {(at plane1 city1): 0.988, (at plane1 city0): 0.988, (fuel-level plane1 fl1): 0.976,
      (fuel-level plane1 fl3): 0.976}
  (zoom plane1 city1 city0 fl1 fl6 fl4):
    success: 0.971
    effects: {(at plane1 city1): 0.976, (at plane1 city0): 0.976}
  (zoom plane1 city1 city0 fl1 fl6 fl5):
    success: 0.945
    effects: {(at plane1 city1): 0.965, (at plane1 city0): 0.965, (fuel-level plane1 fl1): 0.998,
      (fuel-level plane1 fl5): 0.998}
  (zoom plane1 city1 city0 fl1 fl6 fl6):
    success: 0.96
    effects: {(at plane1 city1): 0.999, (at plane1 city0): 0.999, (fuel-level plane1 fl1): 0.956,
      (fuel-level plane1 fl6): 0.956}
  (zoom plane1 city1 city0 fl2 fl0 fl0):
    success: 0.911
    effects: {(at plane1 city1): 0.994, (at plane1 city0): 0.994, (fuel-level plane1 fl2): 0.968,
      (fuel-level plane1 fl0): 0.968}
  (zoom plane1 city1 city0 fl2 fl0 fl1):
    success: 0.905
    effects: {(at plane1 city1): 0.991, (at plane1 city0): 0.991, (fuel-level plane1 fl2): 0.993,
      (fuel-level plane1 fl1): 0.993}
  (zoom plane1 city1 city0 fl2 fl0 fl2):
    success: 0.909
    effects: {(at plane1 city1): 0.955, (at plane1 city0): 0.955, (fuel-level plane1 fl2): 0.99}
  (zoom plane1 city1 city0 fl2 fl0 fl3):
    success: 0.952
    effects: {(at plane1 city1): 0.96, (at plane1 city0): 0.96, (fuel-level plane1 fl2): 0.978,
      (fuel-level plane1 fl3): 0.978}
  (zoom plane1 city1 city0 fl2 fl0 fl4):
    success: 0.984
    effects: {(at plane1 city1): 0.997, (at plane1 city0): 0.997, (fuel-level plane1 fl2): 0.999,
      (fuel-level plane1 fl4): 0.999}
  (zoom plane1 city1 city0 fl2 fl0 fl5):
    success: 0.901
    effects: {(at plane1 city1): 0.956, (at plane1 city0): 0.956, (fuel-level plane1 fl2): 0.984,
      (fuel-level plane1 fl5): 0.984}
  (zoom plane1 city1 city0 fl2 fl0 fl6):
    success: 0.978
    effects: {(at plane1 city1): 0.962, (at plane1 city0): 0.962, (fuel-level plane1 fl2): 0.985,
      (fuel-level plane1 fl6): 0.985}
  (zoom plane1 city1 city0 fl2 fl1 fl0):
    success: 0.932
    effects: {(at plane1 city1): 0.996, (at plane1 city0): 0.996, (fuel-level plane1 fl2): 0.989,
      (fuel-level plane1 fl0): 0.989}
  (zoom plane1 city1 city0 fl2 fl1 fl1):
    success: 0.975
    effects: {(at plane1 city1): 0.999, (at plane1 city0): 0.999, (fuel-level plane1 fl2): 0.998,
      (fuel-level plane1 fl1): 0.998}
  (zoom plane1 city1 city0 fl2 fl1 fl2):
    success: 0.933
    effects: {(at plane1 city1): 0.967, (at plane1 city0): 0.967, (fuel-level plane1 fl2): 0.997}
  (zoom plane1 city1 city0 fl2 fl1 fl3):
    success: 0.965
    effects: {(at plane1 city1): 0.998, (at plane1 city0): 0.998, (fuel-level plane1 fl2): 0.967,
      (fuel-level plane1 fl3): 0.967}
  (zoom plane1 city1 city0 fl2 fl1 fl4):
    success: 0.916
    effects: {(at plane1 city1): 0.997, (at plane1 city0): 0.997, (fuel-level plane1 fl2): 0.956,
      (fuel-level plane1 fl4): 0.956}
  (zoom plane1 city1 city0 fl2 fl1 fl5):
    success: 0.905
    effects: {(at plane1 city1): 0.975, (at plane1 city0): 0.975, (fuel-level plane1 fl2): 0.975,
      (fuel-level plane1 fl5): 0.975}
  (zoom plane1 city1 city0 fl2 fl1 fl6):
    success: 0.925
    effects: {(at plane1 city1): 0.982, (at plane1 city0): 0.982, (fuel-level plane1 fl2): 0.961,
      (fuel-level plane1 fl6): 0.961}
  (zoom plane1 city1 city0 fl2 fl2 fl0):
    success: 0.962
    effects: {(at plane1 city1): 0.962, (at plane1 city0): 0.962, (fuel-level plane1 fl2): 0.977,
      (fuel-level plane1 fl0): 0.977}
  (zoom plane1 city1 city0 fl2 fl2 fl1):
    success: 0.927
    effects: {(at plane1 city1): 0.979, (at plane1 city0): 0.979, (fuel-level plane1 fl2): 0.959,
      (fuel-level plane1 fl1): 0.959}
  (zoom plane1 city1 city0 fl2 fl2 fl2):
    success: 0.926
    effects: {(at plane1 city1): 0.979, (at plane1 city0): 0.979, (fuel-level plane1 fl2): 0.998}
  (zoom plane1 city1 city0 fl2 fl2 fl3):
    success: 0.917
    effects: {(at plane1 city1): 0.961, (at plane1 city0): 0.961, (fuel-level plane1 fl2): 0.951,
      (fuel-level plane1 fl3): 0.951}
  (zoom plane1 city1 city0 fl2 fl2 fl4):
    success: 0.981
    effects: {(at plane1 city1): 0.95, (at plane1 city0): 0.95, (fuel-level plane1 fl2): 0.974,
      (fuel-level plane1 fl4): 0.974}
  (zoom plane1 city1 city0 fl2 fl2 fl5):
    success: 0.933
    effects: {(at plane1 city1): 0.954, (at plane1 city0): 0.954, (fuel-level plane1 fl2): 0.951,
      (fuel-level plane1 fl5): 0.951}
  (zoom plane1 city1 city0 fl2 fl2 fl6):
    success: 0.931
    effects: {(at plane1 city1): 0.995, (at plane1 city0): 0.995, (fuel-level plane1 fl2): 0.979,
      (fuel-level plane1 fl6): 0.979}
  (zoom plane1 city1 city0 fl2 fl3 fl0):
    success: 0.928
    effects: {(at plane1 city1): 0.984, (at plane1 city0): 0.984, (fuel-level plane1 fl2): 0.984,
      (fuel-level plane1 fl0): 0.984}
  (zoom plane1 city1 city0 fl2 fl3 fl1):
    success: 0.951
    effects: {(at plane1 city1): 0.951, (at plane1 city0): 0.951, (fuel-level plane1 fl2): 0.975,
      (fuel-level plane1 fl1): 0.975}
  (zoom plane1 city1 city0 fl2 fl3 fl2):
    success: 0.96
    effects: {(at plane1 city1): 0.964, (at plane1 city0): 0.964, (fuel-level plane1 fl2): 0.966}
  (zoom plane1 city1 city0 fl2 fl3 fl3):
    success: 0.914
    effects: {(at plane1 city1): 0.953, (at plane1 city0): 0.953, (fuel-level plane1 fl2): 0.964,
      (fuel-level plane1 fl3): 0.964}
  (zoom plane1 city1 city0 fl2 fl3 fl4):
    success: 0.931
    effects: {(at plane1 city1): 0.978, (at plane1 city0): 0.978, (fuel-level plane1 fl2): 0.958,
      (fuel-level plane1 fl4): 0.958}
  (zoom plane1 city1 city0 fl2 fl3 fl5):
    success: 0.92
    effects: {(fuel-level plane1 fl2): 0.967, (fuel-level plane1 fl5): 0.967}
  (zoom plane1 city1 city0 fl2 fl3 fl6):
    success: 0.963
    effects: {(at plane1 city1): 0.981, (at plane1 city0): 0.981, (fuel-level plane1 fl2): 0.967,
      (fuel-level plane1 fl6): 0.967}
  (zoom plane1 city1 city0 fl2 fl4 fl0):
    success: 0.937
    effects: {(at plane1 city1): 0.993, (at plane1 city0): 0.993, (fuel-level plane1 fl2): 0.952,
      (fuel-level plane1 fl0): 0.952}
  (zoom plane1 city1 city0 fl2 fl4 fl1):
    success: 0.91
    effects: {(at plane1 city1): 0.968, (at plane1 city0): 0.968, (fuel-level plane1 fl2): 0.971,
      (fuel-level plane1 fl1): 0.971}
  (zoom plane1 city1 city0 fl2 fl4 fl2):
    success: 0.976
    effects: {(at plane1 city1): 0.964, (at plane1 city0): 0.964, (fuel-level plane1 fl2): 0.977}
  (zoom plane1 city1 city0 fl2 fl4 fl3):
    success: 0.936
    effects: {(at plane1 city1): 0.992, (at plane1 city0): 0.992, (fuel-level plane1 fl2): 0.993,
      (fuel-level plane1 fl3): 0.993}
  (zoom plane1 city1 city0 fl2 fl4 fl4):
    success: 0.978
    effects: {(at plane1 city1): 0.965, (at plane1 city0): 0.965, (fuel-level plane1 fl2): 0.989,
      (fuel-level plane1 fl4): 0.989}
  (zoom plane1 city1 city0 fl2 fl4 fl5):
    success: 0.952
    effects: {(at plane1 city1): 0.973, (at plane1 city0): 0.973, (fuel-level plane1 fl2): 0.978,
      (fuel-level plane1 fl5): 0.978}
  (zoom plane1 city1 city0 fl2 fl4 fl6):
    success: 0.93
    effects: {(at plane1 city1): 0.972, (at plane1 city0): 0.972, (fuel-level plane1 fl2): 0.961,
      (fuel-level plane1 fl6): 0.961}
  (zoom plane1 city1 city0 fl2 fl5 fl0):
    success: 0.957
    effects: {(at plane1 city1): 0.979, (at plane1 city0): 0.979, (fuel-level plane1 fl2): 0.951,
      (fuel-level plane1 fl0): 0.951}
  (zoom plane1 city1 city0 fl2 fl5 fl1):
    success: 0.915
    effects: {(at plane1 city1): 0.959, (at plane1 city0): 0.959, (fuel-level plane1 fl2): 0.98,
      (fuel-level plane1 fl1): 0.98}
  (zoom plane1 city1 city0 fl2 fl5 fl2):
    success: 0.923
    effects: {(at plane1 city1): 0.997, (at plane1 city0): 0.997, (fuel-level plane1 fl2): 0.972}
  (zoom plane1 city1 city0 fl2 fl5 fl3):
    success: 0.944
    effects: {(at plane1 city1): 0.964, (at plane1 city0): 0.964, (fuel-level plane1 fl2): 0.983,
      (fuel-level plane1 fl3): 0.983}
  (zoom plane1 city1 city0 fl2 fl5 fl4):
    success: 0.912
    effects: {(at plane1 city1): 0.972, (at plane1 city0): 0.972, (fuel-level plane1 fl2): 0.979,
      (fuel-level plane1 fl4): 0.979}
  (zoom plane1 city1 city0 fl2 fl5 fl5):
    success: 0.98
    effects: {(at plane1 city1): 0.978, (at plane1 city0): 0.978, (fuel-level plane1 fl2): 0.975,
      (fuel-level plane1 fl5): 0.975}
  (zoom plane1 city1 city0 fl2 fl5 fl6):
    success: 0.933
    effects: {(at plane1 city1): 0.952, (at plane1 city0): 0.952, (fuel-level plane1 fl2): 0.974,
      (fuel-level plane1 fl6): 0.974}
  (zoom plane1 city1 city0 fl2 fl6 fl0):
    success: 0.926
    effects: {(at plane1 city1): 0.979, (at plane1 city0): 0.979, (fuel-level plane1 fl2): 0.988,
      (fuel-level plane1 fl0): 0.988}
  (zoom plane1 city1 city0 fl2 fl6 fl1):
    success: 0.985
    effects: {(at plane1 city1): 0.995, (at plane1 city0): 0.995, (fuel-level plane1 fl2): 0.964,
      (fuel-level plane1 fl1): 0.964}
  (zoom plane1 city1 city0 fl2 fl6 fl2):
    success: 0.953
    effects: {(at plane1 city1): 0.966, (at plane1 city0): 0.966, (fuel-level plane1 fl2): 0.974}
  (zoom plane1 city1 city0 fl2 fl6 fl3):
    success: 0.92
    effects: {(at plane1 city1): 0.995, (at plane1 city0): 0.995, (fuel-level plane1 fl2): 0.988,
      (fuel-level plane1 fl3): 0.988}
  (zoom plane1 city1 city0 fl2 fl6 fl4):
    success: 0.97
    effects: {(at plane1 city1): 0.981, (at plane1 city0): 0.981, (fuel-level plane1 fl2): 0.972,
      (fuel-level plane1 fl4): 0.972}
  (zoom plane1 city1 city0 fl2 fl6 fl5):
    success: 0.974
    effects: {(at plane1 city1): 0.967, (at plane1 city0): 0.967, (fuel-level plane1 fl2): 0.991,
      (fuel-level plane1 fl5): 0.991}
  (zoom plane1 city1 city0 fl2 fl6 fl6):
    success: 0.904
    effects: {(at plane1 city1): 0.99, (at plane1 city0): 0.99, (fuel-level plane1 fl2): 0.991,
      (fuel-level plane1 fl6): 0.991}
  (zoom plane1 city1 city0 fl3 fl0 fl0):
    success: 0.986
    effects: {(at plane1 city1): 0.95, (at plane1 city0): 0.95, (fuel-level plane1 fl3): 0.986,
      (fuel-level plane1 fl0): 0.986}
  (zoom plane1 city1 city0 fl3 fl0 fl1):
    success: 0.902
    effects: {(at plane1 city1): 0.96, (at plane1 city0): 0.96, (fuel-level plane1 fl3): 0.976,
      (fuel-level plane1 fl1): 0.976}
  (zoom plane1 city1 city0 fl3 fl0 fl2):
    success: 0.901
    effects: {(at plane1 city1): 0.98, (at plane1 city0): 0.98, (fuel-level plane1 fl3): 0.955,
      (fuel-level plane1 fl2): 0.955}
  (zoom plane1 city1 city0 fl3 fl0 fl3):
    success: 0.908
    effects: {(at plane1 city1): 0.959, (at plane1 city0): 0.959, (fuel-level plane1 fl3): 0.973}
  (zoom plane1 city1 city0 fl3 fl0 fl4):
    success: 0.972
    effects: {(at plane1 city1): 0.994, (at plane1 city0): 0.994, (fuel-level plane1 fl3): 0.963,
      (fuel-level plane1 fl4): 0.963}
  (zoom plane1 city1 city0 fl3 fl0 fl5):
    success: 0.938
    effects: {(at plane1 city1): 0.993, (at plane1 city0): 0.993, (fuel-level plane1 fl3): 0.982,
      (fuel-level plane1 fl5): 0.982}
  (zoom plane1 city1 city0 fl3 fl0 fl6):
    success: 0.978
    effects: {(at plane1 city1): 0.967, (at plane1 city0): 0.967, (fuel-level plane1 fl3): 0.988,
      (fuel-level plane1 fl6): 0.988}
  (zoom plane1 city1 city0 fl3 fl1 fl0):
    success: 0.949
    effects: {(at plane1 city1): 0.956, (at plane1 city0): 0.956, (fuel-level plane1 fl3): 0.965,
      (fuel-level plane1 fl0): 0.965}
  (zoom plane1 city1 city0 fl3 fl1 fl1):
    success: 0.949
    effects: {(at plane1 city1): 0.973, (at plane1 city0): 0.973, (fuel-level plane1 fl3): 0.969,
      (fuel-level plane1 fl1): 0.969}
  (zoom plane1 city1 city0 fl3 fl1 fl2):
    success: 0.931
    effects: {(at plane1 city1): 0.952, (at plane1 city0): 0.952, (fuel-level plane1 fl3): 0.962,
      (fuel-level plane1 fl2): 0.962}
  (zoom plane1 city1 city0 fl3 fl1 fl3):
    success: 0.914
    effects: {(at plane1 city1): 0.997, (at plane1 city0): 0.997, (fuel-level plane1 fl3): 0.963}
  (zoom plane1 city1 city0 fl3 fl1 fl4):
    success: 0.965
    effects: {(at plane1 city1): 0.959, (at plane1 city0): 0.959, (fuel-level plane1 fl3): 0.988,
      (fuel-level plane1 fl4): 0.988}
  (zoom plane1 city1 city0 fl3 fl1 fl5):
    success: 0.931
    effects: {(at plane1 city1): 0.971, (at plane1 city0): 0.971, (fuel-level plane1 fl3): 0.954,
      (fuel-level plane1 fl5): 0.954}
  (zoom plane1 city1 city0 fl3 fl1 fl6):
    success: 0.983
    effects: {(at plane1 city1): 0.973, (at plane1 city0): 0.973, (fuel-level plane1 fl3): 0.979,
      (fuel-level plane1 fl6): 0.979}
  (zoom plane1 city1 city0 fl3 fl2 fl0):
    success: 0.974
    effects: {(at plane1 city1): 0.969, (at plane1 city0): 0.969, (fuel-level plane1 fl3): 0.975,
      (fuel-level plane1 fl0): 0.975}
  (zoom plane1 city1 city0 fl3 fl2 fl1):
    success: 0.984
    effects: {(at plane1 city1): 0.983, (at plane1 city0): 0.983, (fuel-level plane1 fl3): 0.967,
      (fuel-level plane1 fl1): 0.967}
  (zoom plane1 city1 city0 fl3 fl2 fl2):
    success: 0.92
    effects: {(at plane1 city1): 0.95, (at plane1 city0): 0.95, (fuel-level plane1 fl3): 0.955,
      (fuel-level plane1 fl2): 0.955}
  (zoom plane1 city1 city0 fl3 fl2 fl3):
    success: 0.93
    effects: {(at plane1 city1): 0.954, (at plane1 city0): 0.954, (fuel-level plane1 fl3): 0.992}
  (zoom plane1 city1 city0 fl3 fl2 fl4):
    success: 0.92
    effects: {(at plane1 city1): 0.954, (at plane1 city0): 0.954, (fuel-level plane1 fl3): 0.997,
      (fuel-level plane1 fl4): 0.997}
  (zoom plane1 city1 city0 fl3 fl2 fl5):
    success: 0.984
    effects: {(at plane1 city1): 0.955, (at plane1 city0): 0.955, (fuel-level plane1 fl3): 0.996,
      (fuel-level plane1 fl5): 0.996}
  (zoom plane1 city1 city0 fl3 fl2 fl6):
    success: 0.915
    effects: {(at plane1 city1): 0.973, (at plane1 city0): 0.973, (fuel-level plane1 fl3): 0.978,
      (fuel-level plane1 fl6): 0.978}
  (zoom plane1 city1 city0 fl3 fl3 fl0):
    success: 0.952
    effects: {(at plane1 city1): 0.96, (at plane1 city0): 0.96, (fuel-level plane1 fl3): 0.975,
      (fuel-level plane1 fl0): 0.975}
  (zoom plane1 city1 city0 fl3 fl3 fl1):
    success: 0.921
    effects: {(at plane1 city1): 0.987, (at plane1 city0): 0.987, (fuel-level plane1 fl3): 0.991,
      (fuel-level plane1 fl1): 0.991}
  (zoom plane1 city1 city0 fl3 fl3 fl2):
    success: 0.938
    effects: {(at plane1 city1): 0.97, (at plane1 city0): 0.97, (fuel-level plane1 fl3): 0.967,
      (fuel-level plane1 fl2): 0.967}
  (zoom plane1 city1 city0 fl3 fl3 fl3):
    success: 0.955
    effects: {(at plane1 city1): 0.968, (at plane1 city0): 0.968, (fuel-level plane1 fl3): 0.957}
  (zoom plane1 city1 city0 fl3 fl3 fl4):
    success: 0.952
    effects: {(at plane1 city1): 0.975, (at plane1 city0): 0.975, (fuel-level plane1 fl3): 0.974,
      (fuel-level plane1 fl4): 0.974}
  (zoom plane1 city1 city0 fl3 fl3 fl5):
    success: 0.944
    effects: {(at plane1 city1): 0.972, (at plane1 city0): 0.972, (fuel-level plane1 fl3): 0.971,
      (fuel-level plane1 fl5): 0.971}
  (zoom plane1 city1 city0 fl3 fl3 fl6):
    success: 0.956
    effects: {(at plane1 city1): 0.989, (at plane1 city0): 0.989, (fuel-level plane1 fl3): 0.954,
      (fuel-level plane1 fl6): 0.954}
  (zoom plane1 city1 city0 fl3 fl4 fl0):
    success: 0.951
    effects: {(at plane1 city1): 0.978, (at plane1 city0): 0.978, (fuel-level plane1 fl3): 0.964,
      (fuel-level plane1 fl0): 0.964}
  (zoom plane1 city1 city0 fl3 fl4 fl1):
    success: 0.902
    effects: {(at plane1 city1): 0.988, (at plane1 city0): 0.988, (fuel-level plane1 fl3): 0.972,
      (fuel-level plane1 fl1): 0.972}
  (zoom plane1 city1 city0 fl3 fl4 fl2):
    success: 0.928
    effects: {(at plane1 city1): 0.987, (at plane1 city0): 0.987, (fuel-level plane1 fl3): 0.974,
      (fuel-level plane1 fl2): 0.974}
  (zoom plane1 city1 city0 fl3 fl4 fl3):
    success: 0.974
    effects: {(at plane1 city1): 0.966, (at plane1 city0): 0.966, (fuel-level plane1 fl3): 0.966}
  (zoom plane1 city1 city0 fl3 fl4 fl4):
    success: 0.942
    effects: {(at plane1 city1): 0.974, (at plane1 city0): 0.974, (fuel-level plane1 fl3): 0.979,
      (fuel-level plane1 fl4): 0.979}
  (zoom plane1 city1 city0 fl3 fl4 fl5):
    success: 0.948
    effects: {(at plane1 city1): 0.997, (at plane1 city0): 0.997, (fuel-level plane1 fl3): 0.974,
      (fuel-level plane1 fl5): 0.974}
  (zoom plane1 city1 city0 fl3 fl4 fl6):
    success: 0.935
    effects: {(at plane1 city1): 0.973, (at plane1 city0): 0.973, (fuel-level plane1 fl3): 0.999,
      (fuel-level plane1 fl6): 0.999}
  (zoom plane1 city1 city0 fl3 fl5 fl0):
    success: 0.951
    effects: {(at plane1 city1): 0.961, (at plane1 city0): 0.961, (fuel-level plane1 fl3): 0.963,
      (fuel-level plane1 fl0): 0.963}
  (zoom plane1 city1 city0 fl3 fl5 fl1):
    success: 0.908
    effects: {(at plane1 city1): 0.973, (at plane1 city0): 0.973, (fuel-level plane1 fl3): 0.981,
      (fuel-level plane1 fl1): 0.981}
  (zoom plane1 city1 city0 fl3 fl5 fl2):
    success: 0.947
    effects: {(at plane1 city1): 0.992, (at plane1 city0): 0.992, (fuel-level plane1 fl3): 0.99,
      (fuel-level plane1 fl2): 0.99}
  (zoom plane1 city1 city0 fl3 fl5 fl3):
    success: 0.983
    effects: {(at plane1 city1): 0.958, (at plane1 city0): 0.958, (fuel-level plane1 fl3): 0.984}
  (zoom plane1 city1 city0 fl3 fl5 fl4):
    success: 0.915
    effects: {(at plane1 city1): 0.976, (at plane1 city0): 0.976, (fuel-level plane1 fl3): 0.998,
      (fuel-level plane1 fl4): 0.998}
  (zoom plane1 city1 city0 fl3 fl5 fl5):
    success: 0.945
    effects: {(at plane1 city1): 0.955, (at plane1 city0): 0.955, (fuel-level plane1 fl3): 0.977,
      (fuel-level plane1 fl5): 0.977}
  (zoom plane1 city1 city0 fl3 fl5 fl6):
    success: 0.984
    effects: {(at plane1 city1): 0.969, (at plane1 city0): 0.969, (fuel-level plane1 fl3): 0.961,
      (fuel-level plane1 fl6): 0.961}
  (zoom plane1 city1 city0 fl3 fl6 fl0):
    success: 0.952
    effects: {(at plane1 city1): 0.989, (at plane1 city0): 0.989, (fuel-level plane1 fl3): 0.956,
      (fuel-level plane1 fl0): 0.956}
  (zoom plane1 city1 city0 fl3 fl6 fl1):
    success: 0.949
    effects: {(at plane1 city1): 0.961, (at plane1 city0): 0.961, (fuel-level plane1 fl3): 0.998,
      (fuel-level plane1 fl1): 0.998}
  (zoom plane1 city1 city0 fl3 fl6 fl2):
    success: 0.919
    effects: {(at plane1 city1): 0.966, (at plane1 city0): 0.966, (fuel-level plane1 fl3): 0.968,
      (fuel-level plane1 fl2): 0.968}
  (zoom plane1 city1 city0 fl3 fl6 fl3):
    success: 0.976
    effects: {(at plane1 city1): 0.953, (at plane1 city0): 0.953, (fuel-level plane1 fl3): 0.979}
  (zoom plane1 city1 city0 fl3 fl6 fl4):
    success: 0.965
    effects: {(at plane1 city1): 0.971, (at plane1 city0): 0.971, (fuel-level plane1 fl3): 0.972,
      (fuel-level plane1 fl4): 0.972}
  (zoom plane1 city1 city0 fl3 fl6 fl5):
    success: 0.95
    effects: {(at plane1 city1): 0.979, (at plane1 city0): 0.979, (fuel-level plane1 fl3): 0.968,
      (fuel-level plane1 fl5): 0.968}
  (zoom plane1 city1 city0 fl3 fl6 fl6):
    success: 0.961
    effects: {(at plane1 city1): 0.99, (at plane1 city0): 0.99, (fuel-level plane1 fl3): 0.998,
      (fuel-level plane1 fl6): 0.998}
  (zoom plane1 city1 city0 fl4 fl0 fl0):
    success: 0.97
    effects: {(at plane1 city1): 0.955, (at plane1 city0): 0.955, (fuel-level plane1 fl4): 0.987,
      (fuel-level plane1 fl0): 0.987}
  (zoom plane1 city1 city0 fl4 fl0 fl1):
    success: 0.908
    effects: {(at plane1 city1): 0.985, (at plane1 city0): 0.985, (fuel-level plane1 fl4): 0.989,
      (fuel-level plane1 fl1): 0.989}
  (zoom plane1 city1 city0 fl4 fl0 fl2):
    success: 0.937
    effects: {(at plane1 city1): 0.982, (at plane1 city0): 0.982, (fuel-level plane1 fl4): 0.975,
      (fuel-level plane1 fl2): 0.975}
  (zoom plane1 city1 city0 fl4 fl0 fl3):
    success: 0.9
    effects: {(at plane1 city1): 0.953, (at plane1 city0): 0.953, (fuel-level plane1 fl4): 0.972,
      (fuel-level plane1 fl3): 0.972}
  (zoom plane1 city1 city0 fl4 fl0 fl4):
    success: 0.947
    effects: {(at plane1 city1): 0.97, (at plane1 city0): 0.97, (fuel-level plane1 fl4): 0.991}
  (zoom plane1 city1 city0 fl4 fl0 fl5):
    success: 0.958
    effects: {(at plane1 city1): 0.959, (at plane1 city0): 0.959, (fuel-level plane1 fl4): 0.959,
      (fuel-level plane1 fl5): 0.959}
  (zoom plane1 city1 city0 fl4 fl0 fl6):
    success: 0.966
    effects: {(at plane1 city1): 0.966, (at plane1 city0): 0.966, (fuel-level plane1 fl4): 0.957,
      (fuel-level plane1 fl6): 0.957}
  (zoom plane1 city1 city0 fl4 fl1 fl0):
    success: 0.975
    effects: {(at plane1 city1): 0.995, (at plane1 city0): 0.995}
  (zoom plane1 city1 city0 fl4 fl1 fl1):
    success: 0.961
    effects: {(at plane1 city1): 0.961, (at plane1 city0): 0.961, (fuel-level plane1 fl4): 0.989,
      (fuel-level plane1 fl1): 0.989}
  (zoom plane1 city1 city0 fl4 fl1 fl2):
    success: 0.964
    effects: {(at plane1 city1): 0.971, (at plane1 city0): 0.971, (fuel-level plane1 fl4): 0.964,
      (fuel-level plane1 fl2): 0.964}
  (zoom plane1 city1 city0 fl4 fl1 fl3):
    success: 0.915
    effects: {(at plane1 city1): 0.988, (at plane1 city0): 0.988, (fuel-level plane1 fl4): 0.999,
      (fuel-level plane1 fl3): 0.999}
  (zoom plane1 city1 city0 fl4 fl1 fl4):
    success: 0.914
    effects: {(at plane1 city1): 0.978, (at plane1 city0): 0.978, (fuel-level plane1 fl4): 0.998}
  (zoom plane1 city1 city0 fl4 fl1 fl5):
    success: 0.986
    effects: {(at plane1 city1): 0.964, (at plane1 city0): 0.964, (fuel-level plane1 fl4): 0.986,
      (fuel-level plane1 fl5): 0.986}
  (zoom plane1 city1 city0 fl4 fl1 fl6):
    success: 0.903
    effects: {(at plane1 city1): 0.976, (at plane1 city0): 0.976, (fuel-level plane1 fl4): 0.987,
      (fuel-level plane1 fl6): 0.987}
  (zoom plane1 city1 city0 fl4 fl2 fl0):
    success: 0.981
    effects: {(at plane1 city1): 0.986, (at plane1 city0): 0.986, (fuel-level plane1 fl4): 0.966,
      (fuel-level plane1 fl0): 0.966}
  (zoom plane1 city1 city0 fl4 fl2 fl1):
    success: 0.923
    effects: {(at plane1 city1): 0.974, (at plane1 city0): 0.974, (fuel-level plane1 fl4): 0.964,
      (fuel-level plane1 fl1): 0.964}
  (zoom plane1 city1 city0 fl4 fl2 fl2):
    success: 0.949
    effects: {(at plane1 city1): 0.955, (at plane1 city0): 0.955, (fuel-level plane1 fl4): 0.959,
      (fuel-level plane1 fl2): 0.959}
  (zoom plane1 city1 city0 fl4 fl2 fl3):
    success: 0.968
    effects: {(at plane1 city1): 0.991, (at plane1 city0): 0.991, (fuel-level plane1 fl4): 0.962,
      (fuel-level plane1 fl3): 0.962}
  (zoom plane1 city1 city0 fl4 fl2 fl4):
    success: 0.986
    effects: {(at plane1 city1): 0.971, (at plane1 city0): 0.971, (fuel-level plane1 fl4): 0.987}
  (zoom plane1 city1 city0 fl4 fl2 fl5):
    success: 0.909
    effects: {(at plane1 city1): 0.974, (at plane1 city0): 0.974, (fuel-level plane1 fl4): 0.997,
      (fuel-level plane1 fl5): 0.997}
  (zoom plane1 city1 city0 fl4 fl2 fl6):
    success: 0.971
    effects: {(at plane1 city1): 0.957, (at plane1 city0): 0.957, (fuel-level plane1 fl4): 0.966,
      (fuel-level plane1 fl6): 0.966}
  (zoom plane1 city1 city0 fl4 fl3 fl0):
    success: 0.962
    effects: {(at plane1 city1): 0.973, (at plane1 city0): 0.973, (fuel-level plane1 fl4): 0.981,
      (fuel-level plane1 fl0): 0.981}
  (zoom plane1 city1 city0 fl4 fl3 fl1):
    success: 0.941
    effects: {(at plane1 city1): 0.967, (at plane1 city0): 0.967, (fuel-level plane1 fl4): 0.977,
      (fuel-level plane1 fl1): 0.977}
  (zoom plane1 city1 city0 fl4 fl3 fl2):
    success: 0.975
    effects: {(at plane1 city1): 0.999, (at plane1 city0): 0.999, (fuel-level plane1 fl4): 0.958,
      (fuel-level plane1 fl2): 0.958}
  (zoom plane1 city1 city0 fl4 fl3 fl3):
    success: 0.938
    effects: {(at plane1 city1): 0.976, (at plane1 city0): 0.976, (fuel-level plane1 fl4): 0.959,
      (fuel-level plane1 fl3): 0.959}
  (zoom plane1 city1 city0 fl4 fl3 fl4):
    success: 0.934
    effects: {(at plane1 city1): 0.965, (at plane1 city0): 0.965, (fuel-level plane1 fl4): 0.989}
  (zoom plane1 city1 city0 fl4 fl3 fl5):
    success: 0.963
    effects: {(at plane1 city1): 0.991, (at plane1 city0): 0.991, (fuel-level plane1 fl4): 0.999,
      (fuel-level plane1 fl5): 0.999}
  (zoom plane1 city1 city0 fl4 fl3 fl6):
    success: 0.986
    effects: {(at plane1 city1): 0.967, (at plane1 city0): 0.967, (fuel-level plane1 fl4): 0.972,
      (fuel-level plane1 fl6): 0.972}
  (zoom plane1 city1 city0 fl4 fl4 fl0):
    success: 0.937
    effects: {(at plane1 city1): 0.992, (at plane1 city0): 0.992, (fuel-level plane1 fl4): 0.959,
      (fuel-level plane1 fl0): 0.959}
  (zoom plane1 city1 city0 fl4 fl4 fl1):
    success: 0.936
    effects: {(at plane1 city1): 0.954, (at plane1 city0): 0.954, (fuel-level plane1 fl4): 0.958,
      (fuel-level plane1 fl1): 0.958}
  (zoom plane1 city1 city0 fl4 fl4 fl2):
    success: 0.968
    effects: {(at plane1 city1): 0.991, (at plane1 city0): 0.991, (fuel-level plane1 fl4): 0.998,
      (fuel-level plane1 fl2): 0.998}
  (zoom plane1 city1 city0 fl4 fl4 fl3):
    success: 0.935
    effects: {(at plane1 city1): 0.994, (at plane1 city0): 0.994, (fuel-level plane1 fl4): 0.97,
      (fuel-level plane1 fl3): 0.97}
  (zoom plane1 city1 city0 fl4 fl4 fl4):
    success: 0.958
    effects: {(at plane1 city1): 0.989, (at plane1 city0): 0.989, (fuel-level plane1 fl4): 0.962}
  (zoom plane1 city1 city0 fl4 fl4 fl5):
    success: 0.921
    effects: {(at plane1 city1): 0.989, (at plane1 city0): 0.989, (fuel-level plane1 fl4): 0.978,
      (fuel-level plane1 fl5): 0.978}
  (zoom plane1 city1 city0 fl4 fl4 fl6):
    success: 0.96
    effects: {(at plane1 city1): 0.991, (at plane1 city0): 0.991, (fuel-level plane1 fl4): 0.993,
      (fuel-level plane1 fl6): 0.993}
  (zoom plane1 city1 city0 fl4 fl5 fl0):
    success: 0.923
    effects: {(at plane1 city1): 0.98, (at plane1 city0): 0.98, (fuel-level plane1 fl4): 0.978,
      (fuel-level plane1 fl0): 0.978}
  (zoom plane1 city1 city0 fl4 fl5 fl1):
    success: 0.93
    effects: {(at plane1 city1): 0.956, (at plane1 city0): 0.956, (fuel-level plane1 fl4): 0.967,
      (fuel-level plane1 fl1): 0.967}
  (zoom plane1 city1 city0 fl4 fl5 fl2):
    success: 0.919
    effects: {(at plane1 city1): 0.996, (at plane1 city0): 0.996, (fuel-level plane1 fl4): 0.976,
      (fuel-level plane1 fl2): 0.976}
  (zoom plane1 city1 city0 fl4 fl5 fl3):
    success: 0.985
    effects: {(at plane1 city1): 0.966, (at plane1 city0): 0.966, (fuel-level plane1 fl4): 0.964,
      (fuel-level plane1 fl3): 0.964}
  (zoom plane1 city1 city0 fl4 fl5 fl4):
    success: 0.961
    effects: {(at plane1 city1): 0.965, (at plane1 city0): 0.965, (fuel-level plane1 fl4): 0.974}
  (zoom plane1 city1 city0 fl4 fl5 fl5):
    success: 0.967
    effects: {(at plane1 city1): 0.96, (at plane1 city0): 0.96, (fuel-level plane1 fl4): 0.972,
      (fuel-level plane1 fl5): 0.972}
  (zoom plane1 city1 city0 fl4 fl5 fl6):
    success: 0.924
    effects: {(at plane1 city1): 0.969, (at plane1 city0): 0.969, (fuel-level plane1 fl4): 0.956,
      (fuel-level plane1 fl6): 0.956}
  (zoom plane1 city1 city0 fl4 fl6 fl0):
    success: 0.938
    effects: {(at plane1 city1): 0.984, (at plane1 city0): 0.984, (fuel-level plane1 fl4): 0.999,
      (fuel-level plane1 fl0): 0.999}
  (zoom plane1 city1 city0 fl4 fl6 fl1):
    success: 0.984
    effects: {(at plane1 city1): 0.956, (at plane1 city0): 0.956, (fuel-level plane1 fl4): 0.974,
      (fuel-level plane1 fl1): 0.974}
  (zoom plane1 city1 city0 fl4 fl6 fl2):
    success: 0.954
    effects: {(at plane1 city1): 0.977, (at plane1 city0): 0.977, (fuel-level plane1 fl4): 0.97,
      (fuel-level plane1 fl2): 0.97}
  (zoom plane1 city1 city0 fl4 fl6 fl3):
    success: 0.945
    effects: {(at plane1 city1): 0.963, (at plane1 city0): 0.963, (fuel-level plane1 fl4): 0.979,
      (fuel-level plane1 fl3): 0.979}
  (zoom plane1 city1 city0 fl4 fl6 fl4):
    success: 0.986
    effects: {(at plane1 city1): 0.971, (at plane1 city0): 0.971, (fuel-level plane1 fl4): 0.978}
  (zoom plane1 city1 city0 fl4 fl6 fl5):
    success: 0.943
    effects: {(at plane1 city1): 0.994, (at plane1 city0): 0.994, (fuel-level plane1 fl4): 0.96,
      (fuel-level plane1 fl5): 0.96}
  (zoom plane1 city1 city0 fl4 fl6 fl6):
    success: 0.939
    effects: {(at plane1 city1): 0.987, (at plane1 city0): 0.987, (fuel-level plane1 fl4): 0.989,
      (fuel-level plane1 fl6): 0.989}
  (zoom plane1 city1 city0 fl5 fl0 fl0):
    success: 0.972
    effects: {(at plane1 city1): 0.993, (at plane1 city0): 0.993, (fuel-level plane1 fl5): 0.996,
      (fuel-level plane1 fl0): 0.996}
  (zoom plane1 city1 city0 fl5 fl0 fl1):
    success: 0.964
    effects: {(at plane1 city1): 0.984, (at plane1 city0): 0.984, (fuel-level plane1 fl5): 0.995,
      (fuel-level plane1 fl1): 0.995}
  (zoom plane1 city1 city0 fl5 fl0 fl2):
    success: 0.909
    effects: {(at plane1 city1): 0.952, (at plane1 city0): 0.952, (fuel-level plane1 fl5): 0.984,
      (fuel-level plane1 fl2): 0.984}
  (zoom plane1 city1 city0 fl5 fl0 fl3):
    success: 0.922
    effects: {(at plane1 city1): 0.952, (at plane1 city0): 0.952, (fuel-level plane1 fl5): 0.975,
      (fuel-level plane1 fl3): 0.975}
  (zoom plane1 city1 city0 fl5 fl0 fl4):
    success: 0.961
    effects: {(at plane1 city1): 0.96, (at plane1 city0): 0.96, (fuel-level plane1 fl5): 0.998,
      (fuel-level plane1 fl4): 0.998}
  (zoom plane1 city1 city0 fl5 fl0 fl5):
    success: 0.973
    effects: {(fuel-level plane1 fl5): 0.98}
  (zoom plane1 city1 city0 fl5 fl0 fl6):
    success: 0.931
    effects: {(at plane1 city1): 0.995, (at plane1 city0): 0.995, (fuel-level plane1 fl5): 0.979,
      (fuel-level plane1 fl6): 0.979}
  (zoom plane1 city1 city0 fl5 fl1 fl0):
    success: 0.968
    effects: {(at plane1 city1): 0.963, (at plane1 city0): 0.963, (fuel-level plane1 fl5): 0.956,
      (fuel-level plane1 fl0): 0.956}
  (zoom plane1 city1 city0 fl5 fl1 fl1):
    success: 0.952
    effects: {(at plane1 city1): 0.955, (at plane1 city0): 0.955, (fuel-level plane1 fl5): 0.992,
      (fuel-level plane1 fl1): 0.992}
  (zoom plane1 city1 city0 fl5 fl1 fl2):
    success: 0.951
    effects: {(at plane1 city1): 0.955, (at plane1 city0): 0.955, (fuel-level plane1 fl5): 0.994,
      (fuel-level plane1 fl2): 0.994}
  (zoom plane1 city1 city0 fl5 fl1 fl3):
    success: 0.976
    effects: {(at plane1 city1): 0.999, (at plane1 city0): 0.999, (fuel-level plane1 fl5): 0.991,
      (fuel-level plane1 fl3): 0.991}
  (zoom plane1 city1 city0 fl5 fl1 fl4):
    success: 0.933
    effects: {(at plane1 city1): 0.973, (at plane1 city0): 0.973, (fuel-level plane1 fl5): 0.998,
      (fuel-level plane1 fl4): 0.998}
  (zoom plane1 city1 city0 fl5 fl1 fl5):
    success: 0.924
    effects: {(at plane1 city1): 0.963, (at plane1 city0): 0.963, (fuel-level plane1 fl5): 0.962}
  (zoom plane1 city1 city0 fl5 fl1 fl6):
    success: 0.919
    effects: {(at plane1 city1): 0.999, (at plane1 city0): 0.999, (fuel-level plane1 fl5): 0.953,
      (fuel-level plane1 fl6): 0.953}
  (zoom plane1 city1 city0 fl5 fl2 fl0):
    success: 0.944
    effects: {(at plane1 city1): 0.956, (at plane1 city0): 0.956, (fuel-level plane1 fl5): 0.976,
      (fuel-level plane1 fl0): 0.976}
  (zoom plane1 city1 city0 fl5 fl2 fl1):
    success: 0.929
    effects: {(fuel-level plane1 fl5): 0.957, (fuel-level plane1 fl1): 0.957}
  (zoom plane1 city1 city0 fl5 fl2 fl2):
    success: 0.957
    effects: {(at plane1 city1): 0.991, (at plane1 city0): 0.991, (fuel-level plane1 fl5): 0.971,
      (fuel-level plane1 fl2): 0.971}
  (zoom plane1 city1 city0 fl5 fl2 fl3):
    success: 0.916
    effects: {(at plane1 city1): 0.981, (at plane1 city0): 0.981, (fuel-level plane1 fl5): 0.953,
      (fuel-level plane1 fl3): 0.953}
  (zoom plane1 city1 city0 fl5 fl2 fl4):
    success: 0.913
    effects: {(at plane1 city1): 0.987, (at plane1 city0): 0.987, (fuel-level plane1 fl5): 0.987,
      (fuel-level plane1 fl4): 0.987}
  (zoom plane1 city1 city0 fl5 fl2 fl5):
    success: 0.925
    effects: {(at plane1 city1): 0.987, (at plane1 city0): 0.987, (fuel-level plane1 fl5): 0.956}
  (zoom plane1 city1 city0 fl5 fl2 fl6):
    success: 0.977
    effects: {(at plane1 city1): 0.998, (at plane1 city0): 0.998, (fuel-level plane1 fl5): 0.974,
      (fuel-level plane1 fl6): 0.974}
  (zoom plane1 city1 city0 fl5 fl3 fl0):
    success: 0.966
    effects: {(at plane1 city1): 0.989, (at plane1 city0): 0.989, (fuel-level plane1 fl5): 0.958,
      (fuel-level plane1 fl0): 0.958}
  (zoom plane1 city1 city0 fl5 fl3 fl1):
    success: 0.959
    effects: {(at plane1 city1): 0.96, (at plane1 city0): 0.96, (fuel-level plane1 fl5): 0.956,
      (fuel-level plane1 fl1): 0.956}
  (zoom plane1 city1 city0 fl5 fl3 fl2):
    success: 0.937
    effects: {(at plane1 city1): 0.997, (at plane1 city0): 0.997, (fuel-level plane1 fl5): 0.973,
      (fuel-level plane1 fl2): 0.973}
  (zoom plane1 city1 city0 fl5 fl3 fl3):
    success: 0.913
    effects: {(at plane1 city1): 0.956, (at plane1 city0): 0.956, (fuel-level plane1 fl5): 0.988,
      (fuel-level plane1 fl3): 0.988}
  (zoom plane1 city1 city0 fl5 fl3 fl4):
    success: 0.929
    effects: {(at plane1 city1): 0.972, (at plane1 city0): 0.972, (fuel-level plane1 fl5): 0.988,
      (fuel-level plane1 fl4): 0.988}
  (zoom plane1 city1 city0 fl5 fl3 fl5):
    success: 0.901
    effects: {(at plane1 city1): 0.975, (at plane1 city0): 0.975, (fuel-level plane1 fl5): 0.966}
  (zoom plane1 city1 city0 fl5 fl3 fl6):
    success: 0.908
    effects: {(at plane1 city1): 0.958, (at plane1 city0): 0.958, (fuel-level plane1 fl5): 0.997,
      (fuel-level plane1 fl6): 0.997}
  (zoom plane1 city1 city0 fl5 fl4 fl0):
    success: 0.958
    effects: {(at plane1 city1): 0.957, (at plane1 city0): 0.957, (fuel-level plane1 fl5): 0.986,
      (fuel-level plane1 fl0): 0.986}
  (zoom plane1 city1 city0 fl5 fl4 fl1):
    success: 0.948
    effects: {(at plane1 city1): 0.996, (at plane1 city0): 0.996, (fuel-level plane1 fl5): 0.956,
      (fuel-level plane1 fl1): 0.956}
  (zoom plane1 city1 city0 fl5 fl4 fl2):
    success: 0.972
    effects: {(at plane1 city1): 0.965, (at plane1 city0): 0.965, (fuel-level plane1 fl5): 0.983,
      (fuel-level plane1 fl2): 0.983}
  (zoom plane1 city1 city0 fl5 fl4 fl3):
    success: 0.971
    effects: {(at plane1 city1): 0.954, (at plane1 city0): 0.954, (fuel-level plane1 fl5): 0.96,
      (fuel-level plane1 fl3): 0.96}
  (zoom plane1 city1 city0 fl5 fl4 fl4):
    success: 0.951
    effects: {(at plane1 city1): 0.968, (at plane1 city0): 0.968, (fuel-level plane1 fl5): 0.95,
      (fuel-level plane1 fl4): 0.95}
  (zoom plane1 city1 city0 fl5 fl4 fl5):
    success: 0.905
    effects: {(at plane1 city1): 0.972, (at plane1 city0): 0.972, (fuel-level plane1 fl5): 0.988}
  (zoom plane1 city1 city0 fl5 fl4 fl6):
    success: 0.907
    effects: {(at plane1 city1): 0.966, (at plane1 city0): 0.966, (fuel-level plane1 fl5): 0.991,
      (fuel-level plane1 fl6): 0.991}
  (zoom plane1 city1 city0 fl5 fl5 fl0):
    success: 0.931
    effects: {(at plane1 city1): 0.956, (at plane1 city0): 0.956, (fuel-level plane1 fl5): 0.983,
      (fuel-level plane1 fl0): 0.983}
  (zoom plane1 city1 city0 fl5 fl5 fl1):
    success: 0.952
    effects: {(at plane1 city1): 0.952, (at plane1 city0): 0.952, (fuel-level plane1 fl5): 0.954,
      (fuel-level plane1 fl1): 0.954}
  (zoom plane1 city1 city0 fl5 fl5 fl2):
    success: 0.915
    effects: {(at plane1 city1): 0.98, (at plane1 city0): 0.98, (fuel-level plane1 fl5): 0.973,
      (fuel-level plane1 fl2): 0.973}
  (zoom plane1 city1 city0 fl5 fl5 fl3):
    success: 0.972
    effects: {(at plane1 city1): 0.994, (at plane1 city0): 0.994, (fuel-level plane1 fl5): 0.989,
      (fuel-level plane1 fl3): 0.989}
  (zoom plane1 city1 city0 fl5 fl5 fl4):
    success: 0.954
    effects: {(at plane1 city1): 0.981, (at plane1 city0): 0.981, (fuel-level plane1 fl5): 0.958,
      (fuel-level plane1 fl4): 0.958}
  (zoom plane1 city1 city0 fl5 fl5 fl5):
    success: 0.944
    effects: {(at plane1 city1): 0.956, (at plane1 city0): 0.956, (fuel-level plane1 fl5): 0.995}
  (zoom plane1 city1 city0 fl5 fl5 fl6):
    success: 0.937
    effects: {(at plane1 city1): 0.951, (at plane1 city0): 0.951, (fuel-level plane1 fl5): 0.969,
      (fuel-level plane1 fl6): 0.969}
  (zoom plane1 city1 city0 fl5 fl6 fl0):
    success: 0.974
    effects: {(at plane1 city1): 0.965, (at plane1 city0): 0.965, (fuel-level plane1 fl5): 0.954,
      (fuel-level plane1 fl0): 0.954}
  (zoom plane1 city1 city0 fl5 fl6 fl1):
    success: 0.952
    effects: {(at plane1 city1): 0.993, (at plane1 city0): 0.993, (fuel-level plane1 fl5): 0.992,
      (fuel-level plane1 fl1): 0.992}
  (zoom plane1 city1 city0 fl5 fl6 fl2):
    success: 0.964
    effects: {(at plane1 city1): 0.993, (at plane1 city0): 0.993, (fuel-level plane1 fl5): 0.974,
      (fuel-level plane1 fl2): 0.974}
  (zoom plane1 city1 city0 fl5 fl6 fl3):
    success: 0.97
    effects: {(at plane1 city1): 0.984, (at plane1 city0): 0.984, (fuel-level plane1 fl5): 0.992,
      (fuel-level plane1 fl3): 0.992}
  (zoom plane1 city1 city0 fl5 fl6 fl4):
    success: 0.962
    effects: {(at plane1 city1): 0.972, (at plane1 city0): 0.972, (fuel-level plane1 fl5): 0.984,
      (fuel-level plane1 fl4): 0.984}
  (zoom plane1 city1 city0 fl5 fl6 fl5):
    success: 0.983
    effects: {(at plane1 city1): 0.962, (at plane1 city0): 0.962, (fuel-level plane1 fl5): 0.987}
  (zoom plane1 city1 city0 fl5 fl6 fl6):
    success: 0.962
    effects: {(at plane1 city1): 0.979, (at plane1 city0): 0.979, (fuel-level plane1 fl5): 0.985,
      (fuel-level plane1 fl6): 0.985}
  (zoom plane1 city1 city0 fl6 fl0 fl0):
    success: 0.978
    effects: {(at plane1 city1): 0.993, (at plane1 city0): 0.993, (fuel-level plane1 fl6): 0.955,
      (fuel-level plane1 fl0): 0.955}
  (zoom plane1 city1 city0 fl6 fl0 fl1):
    success: 0.951
    effects: {(at plane1 city1): 0.954, (at plane1 city0): 0.954, (fuel-level plane1 fl6): 0.997,
      (fuel-level plane1 fl1): 0.997}
  (zoom plane1 city1 city0 fl6 fl0 fl2):
    success: 0.976
    effects: {(at plane1 city1): 0.966, (at plane1 city0): 0.966, (fuel-level plane1 fl6): 0.967,
      (fuel-level plane1 fl2): 0.967}
  (zoom plane1 city1 city0 fl6 fl0 fl3):
    success: 0.951
    effects: {(at plane1 city1): 0.967, (at plane1 city0): 0.967, (fuel-level plane1 fl6): 0.999,
      (fuel-level plane1 fl3): 0.999}
  (zoom plane1 city1 city0 fl6 fl0 fl4):
    success: 0.95
    effects: {(at plane1 city1): 0.989, (at plane1 city0): 0.989, (fuel-level plane1 fl6): 0.998,
      (fuel-level plane1 fl4): 0.998}
  (zoom plane1 city1 city0 fl6 fl0 fl5):
    success: 0.913
    effects: {(at plane1 city1): 0.969, (at plane1 city0): 0.969, (fuel-level plane1 fl6): 0.977,
      (fuel-level plane1 fl5): 0.977}
  (zoom plane1 city1 city0 fl6 fl0 fl6):
    success: 0.906
    effects: {(at plane1 city1): 0.994, (at plane1 city0): 0.994, (fuel-level plane1 fl6): 0.981}
  (zoom plane1 city1 city0 fl6 fl1 fl0):
    success: 0.936
    effects: {(at plane1 city1): 0.975, (at plane1 city0): 0.975, (fuel-level plane1 fl6): 0.983,
      (fuel-level plane1 fl0): 0.983}
  (zoom plane1 city1 city0 fl6 fl1 fl1):
    success: 0.971
    effects: {(at plane1 city1): 0.971, (at plane1 city0): 0.971, (fuel-level plane1 fl6): 0.99,
      (fuel-level plane1 fl1): 0.99}
  (zoom plane1 city1 city0 fl6 fl1 fl2):
    success: 0.926
    effects: {(at plane1 city1): 0.96, (at plane1 city0): 0.96, (fuel-level plane1 fl6): 0.983,
      (fuel-level plane1 fl2): 0.983}
  (zoom plane1 city1 city0 fl6 fl1 fl3):
    success: 0.965
    effects: {(at plane1 city1): 0.967, (at plane1 city0): 0.967, (fuel-level plane1 fl6): 0.989,
      (fuel-level plane1 fl3): 0.989}
  (zoom plane1 city1 city0 fl6 fl1 fl4):
    success: 0.947
    effects: {(at plane1 city1): 0.961, (at plane1 city0): 0.961, (fuel-level plane1 fl6): 0.998,
      (fuel-level plane1 fl4): 0.998}
  (zoom plane1 city1 city0 fl6 fl1 fl5):
    success: 0.934
    effects: {(at plane1 city1): 0.969, (at plane1 city0): 0.969, (fuel-level plane1 fl6): 0.976,
      (fuel-level plane1 fl5): 0.976}
  (zoom plane1 city1 city0 fl6 fl1 fl6):
    success: 0.909
    effects: {(at plane1 city1): 0.988, (at plane1 city0): 0.988, (fuel-level plane1 fl6): 0.995}
  (zoom plane1 city1 city0 fl6 fl2 fl0):
    success: 0.916
    effects: {(at plane1 city1): 0.981, (at plane1 city0): 0.981, (fuel-level plane1 fl6): 0.995,
      (fuel-level plane1 fl0): 0.995}
  (zoom plane1 city1 city0 fl6 fl2 fl1):
    success: 0.902
    effects: {(at plane1 city1): 0.972, (at plane1 city0): 0.972, (fuel-level plane1 fl6): 0.997,
      (fuel-level plane1 fl1): 0.997}
  (zoom plane1 city1 city0 fl6 fl2 fl2):
    success: 0.906
    effects: {(at plane1 city1): 0.984, (at plane1 city0): 0.984, (fuel-level plane1 fl6): 0.961,
      (fuel-level plane1 fl2): 0.961}
  (zoom plane1 city1 city0 fl6 fl2 fl3):
    success: 0.924
    effects: {(at plane1 city1): 0.962, (at plane1 city0): 0.962, (fuel-level plane1 fl6): 0.999,
      (fuel-level plane1 fl3): 0.999}
  (zoom plane1 city1 city0 fl6 fl2 fl4):
    success: 0.922
    effects: {(at plane1 city1): 0.966, (at plane1 city0): 0.966, (fuel-level plane1 fl6): 0.959,
      (fuel-level plane1 fl4): 0.959}
  (zoom plane1 city1 city0 fl6 fl2 fl5):
    success: 0.911
    effects: {(at plane1 city1): 0.997, (at plane1 city0): 0.997, (fuel-level plane1 fl6): 0.971,
      (fuel-level plane1 fl5): 0.971}
  (zoom plane1 city1 city0 fl6 fl2 fl6):
    success: 0.936
    effects: {(at plane1 city1): 0.996, (at plane1 city0): 0.996, (fuel-level plane1 fl6): 0.992}
  (zoom plane1 city1 city0 fl6 fl3 fl0):
    success: 0.921
    effects: {(at plane1 city1): 0.993, (at plane1 city0): 0.993, (fuel-level plane1 fl6): 0.977,
      (fuel-level plane1 fl0): 0.977}
  (zoom plane1 city1 city0 fl6 fl3 fl1):
    success: 0.902
    effects: {(at plane1 city1): 0.98, (at plane1 city0): 0.98, (fuel-level plane1 fl6): 0.98,
      (fuel-level plane1 fl1): 0.98}
  (zoom plane1 city1 city0 fl6 fl3 fl2):
    success: 0.92
    effects: {(at plane1 city1): 0.96, (at plane1 city0): 0.96, (fuel-level plane1 fl6): 0.957,
      (fuel-level plane1 fl2): 0.957}
  (zoom plane1 city1 city0 fl6 fl3 fl3):
    success: 0.987
    effects: {(at plane1 city1): 0.97, (at plane1 city0): 0.97, (fuel-level plane1 fl6): 0.961,
      (fuel-level plane1 fl3): 0.961}
  (zoom plane1 city1 city0 fl6 fl3 fl4):
    success: 0.971
    effects: {(at plane1 city1): 0.992, (at plane1 city0): 0.992, (fuel-level plane1 fl6): 0.994,
      (fuel-level plane1 fl4): 0.994}
  (zoom plane1 city1 city0 fl6 fl3 fl5):
    success: 0.943
    effects: {(at plane1 city1): 0.95, (at plane1 city0): 0.95, (fuel-level plane1 fl6): 0.987,
      (fuel-level plane1 fl5): 0.987}
  (zoom plane1 city1 city0 fl6 fl3 fl6):
    success: 0.967
    effects: {(at plane1 city1): 0.967, (at plane1 city0): 0.967, (fuel-level plane1 fl6): 0.975}
  (zoom plane1 city1 city0 fl6 fl4 fl0):
    success: 0.9
    effects: {(at plane1 city1): 0.976, (at plane1 city0): 0.976, (fuel-level plane1 fl6): 0.968,
      (fuel-level plane1 fl0): 0.968}
  (zoom plane1 city1 city0 fl6 fl4 fl1):
    success: 0.969
    effects: {(at plane1 city1): 0.974, (at plane1 city0): 0.974, (fuel-level plane1 fl6): 0.987,
      (fuel-level plane1 fl1): 0.987}
  (zoom plane1 city1 city0 fl6 fl4 fl2):
    success: 0.917
    effects: {(at plane1 city1): 0.954, (at plane1 city0): 0.954, (fuel-level plane1 fl6): 0.958,
      (fuel-level plane1 fl2): 0.958}
  (zoom plane1 city1 city0 fl6 fl4 fl3):
    success: 0.943
    effects: {(at plane1 city1): 0.977, (at plane1 city0): 0.977, (fuel-level plane1 fl6): 0.979,
      (fuel-level plane1 fl3): 0.979}
  (zoom plane1 city1 city0 fl6 fl4 fl4):
    success: 0.946
    effects: {(at plane1 city1): 0.988, (at plane1 city0): 0.988, (fuel-level plane1 fl6): 0.955,
      (fuel-level plane1 fl4): 0.955}
  (zoom plane1 city1 city0 fl6 fl4 fl5):
    success: 0.96
    effects: {(at plane1 city1): 0.965, (at plane1 city0): 0.965, (fuel-level plane1 fl6): 0.967,
      (fuel-level plane1 fl5): 0.967}
  (zoom plane1 city1 city0 fl6 fl4 fl6):
    success: 0.986
    effects: {(at plane1 city1): 0.962, (at plane1 city0): 0.962, (fuel-level plane1 fl6): 0.998}
  (zoom plane1 city1 city0 fl6 fl5 fl0):
    success: 0.984
    effects: {(at plane1 city1): 0.954, (at plane1 city0): 0.954, (fuel-level plane1 fl6): 0.994,
      (fuel-level plane1 fl0): 0.994}
  (zoom plane1 city1 city0 fl6 fl5 fl1):
    success: 0.985
    effects: {(at plane1 city1): 0.959, (at plane1 city0): 0.959, (fuel-level plane1 fl6): 0.999,
      (fuel-level plane1 fl1): 0.999}
  (zoom plane1 city1 city0 fl6 fl5 fl2):
    success: 0.963
    effects: {(at plane1 city1): 0.992, (at plane1 city0): 0.992, (fuel-level plane1 fl6): 0.982,
      (fuel-level plane1 fl2): 0.982}
  (zoom plane1 city1 city0 fl6 fl5 fl3):
    success: 0.964
    effects: {(at plane1 city1): 0.954, (at plane1 city0): 0.954, (fuel-level plane1 fl6): 0.964,
      (fuel-level plane1 fl3): 0.964}
  (zoom plane1 city1 city0 fl6 fl5 fl4):
    success: 0.926
    effects: {(at plane1 city1): 0.96, (at plane1 city0): 0.96, (fuel-level plane1 fl6): 0.989,
      (fuel-level plane1 fl4): 0.989}
  (zoom plane1 city1 city0 fl6 fl5 fl5):
    success: 0.978
    effects: {(at plane1 city1): 0.986, (at plane1 city0): 0.986, (fuel-level plane1 fl6): 0.98,
      (fuel-level plane1 fl5): 0.98}
  (zoom plane1 city1 city0 fl6 fl5 fl6):
    success: 0.908
    effects: {(at plane1 city1): 0.987, (at plane1 city0): 0.987, (fuel-level plane1 fl6): 0.994}
  (zoom plane1 city1 city0 fl6 fl6 fl0):
    success: 0.983
    effects: {(at plane1 city1): 0.95, (at plane1 city0): 0.95, (fuel-level plane1 fl6): 0.992,
      (fuel-level plane1 fl0): 0.992}
  (zoom plane1 city1 city0 fl6 fl6 fl1):
    success: 0.92
    effects: {(at plane1 city1): 0.989, (at plane1 city0): 0.989, (fuel-level plane1 fl6): 0.951,
      (fuel-level plane1 fl1): 0.951}
  (zoom plane1 city1 city0 fl6 fl6 fl2):
    success: 0.978
    effects: {(at plane1 city1): 0.998, (at plane1 city0): 0.998, (fuel-level plane1 fl6): 0.98,
      (fuel-level plane1 fl2): 0.98}
  (zoom plane1 city1 city0 fl6 fl6 fl3):
    success: 0.988
    effects: {(at plane1 city1): 0.964, (at plane1 city0): 0.964, (fuel-level plane1 fl6): 0.985,
      (fuel-level plane1 fl3): 0.985}
  (zoom plane1 city1 city0 fl6 fl6 fl4):
    success: 0.908
    effects: {(at plane1 city1): 0.972, (at plane1 city0): 0.972, (fuel-level plane1 fl6): 0.972,
      (fuel-level plane1 fl4): 0.972}
  (zoom plane1 city1 city0 fl6 fl6 fl5):
    success: 0.928
    effects: {(at plane1 city1): 0.97, (at plane1 city0): 0.97}
  (zoom plane1 city1 city0 fl6 fl6 fl6):
    success: 0.978
    effects: {(at plane1 city1): 0.952, (at plane1 city0): 0.952, (fuel-level plane1 fl6): 0.983}
  (zoom plane1 city1 city1 fl0 fl0 fl0):
    success: 0.923
    effects: {(at plane1 city1): 0.999, (fuel-level plane1 fl0): 0.956}
  (zoom plane1 city1 city1 fl0 fl0 fl1):
    success: 0.908
    effects: {(at plane1 city1): 0.965, (fuel-level plane1 fl0): 0.957, (fuel-level plane1 fl1): 0.957}
  (zoom plane1 city1 city1 fl0 fl0 fl2):
    success: 0.954
    effects: {(at plane1 city1): 0.952}
  (zoom plane1 city1 city1 fl0 fl0 fl3):
    success: 0.908
    effects: {(at plane1 city1): 0.967, (fuel-level plane1 fl0): 0.973, (fuel-level plane1 fl3): 0.973}
  (zoom plane1 city1 city1 fl0 fl0 fl4):
    success: 0.984
    effects: {(at plane1 city1): 0.982}
  (zoom plane1 city1 city1 fl0 fl0 fl5):
    success: 0.951
    effects: {(at plane1 city1): 0.952, (fuel-level plane1 fl0): 0.994, (fuel-level plane1 fl5): 0.994}
  (zoom plane1 city1 city1 fl0 fl0 fl6):
    success: 0.911
    effects: {(at plane1 city1): 0.969, (fuel-level plane1 fl0): 0.953, (fuel-level plane1 fl6): 0.953}
  (zoom plane1 city1 city1 fl0 fl1 fl0):
    success: 0.929
    effects: {(at plane1 city1): 0.959, (fuel-level plane1 fl0): 0.975}
  (zoom plane1 city1 city1 fl0 fl1 fl1):
    success: 0.965
    effects: {(at plane1 city1): 0.965, (fuel-level plane1 fl0): 0.982, (fuel-level plane1 fl1): 0.982}
  (zoom plane1 city1 city1 fl0 fl1 fl2):
    success: 0.942
    effects: {(at plane1 city1): 0.991, (fuel-level plane1 fl0): 0.991, (fuel-level plane1 fl2): 0.991}
  (zoom plane1 city1 city1 fl0 fl1 fl3):
    success: 0.931
    effects: {(fuel-level plane1 fl0): 0.963, (fuel-level plane1 fl3): 0.963}
  (zoom plane1 city1 city1 fl0 fl1 fl4):
    success: 0.906
    effects: {(at plane1 city1): 0.96, (fuel-level plane1 fl0): 0.991, (fuel-level plane1 fl4): 0.991}
  (zoom plane1 city1 city1 fl0 fl1 fl5):
    success: 0.973
    effects: {(at plane1 city1): 0.967, (fuel-level plane1 fl0): 0.985, (fuel-level plane1 fl5): 0.985}
  (zoom plane1 city1 city1 fl0 fl1 fl6):
    success: 0.952
    effects: {(at plane1 city1): 0.966, (fuel-level plane1 fl0): 0.965, (fuel-level plane1 fl6): 0.965}
  (zoom plane1 city1 city1 fl0 fl2 fl0):
    success: 0.965
    effects: {(at plane1 city1): 0.965, (fuel-level plane1 fl0): 0.956}
  (zoom plane1 city1 city1 fl0 fl2 fl1):
    success: 0.967
    effects: {(at plane1 city1): 0.982, (fuel-level plane1 fl0): 0.989, (fuel-level plane1 fl1): 0.989}
  (zoom plane1 city1 city1 fl0 fl2 fl2):
    success: 0.963
    effects: {(at plane1 city1): 0.963, (fuel-level plane1 fl0): 0.957, (fuel-level plane1 fl2): 0.957}
  (zoom plane1 city1 city1 fl0 fl2 fl3):
    success: 0.956
    effects: {(at plane1 city1): 0.957, (fuel-level plane1 fl0): 0.97, (fuel-level plane1 fl3): 0.97}
  (zoom plane1 city1 city1 fl0 fl2 fl4):
    success: 0.909
    effects: {(at plane1 city1): 0.992, (fuel-level plane1 fl0): 0.983, (fuel-level plane1 fl4): 0.983}
  (zoom plane1 city1 city1 fl0 fl2 fl5):
    success: 0.975
    effects: {(at plane1 city1): 0.98, (fuel-level plane1 fl0): 0.981, (fuel-level plane1 fl5): 0.981}
  (zoom plane1 city1 city1 fl0 fl2 fl6):
    success: 0.949
    effects: {(at plane1 city1): 0.981, (fuel-level plane1 fl0): 0.998, (fuel-level plane1 fl6): 0.998}
  (zoom plane1 city1 city1 fl0 fl3 fl0):
    success: 0.96
    effects: {(at plane1 city1): 0.956, (fuel-level plane1 fl0): 0.953}
  (zoom plane1 city1 city1 fl0 fl3 fl1):
    success: 0.932
    effects: {(at plane1 city1): 0.998, (fuel-level plane1 fl0): 0.953, (fuel-level plane1 fl1): 0.953}
  (zoom plane1 city1 city1 fl0 fl3 fl2):
    success: 0.972
    effects: {(at plane1 city1): 0.998, (fuel-level plane1 fl0): 0.952, (fuel-level plane1 fl2): 0.952}
  (zoom plane1 city1 city1 fl0 fl3 fl3):
    success: 0.925
    effects: {(at plane1 city1): 0.979, (fuel-level plane1 fl0): 0.976, (fuel-level plane1 fl3): 0.976}
  (zoom plane1 city1 city1 fl0 fl3 fl4):
    success: 0.945
    effects: {(at plane1 city1): 0.959, (fuel-level plane1 fl0): 0.985, (fuel-level plane1 fl4): 0.985}
  (zoom plane1 city1 city1 fl0 fl3 fl5):
    success: 0.96
    effects: {(at plane1 city1): 0.975, (fuel-level plane1 fl0): 0.953, (fuel-level plane1 fl5): 0.953}
  (zoom plane1 city1 city1 fl0 fl3 fl6):
    success: 0.917
    effects: {(at plane1 city1): 0.957, (fuel-level plane1 fl0): 0.972, (fuel-level plane1 fl6): 0.972}
  (zoom plane1 city1 city1 fl0 fl4 fl0):
    success: 0.911
    effects: {(at plane1 city1): 0.994, (fuel-level plane1 fl0): 0.964}
  (zoom plane1 city1 city1 fl0 fl4 fl1):
    success: 0.962
    effects: {(fuel-level plane1 fl0): 0.955, (fuel-level plane1 fl1): 0.955}
  (zoom plane1 city1 city1 fl0 fl4 fl2):
    success: 0.987
    effects: {(at plane1 city1): 0.966, (fuel-level plane1 fl0): 0.975, (fuel-level plane1 fl2): 0.975}
  (zoom plane1 city1 city1 fl0 fl4 fl3):
    success: 0.952
    effects: {(at plane1 city1): 0.992, (fuel-level plane1 fl0): 0.951, (fuel-level plane1 fl3): 0.951}
  (zoom plane1 city1 city1 fl0 fl4 fl4):
    success: 0.944
    effects: {(at plane1 city1): 0.982}
  (zoom plane1 city1 city1 fl0 fl4 fl5):
    success: 0.973
    effects: {(at plane1 city1): 0.992, (fuel-level plane1 fl0): 0.977, (fuel-level plane1 fl5): 0.977}
  (zoom plane1 city1 city1 fl0 fl4 fl6):
    success: 0.94
    effects: {(at plane1 city1): 0.985, (fuel-level plane1 fl0): 0.972, (fuel-level plane1 fl6): 0.972}
  (zoom plane1 city1 city1 fl0 fl5 fl0):
    success: 0.952
    effects: {(at plane1 city1): 0.99, (fuel-level plane1 fl0): 0.982}
  (zoom plane1 city1 city1 fl0 fl5 fl1):
    success: 0.931
    effects: {(at plane1 city1): 0.983, (fuel-level plane1 fl0): 0.966, (fuel-level plane1 fl1): 0.966}
  (zoom plane1 city1 city1 fl0 fl5 fl2):
    success: 0.923
    effects: {(at plane1 city1): 0.995, (fuel-level plane1 fl0): 0.951, (fuel-level plane1 fl2): 0.951}
  (zoom plane1 city1 city1 fl0 fl5 fl3):
    success: 0.929
    effects: {(at plane1 city1): 0.971, (fuel-level plane1 fl0): 0.964, (fuel-level plane1 fl3): 0.964}
  (zoom plane1 city1 city1 fl0 fl5 fl4):
    success: 0.911
    effects: {(at plane1 city1): 0.993, (fuel-level plane1 fl0): 0.976, (fuel-level plane1 fl4): 0.976}
  (zoom plane1 city1 city1 fl0 fl5 fl5):
    success: 0.962
    effects: {(at plane1 city1): 0.982}
  (zoom plane1 city1 city1 fl0 fl5 fl6):
    success: 0.949
    effects: {(at plane1 city1): 0.98, (fuel-level plane1 fl0): 0.984, (fuel-level plane1 fl6): 0.984}
  (zoom plane1 city1 city1 fl0 fl6 fl0):
    success: 0.937
    effects: {(at plane1 city1): 0.998, (fuel-level plane1 fl0): 0.985}
  (zoom plane1 city1 city1 fl0 fl6 fl1):
    success: 0.953
    effects: {(at plane1 city1): 0.995, (fuel-level plane1 fl0): 0.956, (fuel-level plane1 fl1): 0.956}
  (zoom plane1 city1 city1 fl0 fl6 fl2):
    success: 0.982
    effects: {(at plane1 city1): 0.99, (fuel-level plane1 fl0): 0.989, (fuel-level plane1 fl2): 0.989}
  (zoom plane1 city1 city1 fl0 fl6 fl3):
    success: 0.916
    effects: {(at plane1 city1): 0.998, (fuel-level plane1 fl0): 0.998, (fuel-level plane1 fl3): 0.998}
  (zoom plane1 city1 city1 fl0 fl6 fl4):
    success: 0.973
    effects: {(at plane1 city1): 0.969, (fuel-level plane1 fl0): 0.957, (fuel-level plane1 fl4): 0.957}
  (zoom plane1 city1 city1 fl0 fl6 fl5):
    success: 0.911
    effects: {(at plane1 city1): 0.986, (fuel-level plane1 fl0): 0.985, (fuel-level plane1 fl5): 0.985}
  (zoom plane1 city1 city1 fl0 fl6 fl6):
    success: 0.951
    effects: {(at plane1 city1): 0.988, (fuel-level plane1 fl0): 0.977, (fuel-level plane1 fl6): 0.977}
  (zoom plane1 city1 city1 fl1 fl0 fl0):
    success: 0.943
    effects: {(at plane1 city1): 0.999, (fuel-level plane1 fl1): 0.972, (fuel-level plane1 fl0): 0.972}
  (zoom plane1 city1 city1 fl1 fl0 fl1):
    success: 0.974
    effects: {(at plane1 city1): 0.953, (fuel-level plane1 fl1): 0.96}
  (zoom plane1 city1 city1 fl1 fl0 fl2):
    success: 0.966
    effects: {(at plane1 city1): 0.989, (fuel-level plane1 fl1): 0.975, (fuel-level plane1 fl2): 0.975}
  (zoom plane1 city1 city1 fl1 fl0 fl3):
    success: 0.983
    effects: {(at plane1 city1): 0.998, (fuel-level plane1 fl1): 0.988, (fuel-level plane1 fl3): 0.988}
  (zoom plane1 city1 city1 fl1 fl0 fl4):
    success: 0.927
    effects: {(at plane1 city1): 0.985, (fuel-level plane1 fl1): 0.955, (fuel-level plane1 fl4): 0.955}
  (zoom plane1 city1 city1 fl1 fl0 fl5):
    success: 0.963
    effects: {(at plane1 city1): 0.983, (fuel-level plane1 fl1): 0.969, (fuel-level plane1 fl5): 0.969}
  (zoom plane1 city1 city1 fl1 fl0 fl6):
    success: 0.965
    effects: {(at plane1 city1): 0.99, (fuel-level plane1 fl1): 0.999, (fuel-level plane1 fl6): 0.999}
  (zoom plane1 city1 city1 fl1 fl1 fl0):
    success: 0.963
    effects: {(at plane1 city1): 0.953, (fuel-level plane1 fl1): 0.998, (fuel-level plane1 fl0): 0.998}
  (zoom plane1 city1 city1 fl1 fl1 fl1):
    success: 0.97
    effects: {(at plane1 city1): 0.964, (fuel-level plane1 fl1): 0.997}
  (zoom plane1 city1 city1 fl1 fl1 fl2):
    success: 0.95
    effects: {(at plane1 city1): 0.995, (fuel-level plane1 fl1): 0.986, (fuel-level plane1 fl2): 0.986}
  (zoom plane1 city1 city1 fl1 fl1 fl3):
    success: 0.91
    effects: {(at plane1 city1): 0.972, (fuel-level plane1 fl1): 0.99, (fuel-level plane1 fl3): 0.99}
  (zoom plane1 city1 city1 fl1 fl1 fl4):
    success: 0.979
    effects: {(at plane1 city1): 0.988, (fuel-level plane1 fl1): 0.964, (fuel-level plane1 fl4): 0.964}
  (zoom plane1 city1 city1 fl1 fl1 fl5):
    success: 0.946
    effects: {(at plane1 city1): 0.977, (fuel-level plane1 fl1): 0.983, (fuel-level plane1 fl5): 0.983}
  (zoom plane1 city1 city1 fl1 fl1 fl6):
    success: 0.946
    effects: {(at plane1 city1): 0.997, (fuel-level plane1 fl1): 0.976, (fuel-level plane1 fl6): 0.976}
  (zoom plane1 city1 city1 fl1 fl2 fl0):
    success: 0.943
    effects: {(at plane1 city1): 0.995, (fuel-level plane1 fl1): 0.972, (fuel-level plane1 fl0): 0.972}
  (zoom plane1 city1 city1 fl1 fl2 fl1):
    success: 0.951
    effects: {(at plane1 city1): 0.969, (fuel-level plane1 fl1): 0.951}
  (zoom plane1 city1 city1 fl1 fl2 fl2):
    success: 0.988
    effects: {(at plane1 city1): 0.956, (fuel-level plane1 fl1): 0.967, (fuel-level plane1 fl2): 0.967}
  (zoom plane1 city1 city1 fl1 fl2 fl3):
    success: 0.944
    effects: {(at plane1 city1): 0.998, (fuel-level plane1 fl1): 0.992, (fuel-level plane1 fl3): 0.992}
  (zoom plane1 city1 city1 fl1 fl2 fl4):
    success: 0.967
    effects: {(at plane1 city1): 0.996, (fuel-level plane1 fl1): 0.989, (fuel-level plane1 fl4): 0.989}
  (zoom plane1 city1 city1 fl1 fl2 fl5):
    success: 0.919
    effects: {(at plane1 city1): 0.958, (fuel-level plane1 fl1): 0.973, (fuel-level plane1 fl5): 0.973}
  (zoom plane1 city1 city1 fl1 fl2 fl6):
    success: 0.936
    effects: {(at plane1 city1): 0.995, (fuel-level plane1 fl1): 0.986, (fuel-level plane1 fl6): 0.986}
  (zoom plane1 city1 city1 fl1 fl3 fl0):
    success: 0.91
    effects: {(at plane1 city1): 0.997, (fuel-level plane1 fl1): 0.999, (fuel-level plane1 fl0): 0.999}
  (zoom plane1 city1 city1 fl1 fl3 fl1):
    success: 0.98
    effects: {(at plane1 city1): 0.993, (fuel-level plane1 fl1): 0.977}
  (zoom plane1 city1 city1 fl1 fl3 fl2):
    success: 0.963
    effects: {(at plane1 city1): 0.963, (fuel-level plane1 fl1): 0.978, (fuel-level plane1 fl2): 0.978}
  (zoom plane1 city1 city1 fl1 fl3 fl3):
    success: 0.948
    effects: {(at plane1 city1): 0.955, (fuel-level plane1 fl1): 0.983, (fuel-level plane1 fl3): 0.983}
  (zoom plane1 city1 city1 fl1 fl3 fl4):
    success: 0.97
    effects: {(at plane1 city1): 0.98, (fuel-level plane1 fl1): 0.992, (fuel-level plane1 fl4): 0.992}
  (zoom plane1 city1 city1 fl1 fl3 fl5):
    success: 0.909
    effects: {(at plane1 city1): 0.988, (fuel-level plane1 fl1): 0.955, (fuel-level plane1 fl5): 0.955}
  (zoom plane1 city1 city1 fl1 fl3 fl6):
    success: 0.96
    effects: {(at plane1 city1): 0.977, (fuel-level plane1 fl1): 0.984, (fuel-level plane1 fl6): 0.984}
  (zoom plane1 city1 city1 fl1 fl4 fl0):
    success: 0.922
    effects: {(at plane1 city1): 0.971, (fuel-level plane1 fl1): 0.98, (fuel-level plane1 fl0): 0.98}
  (zoom plane1 city1 city1 fl1 fl4 fl1):
    success: 0.931
    effects: {(at plane1 city1): 0.984, (fuel-level plane1 fl1): 0.973}
  (zoom plane1 city1 city1 fl1 fl4 fl2):
    success: 0.902
    effects: {(at plane1 city1): 0.97, (fuel-level plane1 fl1): 0.979, (fuel-level plane1 fl2): 0.979}
  (zoom plane1 city1 city1 fl1 fl4 fl3):
    success: 0.989
    effects: {(at plane1 city1): 0.994, (fuel-level plane1 fl1): 0.998, (fuel-level plane1 fl3): 0.998}
  (zoom plane1 city1 city1 fl1 fl4 fl4):
    success: 0.943
    effects: {(at plane1 city1): 0.977, (fuel-level plane1 fl1): 0.996, (fuel-level plane1 fl4): 0.996}
  (zoom plane1 city1 city1 fl1 fl4 fl5):
    success: 0.943
    effects: {(at plane1 city1): 0.975, (fuel-level plane1 fl1): 0.958, (fuel-level plane1 fl5): 0.958}
  (zoom plane1 city1 city1 fl1 fl4 fl6):
    success: 0.967
    effects: {(at plane1 city1): 0.966, (fuel-level plane1 fl1): 0.957, (fuel-level plane1 fl6): 0.957}
  (zoom plane1 city1 city1 fl1 fl5 fl0):
    success: 0.905
    effects: {(at plane1 city1): 0.965, (fuel-level plane1 fl1): 0.991, (fuel-level plane1 fl0): 0.991}
  (zoom plane1 city1 city1 fl1 fl5 fl1):
    success: 0.982
    effects: {(at plane1 city1): 0.955, (fuel-level plane1 fl1): 0.962}
  (zoom plane1 city1 city1 fl1 fl5 fl2):
    success: 0.972
    effects: {(at plane1 city1): 0.964, (fuel-level plane1 fl1): 0.976, (fuel-level plane1 fl2): 0.976}
  (zoom plane1 city1 city1 fl1 fl5 fl3):
    success: 0.941
    effects: {(at plane1 city1): 0.963, (fuel-level plane1 fl1): 0.973, (fuel-level plane1 fl3): 0.973}
  (zoom plane1 city1 city1 fl1 fl5 fl4):
    success: 0.977
    effects: {(fuel-level plane1 fl1): 0.959, (fuel-level plane1 fl4): 0.959}
  (zoom plane1 city1 city1 fl1 fl5 fl5):
    success: 0.925
    effects: {(fuel-level plane1 fl1): 0.995, (fuel-level plane1 fl5): 0.995}
  (zoom plane1 city1 city1 fl1 fl5 fl6):
    success: 0.955
    effects: {(at plane1 city1): 0.987}
  (zoom plane1 city1 city1 fl1 fl6 fl0):
    success: 0.971
    effects: {(at plane1 city1): 0.96, (fuel-level plane1 fl1): 0.965, (fuel-level plane1 fl0): 0.965}
  (zoom plane1 city1 city1 fl1 fl6 fl1):
    success: 0.919
    effects: {(at plane1 city1): 0.997, (fuel-level plane1 fl1): 0.991}
  (zoom plane1 city1 city1 fl1 fl6 fl2):
    success: 0.946
    effects: {(at plane1 city1): 0.961, (fuel-level plane1 fl1): 0.979, (fuel-level plane1 fl2): 0.979}
  (zoom plane1 city1 city1 fl1 fl6 fl3):
    success: 0.907
    effects: {(at plane1 city1): 0.979, (fuel-level plane1 fl1): 0.983, (fuel-level plane1 fl3): 0.983}
  (zoom plane1 city1 city1 fl1 fl6 fl4):
    success: 0.971
    effects: {(at plane1 city1): 0.995, (fuel-level plane1 fl1): 0.999, (fuel-level plane1 fl4): 0.999}
  (zoom plane1 city1 city1 fl1 fl6 fl5):
    success: 0.953
    effects: {(at plane1 city1): 0.968, (fuel-level plane1 fl1): 0.981, (fuel-level plane1 fl5): 0.981}
  (zoom plane1 city1 city1 fl1 fl6 fl6):
    success: 0.908
    effects: {(at plane1 city1): 0.972, (fuel-level plane1 fl1): 0.971, (fuel-level plane1 fl6): 0.971}
  (zoom plane1 city1 city1 fl2 fl0 fl0):
    success: 0.91
    effects: {(at plane1 city1): 0.953, (fuel-level plane1 fl2): 0.953, (fuel-level plane1 fl0): 0.953}
  (zoom plane1 city1 city1 fl2 fl0 fl1):
    success: 0.945
    effects: {(at plane1 city1): 0.977, (fuel-level plane1 fl2): 0.958, (fuel-level plane1 fl1): 0.958}
  (zoom plane1 city1 city1 fl2 fl0 fl2):
    success: 0.913
    effects: {(at plane1 city1): 0.992, (fuel-level plane1 fl2): 0.964}
  (zoom plane1 city1 city1 fl2 fl0 fl3):
    success: 0.978
    effects: {(at plane1 city1): 0.995, (fuel-level plane1 fl2): 0.976, (fuel-level plane1 fl3): 0.976}
  (zoom plane1 city1 city1 fl2 fl0 fl4):
    success: 0.957
    effects: {(at plane1 city1): 0.957, (fuel-level plane1 fl2): 0.975, (fuel-level plane1 fl4): 0.975}
  (zoom plane1 city1 city1 fl2 fl0 fl5):
    success: 0.98
    effects: {(at plane1 city1): 0.979, (fuel-level plane1 fl2): 0.984, (fuel-level plane1 fl5): 0.984}
  (zoom plane1 city1 city1 fl2 fl0 fl6):
    success: 0.91
    effects: {(at plane1 city1): 0.991, (fuel-level plane1 fl2): 0.988, (fuel-level plane1 fl6): 0.988}
  (zoom plane1 city1 city1 fl2 fl1 fl0):
    success: 0.916
    effects: {(at plane1 city1): 0.978, (fuel-level plane1 fl2): 0.986, (fuel-level plane1 fl0): 0.986}
  (zoom plane1 city1 city1 fl2 fl1 fl1):
    success: 0.928
    effects: {(at plane1 city1): 0.982, (fuel-level plane1 fl2): 0.979, (fuel-level plane1 fl1): 0.979}
  (zoom plane1 city1 city1 fl2 fl1 fl2):
    success: 0.989
    effects: {(at plane1 city1): 0.974, (fuel-level plane1 fl2): 0.983}
  (zoom plane1 city1 city1 fl2 fl1 fl3):
    success: 0.987
    effects: {(at plane1 city1): 0.968, (fuel-level plane1 fl2): 0.987, (fuel-level plane1 fl3): 0.987}
  (zoom plane1 city1 city1 fl2 fl1 fl4):
    success: 0.93
    effects: {(at plane1 city1): 0.985, (fuel-level plane1 fl2): 0.963, (fuel-level plane1 fl4): 0.963}
  (zoom plane1 city1 city1 fl2 fl1 fl5):
    success: 0.988
    effects: {(at plane1 city1): 0.954, (fuel-level plane1 fl2): 0.969, (fuel-level plane1 fl5): 0.969}
  (zoom plane1 city1 city1 fl2 fl1 fl6):
    success: 0.973
    effects: {(at plane1 city1): 0.972, (fuel-level plane1 fl2): 0.967, (fuel-level plane1 fl6): 0.967}
  (zoom plane1 city1 city1 fl2 fl2 fl0):
    success: 0.958
    effects: {(at plane1 city1): 0.976, (fuel-level plane1 fl2): 0.951, (fuel-level plane1 fl0): 0.951}
  (zoom plane1 city1 city1 fl2 fl2 fl1):
    success: 0.91
    effects: {(at plane1 city1): 0.957, (fuel-level plane1 fl2): 0.988, (fuel-level plane1 fl1): 0.988}
  (zoom plane1 city1 city1 fl2 fl2 fl2):
    success: 0.968
    effects: {(at plane1 city1): 0.971, (fuel-level plane1 fl2): 0.987}
  (zoom plane1 city1 city1 fl2 fl2 fl3):
    success: 0.93
    effects: {(at plane1 city1): 0.977, (fuel-level plane1 fl2): 0.994, (fuel-level plane1 fl3): 0.994}
  (zoom plane1 city1 city1 fl2 fl2 fl4):
    success: 0.972
    effects: {(at plane1 city1): 0.969, (fuel-level plane1 fl2): 0.987, (fuel-level plane1 fl4): 0.987}
  (zoom plane1 city1 city1 fl2 fl2 fl5):
    success: 0.987
    effects: {(at plane1 city1): 0.968, (fuel-level plane1 fl2): 0.981, (fuel-level plane1 fl5): 0.981}
  (zoom plane1 city1 city1 fl2 fl2 fl6):
    success: 0.906
    effects: {(at plane1 city1): 0.97, (fuel-level plane1 fl2): 0.969, (fuel-level plane1 fl6): 0.969}
  (zoom plane1 city1 city1 fl2 fl3 fl0):
    success: 0.942
    effects: {(at plane1 city1): 0.961, (fuel-level plane1 fl2): 0.979, (fuel-level plane1 fl0): 0.979}
  (zoom plane1 city1 city1 fl2 fl3 fl1):
    success: 0.907
    effects: {(at plane1 city1): 0.98, (fuel-level plane1 fl2): 0.966, (fuel-level plane1 fl1): 0.966}
  (zoom plane1 city1 city1 fl2 fl3 fl2):
    success: 0.978
    effects: {(at plane1 city1): 0.99, (fuel-level plane1 fl2): 0.965}
  (zoom plane1 city1 city1 fl2 fl3 fl3):
    success: 0.901
    effects: {(at plane1 city1): 0.981, (fuel-level plane1 fl2): 0.957, (fuel-level plane1 fl3): 0.957}
  (zoom plane1 city1 city1 fl2 fl3 fl4):
    success: 0.97
    effects: {(at plane1 city1): 0.977, (fuel-level plane1 fl2): 0.985, (fuel-level plane1 fl4): 0.985}
  (zoom plane1 city1 city1 fl2 fl3 fl5):
    success: 0.901
    effects: {(at plane1 city1): 0.98, (fuel-level plane1 fl2): 0.975, (fuel-level plane1 fl5): 0.975}
  (zoom plane1 city1 city1 fl2 fl3 fl6):
    success: 0.916
    effects: {(at plane1 city1): 0.992, (fuel-level plane1 fl2): 0.966, (fuel-level plane1 fl6): 0.966}
  (zoom plane1 city1 city1 fl2 fl4 fl0):
    success: 0.952
    effects: {(at plane1 city1): 0.975, (fuel-level plane1 fl2): 0.991, (fuel-level plane1 fl0): 0.991}
  (zoom plane1 city1 city1 fl2 fl4 fl1):
    success: 0.91
    effects: {(at plane1 city1): 0.994, (fuel-level plane1 fl2): 0.973, (fuel-level plane1 fl1): 0.973}
  (zoom plane1 city1 city1 fl2 fl4 fl2):
    success: 0.981
    effects: {(at plane1 city1): 0.96, (fuel-level plane1 fl2): 0.959}
  (zoom plane1 city1 city1 fl2 fl4 fl3):
    success: 0.968
    effects: {(at plane1 city1): 0.955, (fuel-level plane1 fl2): 0.981, (fuel-level plane1 fl3): 0.981}
  (zoom plane1 city1 city1 fl2 fl4 fl4):
    success: 0.914
    effects: {(at plane1 city1): 0.971, (fuel-level plane1 fl2): 0.958, (fuel-level plane1 fl4): 0.958}
  (zoom plane1 city1 city1 fl2 fl4 fl5):
    success: 0.974
    effects: {(at plane1 city1): 0.982, (fuel-level plane1 fl2): 0.968, (fuel-level plane1 fl5): 0.968}
  (zoom plane1 city1 city1 fl2 fl4 fl6):
    success: 0.937
    effects: {(at plane1 city1): 0.962, (fuel-level plane1 fl2): 0.973, (fuel-level plane1 fl6): 0.973}
  (zoom plane1 city1 city1 fl2 fl5 fl0):
    success: 0.953
    effects: {(at plane1 city1): 0.98, (fuel-level plane1 fl2): 0.996, (fuel-level plane1 fl0): 0.996}
  (zoom plane1 city1 city1 fl2 fl5 fl1):
    success: 0.933
    effects: {(at plane1 city1): 0.963, (fuel-level plane1 fl2): 0.95, (fuel-level plane1 fl1): 0.95}
  (zoom plane1 city1 city1 fl2 fl5 fl2):
    success: 0.945
    effects: {(at plane1 city1): 0.984, (fuel-level plane1 fl2): 0.987}
  (zoom plane1 city1 city1 fl2 fl5 fl3):
    success: 0.901
    effects: {(at plane1 city1): 0.989, (fuel-level plane1 fl2): 0.959, (fuel-level plane1 fl3): 0.959}
  (zoom plane1 city1 city1 fl2 fl5 fl4):
    success: 0.93
    effects: {(at plane1 city1): 0.953, (fuel-level plane1 fl2): 0.959, (fuel-level plane1 fl4): 0.959}
  (zoom plane1 city1 city1 fl2 fl5 fl5):
    success: 0.932
    effects: {(at plane1 city1): 0.998, (fuel-level plane1 fl2): 0.955, (fuel-level plane1 fl5): 0.955}
  (zoom plane1 city1 city1 fl2 fl5 fl6):
    success: 0.946
    effects: {(at plane1 city1): 0.976, (fuel-level plane1 fl2): 0.997, (fuel-level plane1 fl6): 0.997}
  (zoom plane1 city1 city1 fl2 fl6 fl0):
    success: 0.954
    effects: {(at plane1 city1): 0.956, (fuel-level plane1 fl2): 0.957, (fuel-level plane1 fl0): 0.957}
  (zoom plane1 city1 city1 fl2 fl6 fl1):
    success: 0.91
    effects: {(at plane1 city1): 0.965, (fuel-level plane1 fl2): 0.981, (fuel-level plane1 fl1): 0.981}
  (zoom plane1 city1 city1 fl2 fl6 fl2):
    success: 0.947
    effects: {(at plane1 city1): 0.954, (fuel-level plane1 fl2): 0.97}
  (zoom plane1 city1 city1 fl2 fl6 fl3):
    success: 0.982
    effects: {(at plane1 city1): 0.98, (fuel-level plane1 fl2): 0.981, (fuel-level plane1 fl3): 0.981}
  (zoom plane1 city1 city1 fl2 fl6 fl4):
    success: 0.915
    effects: {(at plane1 city1): 0.982, (fuel-level plane1 fl2): 0.954, (fuel-level plane1 fl4): 0.954}
  (zoom plane1 city1 city1 fl2 fl6 fl5):
    success: 0.955
    effects: {(at plane1 city1): 0.969, (fuel-level plane1 fl2): 0.984, (fuel-level plane1 fl5): 0.984}
  (zoom plane1 city1 city1 fl2 fl6 fl6):
    success: 0.916
    effects: {(at plane1 city1): 0.989, (fuel-level plane1 fl2): 0.953, (fuel-level plane1 fl6): 0.953}
  (zoom plane1 city1 city1 fl3 fl0 fl0):
    success: 0.905
    effects: {(at plane1 city1): 0.964, (fuel-level plane1 fl3): 0.993, (fuel-level plane1 fl0): 0.993}
  (zoom plane1 city1 city1 fl3 fl0 fl1):
    success: 0.941
    effects: {(at plane1 city1): 0.963, (fuel-level plane1 fl3): 0.99, (fuel-level plane1 fl1): 0.99}
  (zoom plane1 city1 city1 fl3 fl0 fl2):
    success: 0.914
    effects: {(at plane1 city1): 0.956, (fuel-level plane1 fl3): 0.958, (fuel-level plane1 fl2): 0.958}
  (zoom plane1 city1 city1 fl3 fl0 fl3):
    success: 0.914
    effects: {(at plane1 city1): 0.984, (fuel-level plane1 fl3): 0.966}
  (zoom plane1 city1 city1 fl3 fl0 fl4):
    success: 0.946
    effects: {(at plane1 city1): 0.957, (fuel-level plane1 fl3): 0.988, (fuel-level plane1 fl4): 0.988}
  (zoom plane1 city1 city1 fl3 fl0 fl5):
    success: 0.944
    effects: {(at plane1 city1): 0.962, (fuel-level plane1 fl3): 0.995, (fuel-level plane1 fl5): 0.995}
  (zoom plane1 city1 city1 fl3 fl0 fl6):
    success: 0.97
    effects: {(at plane1 city1): 0.953, (fuel-level plane1 fl3): 0.987, (fuel-level plane1 fl6): 0.987}
  (zoom plane1 city1 city1 fl3 fl1 fl0):
    success: 0.925
    effects: {(at plane1 city1): 0.985, (fuel-level plane1 fl3): 0.966, (fuel-level plane1 fl0): 0.966}
  (zoom plane1 city1 city1 fl3 fl1 fl1):
    success: 0.98
    effects: {(at plane1 city1): 0.966, (fuel-level plane1 fl3): 0.973, (fuel-level plane1 fl1): 0.973}
  (zoom plane1 city1 city1 fl3 fl1 fl2):
    success: 0.953
    effects: {(at plane1 city1): 0.987, (fuel-level plane1 fl3): 0.995, (fuel-level plane1 fl2): 0.995}
  (zoom plane1 city1 city1 fl3 fl1 fl3):
    success: 0.988
    effects: {(at plane1 city1): 0.991, (fuel-level plane1 fl3): 0.977}
  (zoom plane1 city1 city1 fl3 fl1 fl4):
    success: 0.959
    effects: {(at plane1 city1): 0.971, (fuel-level plane1 fl3): 0.966, (fuel-level plane1 fl4): 0.966}
  (zoom plane1 city1 city1 fl3 fl1 fl5):
    success: 0.987
    effects: {(at plane1 city1): 0.97, (fuel-level plane1 fl3): 0.998, (fuel-level plane1 fl5): 0.998}
  (zoom plane1 city1 city1 fl3 fl1 fl6):
    success: 0.968
    effects: {(at plane1 city1): 0.972, (fuel-level plane1 fl3): 0.967, (fuel-level plane1 fl6): 0.967}
  (zoom plane1 city1 city1 fl3 fl2 fl0):
    success: 0.943
    effects: {(at plane1 city1): 0.99, (fuel-level plane1 fl3): 0.956, (fuel-level plane1 fl0): 0.956}
  (zoom plane1 city1 city1 fl3 fl2 fl1):
    success: 0.956
    effects: {(at plane1 city1): 0.956, (fuel-level plane1 fl3): 0.987, (fuel-level plane1 fl1): 0.987}
  (zoom plane1 city1 city1 fl3 fl2 fl2):
    success: 0.905
    effects: {(at plane1 city1): 0.952, (fuel-level plane1 fl3): 0.985, (fuel-level plane1 fl2): 0.985}
  (zoom plane1 city1 city1 fl3 fl2 fl3):
    success: 0.922
    effects: {(at plane1 city1): 0.956, (fuel-level plane1 fl3): 0.967}
  (zoom plane1 city1 city1 fl3 fl2 fl4):
    success: 0.902
    effects: {(at plane1 city1): 0.978, (fuel-level plane1 fl3): 0.998, (fuel-level plane1 fl4): 0.998}
  (zoom plane1 city1 city1 fl3 fl2 fl5):
    success: 0.931
    effects: {(at plane1 city1): 0.972, (fuel-level plane1 fl3): 0.987, (fuel-level plane1 fl5): 0.987}
  (zoom plane1 city1 city1 fl3 fl2 fl6):
    success: 0.907
    effects: {(at plane1 city1): 0.966, (fuel-level plane1 fl3): 0.951, (fuel-level plane1 fl6): 0.951}
  (zoom plane1 city1 city1 fl3 fl3 fl0):
    success: 0.972
    effects: {(at plane1 city1): 0.992, (fuel-level plane1 fl3): 0.998, (fuel-level plane1 fl0): 0.998}
  (zoom plane1 city1 city1 fl3 fl3 fl1):
    success: 0.97
    effects: {(at plane1 city1): 0.962, (fuel-level plane1 fl3): 0.963, (fuel-level plane1 fl1): 0.963}
  (zoom plane1 city1 city1 fl3 fl3 fl2):
    success: 0.918
    effects: {(at plane1 city1): 0.959, (fuel-level plane1 fl3): 0.98, (fuel-level plane1 fl2): 0.98}
  (zoom plane1 city1 city1 fl3 fl3 fl3):
    success: 0.933
    effects: {(at plane1 city1): 0.991, (fuel-level plane1 fl3): 0.988}
  (zoom plane1 city1 city1 fl3 fl3 fl4):
    success: 0.905
    effects: {(at plane1 city1): 0.967, (fuel-level plane1 fl3): 0.961, (fuel-level plane1 fl4): 0.961}
  (zoom plane1 city1 city1 fl3 fl3 fl5):
    success: 0.925
    effects: {(at plane1 city1): 0.985, (fuel-level plane1 fl3): 0.99, (fuel-level plane1 fl5): 0.99}
  (zoom plane1 city1 city1 fl3 fl3 fl6):
    success: 0.948
    effects: {(at plane1 city1): 0.959, (fuel-level plane1 fl3): 0.975, (fuel-level plane1 fl6): 0.975}
  (zoom plane1 city1 city1 fl3 fl4 fl0):
    success: 0.933
    effects: {(at plane1 city1): 0.99, (fuel-level plane1 fl3): 0.985, (fuel-level plane1 fl0): 0.985}
  (zoom plane1 city1 city1 fl3 fl4 fl1):
    success: 0.956
    effects: {(at plane1 city1): 0.966, (fuel-level plane1 fl3): 0.992, (fuel-level plane1 fl1): 0.992}
  (zoom plane1 city1 city1 fl3 fl4 fl2):
    success: 0.928
    effects: {(at plane1 city1): 0.984, (fuel-level plane1 fl3): 0.988, (fuel-level plane1 fl2): 0.988}
  (zoom plane1 city1 city1 fl3 fl4 fl3):
    success: 0.989
    effects: {(at plane1 city1): 0.991, (fuel-level plane1 fl3): 0.987}
  (zoom plane1 city1 city1 fl3 fl4 fl4):
    success: 0.949
    effects: {(at plane1 city1): 0.984, (fuel-level plane1 fl3): 0.964, (fuel-level plane1 fl4): 0.964}
  (zoom plane1 city1 city1 fl3 fl4 fl5):
    success: 0.95
    effects: {(at plane1 city1): 0.97, (fuel-level plane1 fl3): 0.958, (fuel-level plane1 fl5): 0.958}
  (zoom plane1 city1 city1 fl3 fl4 fl6):
    success: 0.934
    effects: {(at plane1 city1): 0.988, (fuel-level plane1 fl3): 0.975, (fuel-level plane1 fl6): 0.975}
  (zoom plane1 city1 city1 fl3 fl5 fl0):
    success: 0.928
    effects: {(at plane1 city1): 0.956, (fuel-level plane1 fl3): 0.972, (fuel-level plane1 fl0): 0.972}
  (zoom plane1 city1 city1 fl3 fl5 fl1):
    success: 0.915
    effects: {(at plane1 city1): 0.955, (fuel-level plane1 fl3): 0.994, (fuel-level plane1 fl1): 0.994}
  (zoom plane1 city1 city1 fl3 fl5 fl2):
    success: 0.942
    effects: {(at plane1 city1): 0.983, (fuel-level plane1 fl3): 0.968, (fuel-level plane1 fl2): 0.968}
  (zoom plane1 city1 city1 fl3 fl5 fl3):
    success: 0.939
    effects: {(at plane1 city1): 0.952, (fuel-level plane1 fl3): 0.981}
  (zoom plane1 city1 city1 fl3 fl5 fl4):
    success: 0.918
    effects: {(at plane1 city1): 0.954, (fuel-level plane1 fl3): 0.95, (fuel-level plane1 fl4): 0.95}
  (zoom plane1 city1 city1 fl3 fl5 fl5):
    success: 0.97
    effects: {(at plane1 city1): 0.986, (fuel-level plane1 fl3): 0.968, (fuel-level plane1 fl5): 0.968}
  (zoom plane1 city1 city1 fl3 fl5 fl6):
    success: 0.948
    effects: {(at plane1 city1): 0.988, (fuel-level plane1 fl3): 0.987, (fuel-level plane1 fl6): 0.987}
  (zoom plane1 city1 city1 fl3 fl6 fl0):
    success: 0.953
    effects: {(at plane1 city1): 0.974, (fuel-level plane1 fl3): 0.983, (fuel-level plane1 fl0): 0.983}
  (zoom plane1 city1 city1 fl3 fl6 fl1):
    success: 0.907
    effects: {(at plane1 city1): 0.995, (fuel-level plane1 fl3): 0.977, (fuel-level plane1 fl1): 0.977}
  (zoom plane1 city1 city1 fl3 fl6 fl2):
    success: 0.958
    effects: {(at plane1 city1): 0.951, (fuel-level plane1 fl3): 0.959, (fuel-level plane1 fl2): 0.959}
  (zoom plane1 city1 city1 fl3 fl6 fl3):
    success: 0.97
    effects: {(at plane1 city1): 0.955, (fuel-level plane1 fl3): 0.997}
  (zoom plane1 city1 city1 fl3 fl6 fl4):
    success: 0.901
    effects: {(at plane1 city1): 0.972, (fuel-level plane1 fl3): 0.962, (fuel-level plane1 fl4): 0.962}
  (zoom plane1 city1 city1 fl3 fl6 fl5):
    success: 0.967
    effects: {(at plane1 city1): 0.981, (fuel-level plane1 fl3): 0.964, (fuel-level plane1 fl5): 0.964}
  (zoom plane1 city1 city1 fl3 fl6 fl6):
    success: 0.936
    effects: {(at plane1 city1): 0.972, (fuel-level plane1 fl3): 0.962, (fuel-level plane1 fl6): 0.962}
  (zoom plane1 city1 city1 fl4 fl0 fl0):
    success: 0.969
    effects: {(at plane1 city1): 0.985, (fuel-level plane1 fl4): 0.997, (fuel-level plane1 fl0): 0.997}
  (zoom plane1 city1 city1 fl4 fl0 fl1):
    success: 0.957
    effects: {(at plane1 city1): 0.996, (fuel-level plane1 fl4): 0.995, (fuel-level plane1 fl1): 0.995}
  (zoom plane1 city1 city1 fl4 fl0 fl2):
    success: 0.936
    effects: {(at plane1 city1): 0.961, (fuel-level plane1 fl4): 0.979, (fuel-level plane1 fl2): 0.979}
  (zoom plane1 city1 city1 fl4 fl0 fl3):
    success: 0.99
    effects: {(at plane1 city1): 0.986, (fuel-level plane1 fl4): 0.974, (fuel-level plane1 fl3): 0.974}
  (zoom plane1 city1 city1 fl4 fl0 fl4):
    success: 0.965
    effects: {(at plane1 city1): 0.977, (fuel-level plane1 fl4): 0.991}
  (zoom plane1 city1 city1 fl4 fl0 fl5):
    success: 0.945
    effects: {(at plane1 city1): 0.976, (fuel-level plane1 fl4): 0.968, (fuel-level plane1 fl5): 0.968}
  (zoom plane1 city1 city1 fl4 fl0 fl6):
    success: 0.933
    effects: {(at plane1 city1): 0.96, (fuel-level plane1 fl4): 0.999, (fuel-level plane1 fl6): 0.999}
  (zoom plane1 city1 city1 fl4 fl1 fl0):
    success: 0.95
    effects: {(at plane1 city1): 0.952, (fuel-level plane1 fl4): 0.951, (fuel-level plane1 fl0): 0.951}
  (zoom plane1 city1 city1 fl4 fl1 fl1):
    success: 0.984
    effects: {(at plane1 city1): 0.987, (fuel-level plane1 fl4): 0.957, (fuel-level plane1 fl1): 0.957}
  (zoom plane1 city1 city1 fl4 fl1 fl2):
    success: 0.965
    effects: {(at plane1 city1): 0.992, (fuel-level plane1 fl4): 0.959, (fuel-level plane1 fl2): 0.959}
  (zoom plane1 city1 city1 fl4 fl1 fl3):
    success: 0.927
    effects: {(at plane1 city1): 0.973, (fuel-level plane1 fl4): 0.963, (fuel-level plane1 fl3): 0.963}
  (zoom plane1 city1 city1 fl4 fl1 fl4):
    success: 0.985
    effects: {(at plane1 city1): 0.965, (fuel-level plane1 fl4): 0.952}
  (zoom plane1 city1 city1 fl4 fl1 fl5):
    success: 0.987
    effects: {(at plane1 city1): 0.997, (fuel-level plane1 fl4): 0.987, (fuel-level plane1 fl5): 0.987}
  (zoom plane1 city1 city1 fl4 fl1 fl6):
    success: 0.985
    effects: {(at plane1 city1): 0.951, (fuel-level plane1 fl4): 0.982, (fuel-level plane1 fl6): 0.982}
  (zoom plane1 city1 city1 fl4 fl2 fl0):
    success: 0.903
    effects: {(at plane1 city1): 0.988, (fuel-level plane1 fl4): 0.975, (fuel-level plane1 fl0): 0.975}
  (zoom plane1 city1 city1 fl4 fl2 fl1):
    success: 0.966
    effects: {(at plane1 city1): 0.95, (fuel-level plane1 fl4): 0.973, (fuel-level plane1 fl1): 0.973}
  (zoom plane1 city1 city1 fl4 fl2 fl2):
    success: 0.979
    effects: {(at plane1 city1): 0.998, (fuel-level plane1 fl4): 0.975, (fuel-level plane1 fl2): 0.975}
  (zoom plane1 city1 city1 fl4 fl2 fl3):
    success: 0.909
    effects: {(at plane1 city1): 0.992, (fuel-level plane1 fl4): 0.972, (fuel-level plane1 fl3): 0.972}
  (zoom plane1 city1 city1 fl4 fl2 fl4):
    success: 0.911
    effects: {(at plane1 city1): 0.996, (fuel-level plane1 fl4): 0.996}
  (zoom plane1 city1 city1 fl4 fl2 fl5):
    success: 0.974
    effects: {(at plane1 city1): 0.994, (fuel-level plane1 fl4): 0.972, (fuel-level plane1 fl5): 0.972}
  (zoom plane1 city1 city1 fl4 fl2 fl6):
    success: 0.971
    effects: {(at plane1 city1): 0.969, (fuel-level plane1 fl4): 0.969, (fuel-level plane1 fl6): 0.969}
  (zoom plane1 city1 city1 fl4 fl3 fl0):
    success: 0.961
    effects: {(at plane1 city1): 0.975, (fuel-level plane1 fl4): 0.958, (fuel-level plane1 fl0): 0.958}
  (zoom plane1 city1 city1 fl4 fl3 fl1):
    success: 0.975
    effects: {(at plane1 city1): 0.971, (fuel-level plane1 fl4): 0.985, (fuel-level plane1 fl1): 0.985}
  (zoom plane1 city1 city1 fl4 fl3 fl2):
    success: 0.961
    effects: {(at plane1 city1): 0.972, (fuel-level plane1 fl4): 0.968, (fuel-level plane1 fl2): 0.968}
  (zoom plane1 city1 city1 fl4 fl3 fl3):
    success: 0.924
    effects: {(at plane1 city1): 0.99, (fuel-level plane1 fl4): 0.995, (fuel-level plane1 fl3): 0.995}
  (zoom plane1 city1 city1 fl4 fl3 fl4):
    success: 0.973
    effects: {(at plane1 city1): 0.972, (fuel-level plane1 fl4): 0.962}
  (zoom plane1 city1 city1 fl4 fl3 fl5):
    success: 0.916
    effects: {(at plane1 city1): 0.963, (fuel-level plane1 fl4): 0.967, (fuel-level plane1 fl5): 0.967}
  (zoom plane1 city1 city1 fl4 fl3 fl6):
    success: 0.978
    effects: {(at plane1 city1): 0.997, (fuel-level plane1 fl4): 0.99, (fuel-level plane1 fl6): 0.99}
  (zoom plane1 city1 city1 fl4 fl4 fl0):
    success: 0.905
    effects: {(at plane1 city1): 0.964, (fuel-level plane1 fl4): 0.984, (fuel-level plane1 fl0): 0.984}
  (zoom plane1 city1 city1 fl4 fl4 fl1):
    success: 0.968
    effects: {(at plane1 city1): 0.956, (fuel-level plane1 fl4): 0.964, (fuel-level plane1 fl1): 0.964}
  (zoom plane1 city1 city1 fl4 fl4 fl2):
    success: 0.963
    effects: {(at plane1 city1): 0.999, (fuel-level plane1 fl4): 0.972, (fuel-level plane1 fl2): 0.972}
  (zoom plane1 city1 city1 fl4 fl4 fl3):
    success: 0.933
    effects: {(at plane1 city1): 0.992, (fuel-level plane1 fl4): 0.959, (fuel-level plane1 fl3): 0.959}
  (zoom plane1 city1 city1 fl4 fl4 fl4):
    success: 0.909
    effects: {(at plane1 city1): 0.974, (fuel-level plane1 fl4): 0.967}
  (zoom plane1 city1 city1 fl4 fl4 fl5):
    success: 0.945
    effects: {(at plane1 city1): 0.99, (fuel-level plane1 fl4): 0.95, (fuel-level plane1 fl5): 0.95}
  (zoom plane1 city1 city1 fl4 fl4 fl6):
    success: 0.947
    effects: {(at plane1 city1): 0.986, (fuel-level plane1 fl4): 0.963, (fuel-level plane1 fl6): 0.963}
  (zoom plane1 city1 city1 fl4 fl5 fl0):
    success: 0.959
    effects: {(at plane1 city1): 0.998, (fuel-level plane1 fl4): 0.998, (fuel-level plane1 fl0): 0.998}
  (zoom plane1 city1 city1 fl4 fl5 fl1):
    success: 0.926
    effects: {(at plane1 city1): 0.951, (fuel-level plane1 fl4): 0.958, (fuel-level plane1 fl1): 0.958}
  (zoom plane1 city1 city1 fl4 fl5 fl2):
    success: 0.924
    effects: {(at plane1 city1): 0.988, (fuel-level plane1 fl4): 0.988, (fuel-level plane1 fl2): 0.988}
  (zoom plane1 city1 city1 fl4 fl5 fl3):
    success: 0.931
    effects: {(at plane1 city1): 0.954, (fuel-level plane1 fl4): 0.973, (fuel-level plane1 fl3): 0.973}
  (zoom plane1 city1 city1 fl4 fl5 fl4):
    success: 0.934
    effects: {(at plane1 city1): 0.964, (fuel-level plane1 fl4): 0.967}
  (zoom plane1 city1 city1 fl4 fl5 fl5):
    success: 0.971
    effects: {(at plane1 city1): 0.98, (fuel-level plane1 fl4): 0.954, (fuel-level plane1 fl5): 0.954}
  (zoom plane1 city1 city1 fl4 fl5 fl6):
    success: 0.972
    effects: {(at plane1 city1): 0.963, (fuel-level plane1 fl4): 0.979, (fuel-level plane1 fl6): 0.979}
  (zoom plane1 city1 city1 fl4 fl6 fl0):
    success: 0.922
    effects: {(at plane1 city1): 0.982, (fuel-level plane1 fl4): 0.957, (fuel-level plane1 fl0): 0.957}
  (zoom plane1 city1 city1 fl4 fl6 fl1):
    success: 0.968
    effects: {(at plane1 city1): 0.987, (fuel-level plane1 fl4): 0.978, (fuel-level plane1 fl1): 0.978}
  (zoom plane1 city1 city1 fl4 fl6 fl2):
    success: 0.916
    effects: {(at plane1 city1): 0.987, (fuel-level plane1 fl4): 0.972, (fuel-level plane1 fl2): 0.972}
  (zoom plane1 city1 city1 fl4 fl6 fl3):
    success: 0.909
    effects: {(at plane1 city1): 0.995, (fuel-level plane1 fl4): 0.988, (fuel-level plane1 fl3): 0.988}
  (zoom plane1 city1 city1 fl4 fl6 fl4):
    success: 0.962
    effects: {(at plane1 city1): 0.991, (fuel-level plane1 fl4): 0.967}
  (zoom plane1 city1 city1 fl4 fl6 fl5):
    success: 0.915
    effects: {(at plane1 city1): 0.979, (fuel-level plane1 fl4): 0.98, (fuel-level plane1 fl5): 0.98}
  (zoom plane1 city1 city1 fl4 fl6 fl6):
    success: 0.988
    effects: {(at plane1 city1): 0.978, (fuel-level plane1 fl4): 0.95, (fuel-level plane1 fl6): 0.95}
  (zoom plane1 city1 city1 fl5 fl0 fl0):
    success: 0.978
    effects: {(at plane1 city1): 0.995, (fuel-level plane1 fl5): 0.955, (fuel-level plane1 fl0): 0.955}
  (zoom plane1 city1 city1 fl5 fl0 fl1):
    success: 0.932
    effects: {(at plane1 city1): 0.976, (fuel-level plane1 fl5): 0.972, (fuel-level plane1 fl1): 0.972}
  (zoom plane1 city1 city1 fl5 fl0 fl2):
    success: 0.978
    effects: {(at plane1 city1): 0.966, (fuel-level plane1 fl5): 0.996, (fuel-level plane1 fl2): 0.996}
  (zoom plane1 city1 city1 fl5 fl0 fl3):
    success: 0.96
    effects: {(at plane1 city1): 0.973, (fuel-level plane1 fl5): 0.968, (fuel-level plane1 fl3): 0.968}
  (zoom plane1 city1 city1 fl5 fl0 fl4):
    success: 0.93
    effects: {(at plane1 city1): 0.979, (fuel-level plane1 fl5): 0.982, (fuel-level plane1 fl4): 0.982}
  (zoom plane1 city1 city1 fl5 fl0 fl5):
    success: 0.936
    effects: {(at plane1 city1): 0.98, (fuel-level plane1 fl5): 0.969}
  (zoom plane1 city1 city1 fl5 fl0 fl6):
    success: 0.926
    effects: {(at plane1 city1): 0.994, (fuel-level plane1 fl5): 0.953, (fuel-level plane1 fl6): 0.953}
  (zoom plane1 city1 city1 fl5 fl1 fl0):
    success: 0.95
    effects: {(at plane1 city1): 0.974, (fuel-level plane1 fl5): 0.956, (fuel-level plane1 fl0): 0.956}
  (zoom plane1 city1 city1 fl5 fl1 fl1):
    success: 0.981
    effects: {(at plane1 city1): 0.972, (fuel-level plane1 fl5): 0.976, (fuel-level plane1 fl1): 0.976}
  (zoom plane1 city1 city1 fl5 fl1 fl2):
    success: 0.92
    effects: {(at plane1 city1): 0.991, (fuel-level plane1 fl5): 0.993, (fuel-level plane1 fl2): 0.993}
  (zoom plane1 city1 city1 fl5 fl1 fl3):
    success: 0.945
    effects: {(at plane1 city1): 0.964, (fuel-level plane1 fl5): 0.976, (fuel-level plane1 fl3): 0.976}
  (zoom plane1 city1 city1 fl5 fl1 fl4):
    success: 0.927
    effects: {(at plane1 city1): 0.964, (fuel-level plane1 fl5): 0.955, (fuel-level plane1 fl4): 0.955}
  (zoom plane1 city1 city1 fl5 fl1 fl5):
    success: 0.968
    effects: {(at plane1 city1): 0.975, (fuel-level plane1 fl5): 0.957}
  (zoom plane1 city1 city1 fl5 fl1 fl6):
    success: 0.97
    effects: {(at plane1 city1): 0.995, (fuel-level plane1 fl5): 0.976, (fuel-level plane1 fl6): 0.976}
  (zoom plane1 city1 city1 fl5 fl2 fl0):
    success: 0.974
    effects: {(at plane1 city1): 0.982, (fuel-level plane1 fl5): 0.982, (fuel-level plane1 fl0): 0.982}
  (zoom plane1 city1 city1 fl5 fl2 fl1):
    success: 0.95
    effects: {(at plane1 city1): 0.985, (fuel-level plane1 fl5): 0.973, (fuel-level plane1 fl1): 0.973}
  (zoom plane1 city1 city1 fl5 fl2 fl2):
    success: 0.945
    effects: {(at plane1 city1): 0.961, (fuel-level plane1 fl5): 0.968, (fuel-level plane1 fl2): 0.968}
  (zoom plane1 city1 city1 fl5 fl2 fl3):
    success: 0.908
    effects: {(at plane1 city1): 0.977, (fuel-level plane1 fl5): 0.961, (fuel-level plane1 fl3): 0.961}
  (zoom plane1 city1 city1 fl5 fl2 fl4):
    success: 0.948
    effects: {(at plane1 city1): 0.981, (fuel-level plane1 fl5): 0.976, (fuel-level plane1 fl4): 0.976}
  (zoom plane1 city1 city1 fl5 fl2 fl5):
    success: 0.982
    effects: {(at plane1 city1): 0.959, (fuel-level plane1 fl5): 0.991}
  (zoom plane1 city1 city1 fl5 fl2 fl6):
    success: 0.959
    effects: {(at plane1 city1): 0.986, (fuel-level plane1 fl5): 0.98, (fuel-level plane1 fl6): 0.98}
  (zoom plane1 city1 city1 fl5 fl3 fl0):
    success: 0.942
    effects: {(at plane1 city1): 0.953, (fuel-level plane1 fl5): 0.966, (fuel-level plane1 fl0): 0.966}
  (zoom plane1 city1 city1 fl5 fl3 fl1):
    success: 0.964
    effects: {(at plane1 city1): 0.959, (fuel-level plane1 fl5): 0.98, (fuel-level plane1 fl1): 0.98}
  (zoom plane1 city1 city1 fl5 fl3 fl2):
    success: 0.961
    effects: {(at plane1 city1): 0.987, (fuel-level plane1 fl5): 0.954, (fuel-level plane1 fl2): 0.954}
  (zoom plane1 city1 city1 fl5 fl3 fl3):
    success: 0.933
    effects: {(at plane1 city1): 0.968, (fuel-level plane1 fl5): 0.958, (fuel-level plane1 fl3): 0.958}
  (zoom plane1 city1 city1 fl5 fl3 fl4):
    success: 0.9
    effects: {(at plane1 city1): 0.961, (fuel-level plane1 fl5): 0.99, (fuel-level plane1 fl4): 0.99}
  (zoom plane1 city1 city1 fl5 fl3 fl5):
    success: 0.966
    effects: {(at plane1 city1): 0.955, (fuel-level plane1 fl5): 0.961}
  (zoom plane1 city1 city1 fl5 fl3 fl6):
    success: 0.913
    effects: {(at plane1 city1): 0.982, (fuel-level plane1 fl5): 0.968, (fuel-level plane1 fl6): 0.968}
  (zoom plane1 city1 city1 fl5 fl4 fl0):
    success: 0.955
    effects: {(at plane1 city1): 0.954, (fuel-level plane1 fl5): 0.957, (fuel-level plane1 fl0): 0.957}
  (zoom plane1 city1 city1 fl5 fl4 fl1):
    success: 0.942
    effects: {(at plane1 city1): 0.976, (fuel-level plane1 fl5): 0.965, (fuel-level plane1 fl1): 0.965}
  (zoom plane1 city1 city1 fl5 fl4 fl2):
    success: 0.955
    effects: {(at plane1 city1): 0.971, (fuel-level plane1 fl5): 0.99, (fuel-level plane1 fl2): 0.99}
  (zoom plane1 city1 city1 fl5 fl4 fl3):
    success: 0.907
    effects: {(at plane1 city1): 0.965, (fuel-level plane1 fl5): 0.963, (fuel-level plane1 fl3): 0.963}
  (zoom plane1 city1 city1 fl5 fl4 fl4):
    success: 0.959
    effects: {(at plane1 city1): 0.996, (fuel-level plane1 fl5): 0.969, (fuel-level plane1 fl4): 0.969}
  (zoom plane1 city1 city1 fl5 fl4 fl5):
    success: 0.903
    effects: {(at plane1 city1): 0.98, (fuel-level plane1 fl5): 0.997}
  (zoom plane1 city1 city1 fl5 fl4 fl6):
    success: 0.911
    effects: {(at plane1 city1): 0.957, (fuel-level plane1 fl5): 0.998, (fuel-level plane1 fl6): 0.998}
  (zoom plane1 city1 city1 fl5 fl5 fl0):
    success: 0.967
    effects: {(at plane1 city1): 0.966, (fuel-level plane1 fl5): 0.953, (fuel-level plane1 fl0): 0.953}
  (zoom plane1 city1 city1 fl5 fl5 fl1):
    success: 0.987
    effects: {(at plane1 city1): 0.981, (fuel-level plane1 fl5): 0.977, (fuel-level plane1 fl1): 0.977}
  (zoom plane1 city1 city1 fl5 fl5 fl2):
    success: 0.909
    effects: {(at plane1 city1): 0.97, (fuel-level plane1 fl5): 0.95, (fuel-level plane1 fl2): 0.95}
  (zoom plane1 city1 city1 fl5 fl5 fl3):
    success: 0.986
    effects: {(at plane1 city1): 0.991, (fuel-level plane1 fl5): 0.999, (fuel-level plane1 fl3): 0.999}
  (zoom plane1 city1 city1 fl5 fl5 fl4):
    success: 0.926
    effects: {(at plane1 city1): 0.959, (fuel-level plane1 fl5): 0.977, (fuel-level plane1 fl4): 0.977}
  (zoom plane1 city1 city1 fl5 fl5 fl5):
    success: 0.909
    effects: {(at plane1 city1): 0.998, (fuel-level plane1 fl5): 0.979}
  (zoom plane1 city1 city1 fl5 fl5 fl6):
    success: 0.982
    effects: {(at plane1 city1): 0.977, (fuel-level plane1 fl5): 0.965, (fuel-level plane1 fl6): 0.965}
  (zoom plane1 city1 city1 fl5 fl6 fl0):
    success: 0.985
    effects: {(at plane1 city1): 0.999, (fuel-level plane1 fl5): 0.953, (fuel-level plane1 fl0): 0.953}
  (zoom plane1 city1 city1 fl5 fl6 fl1):
    success: 0.959
    effects: {(at plane1 city1): 0.971, (fuel-level plane1 fl5): 0.98, (fuel-level plane1 fl1): 0.98}
  (zoom plane1 city1 city1 fl5 fl6 fl2):
    success: 0.957
    effects: {(at plane1 city1): 0.996, (fuel-level plane1 fl5): 0.971, (fuel-level plane1 fl2): 0.971}
  (zoom plane1 city1 city1 fl5 fl6 fl3):
    success: 0.95
    effects: {(at plane1 city1): 0.954, (fuel-level plane1 fl5): 0.995, (fuel-level plane1 fl3): 0.995}
  (zoom plane1 city1 city1 fl5 fl6 fl4):
    success: 0.925
    effects: {(at plane1 city1): 0.994, (fuel-level plane1 fl5): 0.986, (fuel-level plane1 fl4): 0.986}
  (zoom plane1 city1 city1 fl5 fl6 fl5):
    success: 0.984
    effects: {(at plane1 city1): 0.991, (fuel-level plane1 fl5): 0.996}
  (zoom plane1 city1 city1 fl5 fl6 fl6):
    success: 0.985
    effects: {(at plane1 city1): 0.958, (fuel-level plane1 fl5): 0.962, (fuel-level plane1 fl6): 0.962}
  (zoom plane1 city1 city1 fl6 fl0 fl0):
    success: 0.901
    effects: {(at plane1 city1): 0.963, (fuel-level plane1 fl6): 0.959, (fuel-level plane1 fl0): 0.959}
  (zoom plane1 city1 city1 fl6 fl0 fl1):
    success: 0.987
    effects: {(at plane1 city1): 0.962, (fuel-level plane1 fl6): 0.983, (fuel-level plane1 fl1): 0.983}
  (zoom plane1 city1 city1 fl6 fl0 fl2):
    success: 0.952
    effects: {(at plane1 city1): 0.967, (fuel-level plane1 fl6): 0.953, (fuel-level plane1 fl2): 0.953}
  (zoom plane1 city1 city1 fl6 fl0 fl3):
    success: 0.915
    effects: {(at plane1 city1): 0.967, (fuel-level plane1 fl6): 0.97, (fuel-level plane1 fl3): 0.97}
  (zoom plane1 city1 city1 fl6 fl0 fl4):
    success: 0.927
    effects: {(at plane1 city1): 0.989, (fuel-level plane1 fl6): 0.962, (fuel-level plane1 fl4): 0.962}
  (zoom plane1 city1 city1 fl6 fl0 fl5):
    success: 0.942
    effects: {(at plane1 city1): 0.975, (fuel-level plane1 fl6): 0.972, (fuel-level plane1 fl5): 0.972}
  (zoom plane1 city1 city1 fl6 fl0 fl6):
    success: 0.974
    effects: {(at plane1 city1): 0.958, (fuel-level plane1 fl6): 0.971}
  (zoom plane1 city1 city1 fl6 fl1 fl0):
    success: 0.959
    effects: {(at plane1 city1): 0.951, (fuel-level plane1 fl6): 0.965, (fuel-level plane1 fl0): 0.965}
  (zoom plane1 city1 city1 fl6 fl1 fl1):
    success: 0.922
    effects: {(at plane1 city1): 0.984, (fuel-level plane1 fl6): 0.952, (fuel-level plane1 fl1): 0.952}
  (zoom plane1 city1 city1 fl6 fl1 fl2):
    success: 0.984
    effects: {(at plane1 city1): 0.974, (fuel-level plane1 fl6): 0.973, (fuel-level plane1 fl2): 0.973}
  (zoom plane1 city1 city1 fl6 fl1 fl3):
    success: 0.946
    effects: {(at plane1 city1): 0.958, (fuel-level plane1 fl6): 0.982, (fuel-level plane1 fl3): 0.982}
  (zoom plane1 city1 city1 fl6 fl1 fl4):
    success: 0.99
    effects: {(at plane1 city1): 0.968, (fuel-level plane1 fl6): 0.988, (fuel-level plane1 fl4): 0.988}
  (zoom plane1 city1 city1 fl6 fl1 fl5):
    success: 0.917
    effects: {(at plane1 city1): 0.959, (fuel-level plane1 fl6): 0.977, (fuel-level plane1 fl5): 0.977}
  (zoom plane1 city1 city1 fl6 fl1 fl6):
    success: 0.932
    effects: {(at plane1 city1): 0.984, (fuel-level plane1 fl6): 0.962}
  (zoom plane1 city1 city1 fl6 fl2 fl0):
    success: 0.983
    effects: {(at plane1 city1): 0.964, (fuel-level plane1 fl6): 0.981, (fuel-level plane1 fl0): 0.981}
  (zoom plane1 city1 city1 fl6 fl2 fl1):
    success: 0.955
    effects: {(at plane1 city1): 0.989, (fuel-level plane1 fl6): 0.966, (fuel-level plane1 fl1): 0.966}
  (zoom plane1 city1 city1 fl6 fl2 fl2):
    success: 0.91
    effects: {(at plane1 city1): 0.981, (fuel-level plane1 fl6): 0.984, (fuel-level plane1 fl2): 0.984}
  (zoom plane1 city1 city1 fl6 fl2 fl3):
    success: 0.917
    effects: {(at plane1 city1): 0.96, (fuel-level plane1 fl6): 0.987, (fuel-level plane1 fl3): 0.987}
  (zoom plane1 city1 city1 fl6 fl2 fl4):
    success: 0.962
    effects: {(at plane1 city1): 0.952, (fuel-level plane1 fl6): 0.958, (fuel-level plane1 fl4): 0.958}
  (zoom plane1 city1 city1 fl6 fl2 fl5):
    success: 0.954
    effects: {(at plane1 city1): 0.951, (fuel-level plane1 fl6): 0.995, (fuel-level plane1 fl5): 0.995}
  (zoom plane1 city1 city1 fl6 fl2 fl6):
    success: 0.946
    effects: {(at plane1 city1): 0.98, (fuel-level plane1 fl6): 0.985}
  (zoom plane1 city1 city1 fl6 fl3 fl0):
    success: 0.987
    effects: {(at plane1 city1): 0.975, (fuel-level plane1 fl6): 0.952, (fuel-level plane1 fl0): 0.952}
  (zoom plane1 city1 city1 fl6 fl3 fl1):
    success: 0.968
    effects: {(at plane1 city1): 0.984, (fuel-level plane1 fl6): 0.975, (fuel-level plane1 fl1): 0.975}
  (zoom plane1 city1 city1 fl6 fl3 fl2):
    success: 0.931
    effects: {(at plane1 city1): 0.977, (fuel-level plane1 fl6): 0.957, (fuel-level plane1 fl2): 0.957}
  (zoom plane1 city1 city1 fl6 fl3 fl3):
    success: 0.913
    effects: {(at plane1 city1): 0.984, (fuel-level plane1 fl6): 0.962, (fuel-level plane1 fl3): 0.962}
  (zoom plane1 city1 city1 fl6 fl3 fl4):
    success: 0.929
    effects: {(at plane1 city1): 0.957, (fuel-level plane1 fl6): 0.998, (fuel-level plane1 fl4): 0.998}
  (zoom plane1 city1 city1 fl6 fl3 fl5):
    success: 0.956
    effects: {(at plane1 city1): 0.951, (fuel-level plane1 fl6): 0.997, (fuel-level plane1 fl5): 0.997}
  (zoom plane1 city1 city1 fl6 fl3 fl6):
    success: 0.944
    effects: {(at plane1 city1): 0.99, (fuel-level plane1 fl6): 0.989}
  (zoom plane1 city1 city1 fl6 fl4 fl0):
    success: 0.959
    effects: {(at plane1 city1): 0.981, (fuel-level plane1 fl6): 0.968, (fuel-level plane1 fl0): 0.968}
  (zoom plane1 city1 city1 fl6 fl4 fl1):
    success: 0.94
    effects: {(at plane1 city1): 0.987, (fuel-level plane1 fl6): 0.999, (fuel-level plane1 fl1): 0.999}
  (zoom plane1 city1 city1 fl6 fl4 fl2):
    success: 0.972
    effects: {(at plane1 city1): 0.973, (fuel-level plane1 fl6): 0.97, (fuel-level plane1 fl2): 0.97}
  (zoom plane1 city1 city1 fl6 fl4 fl3):
    success: 0.962
    effects: {(at plane1 city1): 0.974, (fuel-level plane1 fl6): 0.952, (fuel-level plane1 fl3): 0.952}
  (zoom plane1 city1 city1 fl6 fl4 fl4):
    success: 0.963
    effects: {(at plane1 city1): 0.96, (fuel-level plane1 fl6): 0.967, (fuel-level plane1 fl4): 0.967}
  (zoom plane1 city1 city1 fl6 fl4 fl5):
    success: 0.945
    effects: {(at plane1 city1): 0.955, (fuel-level plane1 fl6): 0.972, (fuel-level plane1 fl5): 0.972}
  (zoom plane1 city1 city1 fl6 fl4 fl6):
    success: 0.938
    effects: {(at plane1 city1): 0.959, (fuel-level plane1 fl6): 0.969}
  (zoom plane1 city1 city1 fl6 fl5 fl0):
    success: 0.913
    effects: {(at plane1 city1): 0.976, (fuel-level plane1 fl6): 0.985, (fuel-level plane1 fl0): 0.985}
  (zoom plane1 city1 city1 fl6 fl5 fl1):
    success: 0.9
    effects: {(at plane1 city1): 0.973, (fuel-level plane1 fl6): 0.996, (fuel-level plane1 fl1): 0.996}
  (zoom plane1 city1 city1 fl6 fl5 fl2):
    success: 0.979
    effects: {(at plane1 city1): 0.996, (fuel-level plane1 fl6): 0.995, (fuel-level plane1 fl2): 0.995}
  (zoom plane1 city1 city1 fl6 fl5 fl3):
    success: 0.914
    effects: {(at plane1 city1): 0.975, (fuel-level plane1 fl6): 0.957, (fuel-level plane1 fl3): 0.957}
  (zoom plane1 city1 city1 fl6 fl5 fl4):
    success: 0.965
    effects: {(at plane1 city1): 0.982, (fuel-level plane1 fl6): 0.973, (fuel-level plane1 fl4): 0.973}
  (zoom plane1 city1 city1 fl6 fl5 fl5):
    success: 0.988
    effects: {(at plane1 city1): 0.989, (fuel-level plane1 fl6): 0.976, (fuel-level plane1 fl5): 0.976}
  (zoom plane1 city1 city1 fl6 fl5 fl6):
    success: 0.923
    effects: {(at plane1 city1): 0.953, (fuel-level plane1 fl6): 0.977}
  (zoom plane1 city1 city1 fl6 fl6 fl0):
    success: 0.903
    effects: {(at plane1 city1): 0.984, (fuel-level plane1 fl6): 0.971, (fuel-level plane1 fl0): 0.971}
  (zoom plane1 city1 city1 fl6 fl6 fl1):
    success: 0.939
    effects: {(at plane1 city1): 0.962, (fuel-level plane1 fl6): 0.958, (fuel-level plane1 fl1): 0.958}
  (zoom plane1 city1 city1 fl6 fl6 fl2):
    success: 0.912
    effects: {(at plane1 city1): 0.992, (fuel-level plane1 fl6): 0.952, (fuel-level plane1 fl2): 0.952}
  (zoom plane1 city1 city1 fl6 fl6 fl3):
    success: 0.927
    effects: {(at plane1 city1): 0.997, (fuel-level plane1 fl6): 0.961, (fuel-level plane1 fl3): 0.961}
  (zoom plane1 city1 city1 fl6 fl6 fl4):
    success: 0.904
    effects: {(at plane1 city1): 0.999, (fuel-level plane1 fl6): 0.975, (fuel-level plane1 fl4): 0.975}
  (zoom plane1 city1 city1 fl6 fl6 fl5):
    success: 0.985
    effects: {(at plane1 city1): 0.989, (fuel-level plane1 fl6): 0.975, (fuel-level plane1 fl5): 0.975}
  (zoom plane1 city1 city1 fl6 fl6 fl6):
    success: 0.951
    effects: {(at plane1 city1): 0.975, (fuel-level plane1 fl6): 0.952}
  (zoom plane1 city1 city2 fl0 fl0 fl0):
    success: 0.952
    effects: {(at plane1 city1): 0.966, (at plane1 city2): 0.966, (fuel-level plane1 fl0): 0.971}
  (zoom plane1 city1 city2 fl0 fl0 fl1):
    success: 0.97
    effects: {(at plane1 city1): 0.952, (at plane1 city2): 0.952, (fuel-level plane1 fl0): 0.983,
      (fuel-level plane1 fl1): 0.983}
  (zoom plane1 city1 city2 fl0 fl0 fl2):
    success: 0.901
    effects: {(at plane1 city1): 0.964, (at plane1 city2): 0.964, (fuel-level plane1 fl0): 0.996,
      (fuel-level plane1 fl2): 0.996}
  (zoom plane1 city1 city2 fl0 fl0 fl3):
    success: 0.957
    effects: {(at plane1 city1): 0.988, (at plane1 city2): 0.988, (fuel-level plane1 fl0): 0.993,
      (fuel-level plane1 fl3): 0.993}
  (zoom plane1 city1 city2 fl0 fl0 fl4):
    success: 0.969
    effects: {(at plane1 city1): 0.982, (at plane1 city2): 0.982, (fuel-level plane1 fl0): 0.965,
      (fuel-level plane1 fl4): 0.965}
  (zoom plane1 city1 city2 fl0 fl0 fl5):
    success: 0.95
    effects: {(at plane1 city1): 0.972, (at plane1 city2): 0.972, (fuel-level plane1 fl0): 0.996,
      (fuel-level plane1 fl5): 0.996}
  (zoom plane1 city1 city2 fl0 fl0 fl6):
    success: 0.907
    effects: {(at plane1 city1): 0.998, (at plane1 city2): 0.998, (fuel-level plane1 fl0): 0.978,
      (fuel-level plane1 fl6): 0.978}
  (zoom plane1 city1 city2 fl0 fl1 fl0):
    success: 0.901
    effects: {(at plane1 city1): 0.963, (at plane1 city2): 0.963, (fuel-level plane1 fl0): 0.992}
  (zoom plane1 city1 city2 fl0 fl1 fl1):
    success: 0.905
    effects: {(at plane1 city1): 0.99, (at plane1 city2): 0.99, (fuel-level plane1 fl0): 0.962,
      (fuel-level plane1 fl1): 0.962}
  (zoom plane1 city1 city2 fl0 fl1 fl2):
    success: 0.937
    effects: {(at plane1 city1): 0.971, (at plane1 city2): 0.971, (fuel-level plane1 fl0): 0.984,
      (fuel-level plane1 fl2): 0.984}
  (zoom plane1 city1 city2 fl0 fl1 fl3):
    success: 0.927
    effects: {(at plane1 city1): 0.959, (at plane1 city2): 0.959, (fuel-level plane1 fl0): 0.996,
      (fuel-level plane1 fl3): 0.996}
  (zoom plane1 city1 city2 fl0 fl1 fl4):
    success: 0.965
    effects: {(at plane1 city1): 0.996, (at plane1 city2): 0.996, (fuel-level plane1 fl0): 0.985,
      (fuel-level plane1 fl4): 0.985}
  (zoom plane1 city1 city2 fl0 fl1 fl5):
    success: 0.938
    effects: {(at plane1 city1): 0.988, (at plane1 city2): 0.988, (fuel-level plane1 fl0): 0.976,
      (fuel-level plane1 fl5): 0.976}
  (zoom plane1 city1 city2 fl0 fl1 fl6):
    success: 0.927
    effects: {(at plane1 city1): 0.991, (at plane1 city2): 0.991, (fuel-level plane1 fl0): 0.996,
      (fuel-level plane1 fl6): 0.996}
  (zoom plane1 city1 city2 fl0 fl2 fl0):
    success: 0.94
    effects: {(at plane1 city1): 0.989, (at plane1 city2): 0.989, (fuel-level plane1 fl0): 0.954}
  (zoom plane1 city1 city2 fl0 fl2 fl1):
    success: 0.919
    effects: {(at plane1 city1): 0.99, (at plane1 city2): 0.99, (fuel-level plane1 fl0): 0.998,
      (fuel-level plane1 fl1): 0.998}
  (zoom plane1 city1 city2 fl0 fl2 fl2):
    success: 0.984
    effects: {(at plane1 city1): 0.99, (at plane1 city2): 0.99, (fuel-level plane1 fl0): 0.99,
      (fuel-level plane1 fl2): 0.99}
  (zoom plane1 city1 city2 fl0 fl2 fl3):
    success: 0.983
    effects: {(at plane1 city1): 0.964, (at plane1 city2): 0.964, (fuel-level plane1 fl0): 0.954,
      (fuel-level plane1 fl3): 0.954}
  (zoom plane1 city1 city2 fl0 fl2 fl4):
    success: 0.968
    effects: {(at plane1 city1): 0.983, (at plane1 city2): 0.983, (fuel-level plane1 fl0): 0.98,
      (fuel-level plane1 fl4): 0.98}
  (zoom plane1 city1 city2 fl0 fl2 fl5):
    success: 0.97
    effects: {(at plane1 city1): 0.963, (at plane1 city2): 0.963, (fuel-level plane1 fl0): 0.974,
      (fuel-level plane1 fl5): 0.974}
  (zoom plane1 city1 city2 fl0 fl2 fl6):
    success: 0.903
    effects: {(at plane1 city1): 0.978, (at plane1 city2): 0.978, (fuel-level plane1 fl0): 0.959,
      (fuel-level plane1 fl6): 0.959}
  (zoom plane1 city1 city2 fl0 fl3 fl0):
    success: 0.969
    effects: {(at plane1 city1): 0.957, (at plane1 city2): 0.957, (fuel-level plane1 fl0): 0.993}
  (zoom plane1 city1 city2 fl0 fl3 fl1):
    success: 0.925
    effects: {(at plane1 city1): 0.977, (at plane1 city2): 0.977, (fuel-level plane1 fl0): 0.96,
      (fuel-level plane1 fl1): 0.96}
  (zoom plane1 city1 city2 fl0 fl3 fl2):
    success: 0.919
    effects: {(at plane1 city1): 0.965, (at plane1 city2): 0.965, (fuel-level plane1 fl0): 0.971,
      (fuel-level plane1 fl2): 0.971}
  (zoom plane1 city1 city2 fl0 fl3 fl3):
    success: 0.971
    effects: {(at plane1 city1): 0.964, (at plane1 city2): 0.964, (fuel-level plane1 fl0): 0.956,
      (fuel-level plane1 fl3): 0.956}
  (zoom plane1 city1 city2 fl0 fl3 fl4):
    success: 0.945
    effects: {(at plane1 city1): 0.982, (at plane1 city2): 0.982, (fuel-level plane1 fl0): 0.964,
      (fuel-level plane1 fl4): 0.964}
  (zoom plane1 city1 city2 fl0 fl3 fl5):
    success: 0.961
    effects: {(at plane1 city1): 0.971, (at plane1 city2): 0.971, (fuel-level plane1 fl0): 0.953,
      (fuel-level plane1 fl5): 0.953}
  (zoom plane1 city1 city2 fl0 fl3 fl6):
    success: 0.914
    effects: {(at plane1 city1): 0.982, (at plane1 city2): 0.982, (fuel-level plane1 fl0): 0.973,
      (fuel-level plane1 fl6): 0.973}
  (zoom plane1 city1 city2 fl0 fl4 fl0):
    success: 0.944
    effects: {(at plane1 city1): 0.997, (at plane1 city2): 0.997, (fuel-level plane1 fl0): 0.974}
  (zoom plane1 city1 city2 fl0 fl4 fl1):
    success: 0.935
    effects: {(at plane1 city1): 0.973, (at plane1 city2): 0.973, (fuel-level plane1 fl0): 0.98,
      (fuel-level plane1 fl1): 0.98}
  (zoom plane1 city1 city2 fl0 fl4 fl2):
    success: 0.936
    effects: {(at plane1 city1): 0.955, (at plane1 city2): 0.955, (fuel-level plane1 fl0): 0.962,
      (fuel-level plane1 fl2): 0.962}
  (zoom plane1 city1 city2 fl0 fl4 fl3):
    success: 0.939
    effects: {(at plane1 city1): 0.95, (at plane1 city2): 0.95, (fuel-level plane1 fl0): 0.966,
      (fuel-level plane1 fl3): 0.966}
  (zoom plane1 city1 city2 fl0 fl4 fl4):
    success: 0.914
    effects: {(at plane1 city1): 0.99, (at plane1 city2): 0.99, (fuel-level plane1 fl0): 0.967,
      (fuel-level plane1 fl4): 0.967}
  (zoom plane1 city1 city2 fl0 fl4 fl5):
    success: 0.931
    effects: {(at plane1 city1): 0.988, (at plane1 city2): 0.988, (fuel-level plane1 fl0): 0.97,
      (fuel-level plane1 fl5): 0.97}
  (zoom plane1 city1 city2 fl0 fl4 fl6):
    success: 0.938
    effects: {(at plane1 city1): 0.99, (at plane1 city2): 0.99, (fuel-level plane1 fl0): 0.956,
      (fuel-level plane1 fl6): 0.956}
  (zoom plane1 city1 city2 fl0 fl5 fl0):
    success: 0.968
    effects: {(at plane1 city1): 0.983, (at plane1 city2): 0.983, (fuel-level plane1 fl0): 0.981}
  (zoom plane1 city1 city2 fl0 fl5 fl1):
    success: 0.912
    effects: {(at plane1 city1): 0.979, (at plane1 city2): 0.979, (fuel-level plane1 fl0): 0.975,
      (fuel-level plane1 fl1): 0.975}
  (zoom plane1 city1 city2 fl0 fl5 fl2):
    success: 0.958
    effects: {(at plane1 city1): 0.98, (at plane1 city2): 0.98, (fuel-level plane1 fl0): 0.978,
      (fuel-level plane1 fl2): 0.978}
  (zoom plane1 city1 city2 fl0 fl5 fl3):
    success: 0.926
    effects: {(at plane1 city1): 0.996, (at plane1 city2): 0.996, (fuel-level plane1 fl0): 0.952,
      (fuel-level plane1 fl3): 0.952}
  (zoom plane1 city1 city2 fl0 fl5 fl4):
    success: 0.932
    effects: {(at plane1 city1): 0.986, (at plane1 city2): 0.986, (fuel-level plane1 fl0): 0.965,
      (fuel-level plane1 fl4): 0.965}
  (zoom plane1 city1 city2 fl0 fl5 fl5):
    success: 0.941
    effects: {(at plane1 city1): 0.972, (at plane1 city2): 0.972, (fuel-level plane1 fl0): 0.968,
      (fuel-level plane1 fl5): 0.968}
  (zoom plane1 city1 city2 fl0 fl5 fl6):
    success: 0.988
    effects: {(at plane1 city1): 0.961, (at plane1 city2): 0.961, (fuel-level plane1 fl0): 0.987,
      (fuel-level plane1 fl6): 0.987}
  (zoom plane1 city1 city2 fl0 fl6 fl0):
    success: 0.948
    effects: {(at plane1 city1): 0.963, (at plane1 city2): 0.963, (fuel-level plane1 fl0): 0.971}
  (zoom plane1 city1 city2 fl0 fl6 fl1):
    success: 0.962
    effects: {(at plane1 city1): 0.953, (at plane1 city2): 0.953, (fuel-level plane1 fl0): 0.951,
      (fuel-level plane1 fl1): 0.951}
  (zoom plane1 city1 city2 fl0 fl6 fl2):
    success: 0.983
    effects: {(at plane1 city1): 0.967, (at plane1 city2): 0.967, (fuel-level plane1 fl0): 0.965,
      (fuel-level plane1 fl2): 0.965}
  (zoom plane1 city1 city2 fl0 fl6 fl3):
    success: 0.923
    effects: {(at plane1 city1): 0.976, (at plane1 city2): 0.976, (fuel-level plane1 fl0): 0.97,
      (fuel-level plane1 fl3): 0.97}
  (zoom plane1 city1 city2 fl0 fl6 fl4):
    success: 0.948
    effects: {(at plane1 city1): 0.99, (at plane1 city2): 0.99, (fuel-level plane1 fl0): 0.952,
      (fuel-level plane1 fl4): 0.952}
  (zoom plane1 city1 city2 fl0 fl6 fl5):
    success: 0.971
    effects: {(at plane1 city1): 0.981, (at plane1 city2): 0.981, (fuel-level plane1 fl0): 0.979,
      (fuel-level plane1 fl5): 0.979}
  (zoom plane1 city1 city2 fl0 fl6 fl6):
    success: 0.93
    effects: {(at plane1 city1): 0.962, (at plane1 city2): 0.962, (fuel-level plane1 fl0): 0.977,
      (fuel-level plane1 fl6): 0.977}
  (zoom plane1 city1 city2 fl1 fl0 fl0):
    success: 0.959
    effects: {(at plane1 city1): 0.961, (at plane1 city2): 0.961, (fuel-level plane1 fl1): 0.993,
      (fuel-level plane1 fl0): 0.993}
  (zoom plane1 city1 city2 fl1 fl0 fl1):
    success: 0.981
    effects: {(at plane1 city1): 0.994, (at plane1 city2): 0.994, (fuel-level plane1 fl1): 0.981}
  (zoom plane1 city1 city2 fl1 fl0 fl2):
    success: 0.988
    effects: {(at plane1 city1): 0.984, (at plane1 city2): 0.984, (fuel-level plane1 fl1): 0.96,
      (fuel-level plane1 fl2): 0.96}
  (zoom plane1 city1 city2 fl1 fl0 fl3):
    success: 0.944
    effects: {(at plane1 city1): 0.999, (at plane1 city2): 0.999, (fuel-level plane1 fl1): 0.981,
      (fuel-level plane1 fl3): 0.981}
  (zoom plane1 city1 city2 fl1 fl0 fl4):
    success: 0.915
    effects: {(at plane1 city1): 0.989, (at plane1 city2): 0.989, (fuel-level plane1 fl1): 0.972,
      (fuel-level plane1 fl4): 0.972}
  (zoom plane1 city1 city2 fl1 fl0 fl5):
    success: 0.944
    effects: {(at plane1 city1): 0.963, (at plane1 city2): 0.963, (fuel-level plane1 fl1): 0.984,
      (fuel-level plane1 fl5): 0.984}
  (zoom plane1 city1 city2 fl1 fl0 fl6):
    success: 0.942
    effects: {(at plane1 city1): 0.968, (at plane1 city2): 0.968, (fuel-level plane1 fl1): 0.965,
      (fuel-level plane1 fl6): 0.965}
  (zoom plane1 city1 city2 fl1 fl1 fl0):
    success: 0.931
    effects: {(at plane1 city1): 0.951, (at plane1 city2): 0.951, (fuel-level plane1 fl1): 0.987,
      (fuel-level plane1 fl0): 0.987}
  (zoom plane1 city1 city2 fl1 fl1 fl1):
    success: 0.986
    effects: {(at plane1 city1): 0.977, (at plane1 city2): 0.977, (fuel-level plane1 fl1): 0.992}
  (zoom plane1 city1 city2 fl1 fl1 fl2):
    success: 0.971
    effects: {(at plane1 city1): 0.993, (at plane1 city2): 0.993, (fuel-level plane1 fl1): 0.99,
      (fuel-level plane1 fl2): 0.99}
  (zoom plane1 city1 city2 fl1 fl1 fl3):
    success: 0.923
    effects: {(at plane1 city1): 0.976, (at plane1 city2): 0.976, (fuel-level plane1 fl1): 0.979,
      (fuel-level plane1 fl3): 0.979}
  (zoom plane1 city1 city2 fl1 fl1 fl4):
    success: 0.965
    effects: {(at plane1 city1): 0.98, (at plane1 city2): 0.98, (fuel-level plane1 fl1): 0.975,
      (fuel-level plane1 fl4): 0.975}
  (zoom plane1 city1 city2 fl1 fl1 fl5):
    success: 0.942
    effects: {(at plane1 city1): 0.96, (at plane1 city2): 0.96, (fuel-level plane1 fl1): 0.975,
      (fuel-level plane1 fl5): 0.975}
  (zoom plane1 city1 city2 fl1 fl1 fl6):
    success: 0.922
    effects: {(at plane1 city1): 0.981, (at plane1 city2): 0.981, (fuel-level plane1 fl1): 0.963,
      (fuel-level plane1 fl6): 0.963}
  (zoom plane1 city1 city2 fl1 fl2 fl0):
    success: 0.938
    effects: {(at plane1 city1): 0.951, (at plane1 city2): 0.951, (fuel-level plane1 fl1): 0.957,
      (fuel-level plane1 fl0): 0.957}
  (zoom plane1 city1 city2 fl1 fl2 fl1):
    success: 0.936
    effects: {(at plane1 city1): 0.981, (at plane1 city2): 0.981, (fuel-level plane1 fl1): 0.987}
  (zoom plane1 city1 city2 fl1 fl2 fl2):
    success: 0.922
    effects: {(at plane1 city1): 0.963, (at plane1 city2): 0.963, (fuel-level plane1 fl1): 0.956,
      (fuel-level plane1 fl2): 0.956}
  (zoom plane1 city1 city2 fl1 fl2 fl3):
    success: 0.903
    effects: {(at plane1 city1): 0.995, (at plane1 city2): 0.995, (fuel-level plane1 fl1): 0.984,
      (fuel-level plane1 fl3): 0.984}
  (zoom plane1 city1 city2 fl1 fl2 fl4):
    success: 0.929
    effects: {(at plane1 city1): 0.993, (at plane1 city2): 0.993, (fuel-level plane1 fl1): 0.967,
      (fuel-level plane1 fl4): 0.967}
  (zoom plane1 city1 city2 fl1 fl2 fl5):
    success: 0.983
    effects: {(at plane1 city1): 0.962, (at plane1 city2): 0.962, (fuel-level plane1 fl1): 0.955,
      (fuel-level plane1 fl5): 0.955}
  (zoom plane1 city1 city2 fl1 fl2 fl6):
    success: 0.967
    effects: {(at plane1 city1): 0.975, (at plane1 city2): 0.975, (fuel-level plane1 fl1): 0.967,
      (fuel-level plane1 fl6): 0.967}
  (zoom plane1 city1 city2 fl1 fl3 fl0):
    success: 0.944
    effects: {(at plane1 city1): 0.99, (at plane1 city2): 0.99, (fuel-level plane1 fl1): 0.995,
      (fuel-level plane1 fl0): 0.995}
  (zoom plane1 city1 city2 fl1 fl3 fl1):
    success: 0.964
    effects: {(at plane1 city1): 0.998, (at plane1 city2): 0.998, (fuel-level plane1 fl1): 0.995}
  (zoom plane1 city1 city2 fl1 fl3 fl2):
    success: 0.921
    effects: {(at plane1 city1): 0.988, (at plane1 city2): 0.988, (fuel-level plane1 fl1): 0.966,
      (fuel-level plane1 fl2): 0.966}
  (zoom plane1 city1 city2 fl1 fl3 fl3):
    success: 0.974
    effects: {(at plane1 city1): 0.955, (at plane1 city2): 0.955, (fuel-level plane1 fl1): 0.999,
      (fuel-level plane1 fl3): 0.999}
  (zoom plane1 city1 city2 fl1 fl3 fl4):
    success: 0.95
    effects: {(at plane1 city1): 0.99, (at plane1 city2): 0.99, (fuel-level plane1 fl1): 0.992,
      (fuel-level plane1 fl4): 0.992}
  (zoom plane1 city1 city2 fl1 fl3 fl5):
    success: 0.987
    effects: {(at plane1 city1): 0.968, (at plane1 city2): 0.968, (fuel-level plane1 fl1): 0.972,
      (fuel-level plane1 fl5): 0.972}
  (zoom plane1 city1 city2 fl1 fl3 fl6):
    success: 0.943
    effects: {(at plane1 city1): 0.973, (at plane1 city2): 0.973, (fuel-level plane1 fl1): 0.996,
      (fuel-level plane1 fl6): 0.996}
  (zoom plane1 city1 city2 fl1 fl4 fl0):
    success: 0.931
    effects: {(at plane1 city1): 0.977, (at plane1 city2): 0.977, (fuel-level plane1 fl1): 0.953,
      (fuel-level plane1 fl0): 0.953}
  (zoom plane1 city1 city2 fl1 fl4 fl1):
    success: 0.93
    effects: {(at plane1 city1): 0.988, (at plane1 city2): 0.988, (fuel-level plane1 fl1): 0.964}
  (zoom plane1 city1 city2 fl1 fl4 fl2):
    success: 0.927
    effects: {(at plane1 city1): 0.992, (at plane1 city2): 0.992, (fuel-level plane1 fl1): 0.955,
      (fuel-level plane1 fl2): 0.955}
  (zoom plane1 city1 city2 fl1 fl4 fl3):
    success: 0.96
    effects: {(at plane1 city1): 0.979, (at plane1 city2): 0.979, (fuel-level plane1 fl1): 0.978,
      (fuel-level plane1 fl3): 0.978}
  (zoom plane1 city1 city2 fl1 fl4 fl4):
    success: 0.948
    effects: {(at plane1 city1): 0.993, (at plane1 city2): 0.993, (fuel-level plane1 fl1): 0.985,
      (fuel-level plane1 fl4): 0.985}
  (zoom plane1 city1 city2 fl1 fl4 fl5):
    success: 0.907
    effects: {(at plane1 city1): 0.986, (at plane1 city2): 0.986, (fuel-level plane1 fl1): 0.989,
      (fuel-level plane1 fl5): 0.989}
  (zoom plane1 city1 city2 fl1 fl4 fl6):
    success: 0.921
    effects: {(at plane1 city1): 0.997, (at plane1 city2): 0.997, (fuel-level plane1 fl1): 0.951,
      (fuel-level plane1 fl6): 0.951}
  (zoom plane1 city1 city2 fl1 fl5 fl0):
    success: 0.967
    effects: {(at plane1 city1): 0.986, (at plane1 city2): 0.986, (fuel-level plane1 fl1): 0.975,
      (fuel-level plane1 fl0): 0.975}
  (zoom plane1 city1 city2 fl1 fl5 fl1):
    success: 0.988
    effects: {(at plane1 city1): 0.986, (at plane1 city2): 0.986, (fuel-level plane1 fl1): 0.984}
  (zoom plane1 city1 city2 fl1 fl5 fl2):
    success: 0.932
    effects: {(at plane1 city1): 0.959, (at plane1 city2): 0.959, (fuel-level plane1 fl1): 0.975,
      (fuel-level plane1 fl2): 0.975}
  (zoom plane1 city1 city2 fl1 fl5 fl3):
    success: 0.925
    effects: {(at plane1 city1): 0.959, (at plane1 city2): 0.959, (fuel-level plane1 fl1): 0.97,
      (fuel-level plane1 fl3): 0.97}
  (zoom plane1 city1 city2 fl1 fl5 fl4):
    success: 0.962
    effects: {(at plane1 city1): 0.958, (at plane1 city2): 0.958, (fuel-level plane1 fl1): 0.953,
      (fuel-level plane1 fl4): 0.953}
  (zoom plane1 city1 city2 fl1 fl5 fl5):
    success: 0.916
    effects: {(at plane1 city1): 0.972, (at plane1 city2): 0.972, (fuel-level plane1 fl1): 0.991,
      (fuel-level plane1 fl5): 0.991}
  (zoom plane1 city1 city2 fl1 fl5 fl6):
    success: 0.915
    effects: {(at plane1 city1): 0.987, (at plane1 city2): 0.987, (fuel-level plane1 fl1): 0.967,
      (fuel-level plane1 fl6): 0.967}
  (zoom plane1 city1 city2 fl1 fl6 fl0):
    success: 0.945
    effects: {(at plane1 city1): 0.984, (at plane1 city2): 0.984, (fuel-level plane1 fl1): 0.984,
      (fuel-level plane1 fl0): 0.984}
  (zoom plane1 city1 city2 fl1 fl6 fl1):
    success: 0.913
    effects: {(at plane1 city1): 0.972, (at plane1 city2): 0.972, (fuel-level plane1 fl1): 0.96}
  (zoom plane1 city1 city2 fl1 fl6 fl2):
    success: 0.989
    effects: {(at plane1 city1): 0.962, (at plane1 city2): 0.962, (fuel-level plane1 fl1): 0.989,
      (fuel-level plane1 fl2): 0.989}
  (zoom plane1 city1 city2 fl1 fl6 fl3):
    success: 0.923
    effects: {(at plane1 city1): 0.97, (at plane1 city2): 0.97, (fuel-level plane1 fl1): 0.956,
      (fuel-level plane1 fl3): 0.956}
  (zoom plane1 city1 city2 fl1 fl6 fl4):
    success: 0.943
    effects: {(at plane1 city1): 0.998, (at plane1 city2): 0.998, (fuel-level plane1 fl1): 0.985,
      (fuel-level plane1 fl4): 0.985}
  (zoom plane1 city1 city2 fl1 fl6 fl5):
    success: 0.936
    effects: {(at plane1 city1): 0.979, (at plane1 city2): 0.979, (fuel-level plane1 fl1): 0.954,
      (fuel-level plane1 fl5): 0.954}
  (zoom plane1 city1 city2 fl1 fl6 fl6):
    success: 0.958
    effects: {(at plane1 city1): 0.964, (at plane1 city2): 0.964, (fuel-level plane1 fl1): 0.969,
      (fuel-level plane1 fl6): 0.969}
  (zoom plane1 city1 city2 fl2 fl0 fl0):
    success: 0.971
    effects: {(at plane1 city1): 0.971, (at plane1 city2): 0.971, (fuel-level plane1 fl2): 0.99,
      (fuel-level plane1 fl0): 0.99}
  (zoom plane1 city1 city2 fl2 fl0 fl1):
    success: 0.929
    effects: {(at plane1 city1): 0.99, (at plane1 city2): 0.99, (fuel-level plane1 fl2): 0.956,
      (fuel-level plane1 fl1): 0.956}
  (zoom plane1 city1 city2 fl2 fl0 fl2):
    success: 0.953
    effects: {(at plane1 city1): 0.959, (at plane1 city2): 0.959, (fuel-level plane1 fl2): 0.985}
  (zoom plane1 city1 city2 fl2 fl0 fl3):
    success: 0.949
    effects: {(at plane1 city1): 0.954, (at plane1 city2): 0.954, (fuel-level plane1 fl2): 0.995,
      (fuel-level plane1 fl3): 0.995}
  (zoom plane1 city1 city2 fl2 fl0 fl4):
    success: 0.912
    effects: {(at plane1 city1): 0.956, (at plane1 city2): 0.956, (fuel-level plane1 fl2): 0.966,
      (fuel-level plane1 fl4): 0.966}
  (zoom plane1 city1 city2 fl2 fl0 fl5):
    success: 0.988
    effects: {(at plane1 city1): 0.957, (at plane1 city2): 0.957, (fuel-level plane1 fl2): 0.959,
      (fuel-level plane1 fl5): 0.959}
  (zoom plane1 city1 city2 fl2 fl0 fl6):
    success: 0.942
    effects: {(at plane1 city1): 0.96, (at plane1 city2): 0.96, (fuel-level plane1 fl2): 0.957,
      (fuel-level plane1 fl6): 0.957}
  (zoom plane1 city1 city2 fl2 fl1 fl0):
    success: 0.985
    effects: {(at plane1 city1): 0.973, (at plane1 city2): 0.973, (fuel-level plane1 fl2): 0.965,
      (fuel-level plane1 fl0): 0.965}
  (zoom plane1 city1 city2 fl2 fl1 fl1):
    success: 0.958
    effects: {(at plane1 city1): 0.996, (at plane1 city2): 0.996, (fuel-level plane1 fl2): 0.996,
      (fuel-level plane1 fl1): 0.996}
  (zoom plane1 city1 city2 fl2 fl1 fl2):
    success: 0.909
    effects: {(at plane1 city1): 0.959, (at plane1 city2): 0.959, (fuel-level plane1 fl2): 0.968}
  (zoom plane1 city1 city2 fl2 fl1 fl3):
    success: 0.985
    effects: {(at plane1 city1): 0.966, (at plane1 city2): 0.966, (fuel-level plane1 fl2): 0.999,
      (fuel-level plane1 fl3): 0.999}
  (zoom plane1 city1 city2 fl2 fl1 fl4):
    success: 0.984
    effects: {(at plane1 city1): 0.968, (at plane1 city2): 0.968, (fuel-level plane1 fl2): 0.957,
      (fuel-level plane1 fl4): 0.957}
  (zoom plane1 city1 city2 fl2 fl1 fl5):
    success: 0.927
    effects: {(at plane1 city1): 0.996, (at plane1 city2): 0.996, (fuel-level plane1 fl2): 0.976,
      (fuel-level plane1 fl5): 0.976}
  (zoom plane1 city1 city2 fl2 fl1 fl6):
    success: 0.982
    effects: {(at plane1 city1): 0.977, (at plane1 city2): 0.977, (fuel-level plane1 fl2): 0.979,
      (fuel-level plane1 fl6): 0.979}
  (zoom plane1 city1 city2 fl2 fl2 fl0):
    success: 0.952
    effects: {(at plane1 city1): 0.96, (at plane1 city2): 0.96, (fuel-level plane1 fl2): 0.96,
      (fuel-level plane1 fl0): 0.96}
  (zoom plane1 city1 city2 fl2 fl2 fl1):
    success: 0.946
    effects: {(at plane1 city1): 0.984, (at plane1 city2): 0.984, (fuel-level plane1 fl2): 0.977,
      (fuel-level plane1 fl1): 0.977}
  (zoom plane1 city1 city2 fl2 fl2 fl2):
    success: 0.925
    effects: {(at plane1 city1): 0.954, (at plane1 city2): 0.954, (fuel-level plane1 fl2): 0.986}
  (zoom plane1 city1 city2 fl2 fl2 fl3):
    success: 0.928
    effects: {(at plane1 city1): 0.959, (at plane1 city2): 0.959, (fuel-level plane1 fl2): 0.989,
      (fuel-level plane1 fl3): 0.989}
  (zoom plane1 city1 city2 fl2 fl2 fl4):
    success: 0.91
    effects: {(at plane1 city1): 0.991, (at plane1 city2): 0.991, (fuel-level plane1 fl2): 0.951,
      (fuel-level plane1 fl4): 0.951}
  (zoom plane1 city1 city2 fl2 fl2 fl5):
    success: 0.913
    effects: {(at plane1 city1): 0.961, (at plane1 city2): 0.961, (fuel-level plane1 fl2): 0.951,
      (fuel-level plane1 fl5): 0.951}
  (zoom plane1 city1 city2 fl2 fl2 fl6):
    success: 0.988
    effects: {(at plane1 city1): 0.955, (at plane1 city2): 0.955}
  (zoom plane1 city1 city2 fl2 fl3 fl0):
    success: 0.91
    effects: {(at plane1 city1): 0.997, (at plane1 city2): 0.997, (fuel-level plane1 fl2): 0.979,
      (fuel-level plane1 fl0): 0.979}
  (zoom plane1 city1 city2 fl2 fl3 fl1):
    success: 0.923
    effects: {(at plane1 city1): 0.991, (at plane1 city2): 0.991, (fuel-level plane1 fl2): 0.993,
      (fuel-level plane1 fl1): 0.993}
  (zoom plane1 city1 city2 fl2 fl3 fl2):
    success: 0.989
    effects: {(at plane1 city1): 0.973, (at plane1 city2): 0.973, (fuel-level plane1 fl2): 0.994}
  (zoom plane1 city1 city2 fl2 fl3 fl3):
    success: 0.91
    effects: {(at plane1 city1): 0.972, (at plane1 city2): 0.972, (fuel-level plane1 fl2): 0.983,
      (fuel-level plane1 fl3): 0.983}
  (zoom plane1 city1 city2 fl2 fl3 fl4):
    success: 0.958
    effects: {(at plane1 city1): 0.994, (at plane1 city2): 0.994, (fuel-level plane1 fl2): 0.974,
      (fuel-level plane1 fl4): 0.974}
  (zoom plane1 city1 city2 fl2 fl3 fl5):
    success: 0.965
    effects: {(at plane1 city1): 0.97, (at plane1 city2): 0.97, (fuel-level plane1 fl2): 0.996,
      (fuel-level plane1 fl5): 0.996}
  (zoom plane1 city1 city2 fl2 fl3 fl6):
    success: 0.978
    effects: {(at plane1 city1): 0.954, (at plane1 city2): 0.954, (fuel-level plane1 fl2): 0.97,
      (fuel-level plane1 fl6): 0.97}
  (zoom plane1 city1 city2 fl2 fl4 fl0):
    success: 0.931
    effects: {(at plane1 city1): 0.959, (at plane1 city2): 0.959, (fuel-level plane1 fl2): 0.981,
      (fuel-level plane1 fl0): 0.981}
  (zoom plane1 city1 city2 fl2 fl4 fl1):
    success: 0.952
    effects: {(at plane1 city1): 0.957, (at plane1 city2): 0.957, (fuel-level plane1 fl2): 0.964,
      (fuel-level plane1 fl1): 0.964}
  (zoom plane1 city1 city2 fl2 fl4 fl2):
    success: 0.91
    effects: {(at plane1 city1): 0.972, (at plane1 city2): 0.972, (fuel-level plane1 fl2): 0.966}
  (zoom plane1 city1 city2 fl2 fl4 fl3):
    success: 0.944
    effects: {(at plane1 city1): 0.966, (at plane1 city2): 0.966, (fuel-level plane1 fl2): 0.988,
      (fuel-level plane1 fl3): 0.988}
  (zoom plane1 city1 city2 fl2 fl4 fl4):
    success: 0.962
    effects: {(at plane1 city1): 0.993, (at plane1 city2): 0.993, (fuel-level plane1 fl2): 0.971,
      (fuel-level plane1 fl4): 0.971}
  (zoom plane1 city1 city2 fl2 fl4 fl5):
    success: 0.948
    effects: {(at plane1 city1): 0.959, (at plane1 city2): 0.959, (fuel-level plane1 fl2): 0.961,
      (fuel-level plane1 fl5): 0.961}
  (zoom plane1 city1 city2 fl2 fl4 fl6):
    success: 0.928
    effects: {(at plane1 city1): 0.963, (at plane1 city2): 0.963, (fuel-level plane1 fl2): 0.968,
      (fuel-level plane1 fl6): 0.968}
  (zoom plane1 city1 city2 fl2 fl5 fl0):
    success: 0.925
    effects: {(at plane1 city1): 0.998, (at plane1 city2): 0.998, (fuel-level plane1 fl2): 0.993,
      (fuel-level plane1 fl0): 0.993}
  (zoom plane1 city1 city2 fl2 fl5 fl1):
    success: 0.922
    effects: {(at plane1 city1): 0.977, (at plane1 city2): 0.977, (fuel-level plane1 fl2): 0.966,
      (fuel-level plane1 fl1): 0.966}
  (zoom plane1 city1 city2 fl2 fl5 fl2):
    success: 0.903
    effects: {(at plane1 city1): 0.963, (at plane1 city2): 0.963, (fuel-level plane1 fl2): 0.993}
  (zoom plane1 city1 city2 fl2 fl5 fl3):
    success: 0.901
    effects: {(at plane1 city1): 0.995, (at plane1 city2): 0.995, (fuel-level plane1 fl2): 0.951,
      (fuel-level plane1 fl3): 0.951}
  (zoom plane1 city1 city2 fl2 fl5 fl4):
    success: 0.976
    effects: {(at plane1 city1): 0.987, (at plane1 city2): 0.987, (fuel-level plane1 fl2): 0.965,
      (fuel-level plane1 fl4): 0.965}
  (zoom plane1 city1 city2 fl2 fl5 fl5):
    success: 0.981
    effects: {(at plane1 city1): 0.986, (at plane1 city2): 0.986, (fuel-level plane1 fl2): 0.976,
      (fuel-level plane1 fl5): 0.976}
  (zoom plane1 city1 city2 fl2 fl5 fl6):
    success: 0.911
    effects: {(at plane1 city1): 0.974, (at plane1 city2): 0.974, (fuel-level plane1 fl2): 0.978,
      (fuel-level plane1 fl6): 0.978}
  (zoom plane1 city1 city2 fl2 fl6 fl0):
    success: 0.926
    effects: {(at plane1 city1): 0.963, (at plane1 city2): 0.963, (fuel-level plane1 fl2): 0.987,
      (fuel-level plane1 fl0): 0.987}
  (zoom plane1 city1 city2 fl2 fl6 fl1):
    success: 0.971
    effects: {(at plane1 city1): 0.964, (at plane1 city2): 0.964, (fuel-level plane1 fl2): 0.951,
      (fuel-level plane1 fl1): 0.951}
  (zoom plane1 city1 city2 fl2 fl6 fl2):
    success: 0.932
    effects: {(at plane1 city1): 0.956, (at plane1 city2): 0.956, (fuel-level plane1 fl2): 0.97}
  (zoom plane1 city1 city2 fl2 fl6 fl3):
    success: 0.929
    effects: {(at plane1 city1): 0.979, (at plane1 city2): 0.979, (fuel-level plane1 fl2): 0.955,
      (fuel-level plane1 fl3): 0.955}
  (zoom plane1 city1 city2 fl2 fl6 fl4):
    success: 0.976
    effects: {(at plane1 city1): 0.953, (at plane1 city2): 0.953, (fuel-level plane1 fl2): 0.978,
      (fuel-level plane1 fl4): 0.978}
  (zoom plane1 city1 city2 fl2 fl6 fl5):
    success: 0.969
    effects: {(at plane1 city1): 0.977, (at plane1 city2): 0.977, (fuel-level plane1 fl2): 0.953,
      (fuel-level plane1 fl5): 0.953}
  (zoom plane1 city1 city2 fl2 fl6 fl6):
    success: 0.939
    effects: {(at plane1 city1): 0.97, (at plane1 city2): 0.97, (fuel-level plane1 fl2): 0.99,
      (fuel-level plane1 fl6): 0.99}
  (zoom plane1 city1 city2 fl3 fl0 fl0):
    success: 0.973
    effects: {(at plane1 city1): 0.964, (at plane1 city2): 0.964, (fuel-level plane1 fl3): 0.951,
      (fuel-level plane1 fl0): 0.951}
  (zoom plane1 city1 city2 fl3 fl0 fl1):
    success: 0.948
    effects: {(at plane1 city1): 0.989, (at plane1 city2): 0.989, (fuel-level plane1 fl3): 0.998,
      (fuel-level plane1 fl1): 0.998}
  (zoom plane1 city1 city2 fl3 fl0 fl2):
    success: 0.955
    effects: {(at plane1 city1): 0.968, (at plane1 city2): 0.968, (fuel-level plane1 fl3): 0.956,
      (fuel-level plane1 fl2): 0.956}
  (zoom plane1 city1 city2 fl3 fl0 fl3):
    success: 0.989
    effects: {(at plane1 city1): 0.973, (at plane1 city2): 0.973, (fuel-level plane1 fl3): 0.975}
  (zoom plane1 city1 city2 fl3 fl0 fl4):
    success: 0.973
    effects: {(at plane1 city1): 0.993, (at plane1 city2): 0.993, (fuel-level plane1 fl3): 0.989,
      (fuel-level plane1 fl4): 0.989}
  (zoom plane1 city1 city2 fl3 fl0 fl5):
    success: 0.905
    effects: {(at plane1 city1): 0.952, (at plane1 city2): 0.952, (fuel-level plane1 fl3): 0.955,
      (fuel-level plane1 fl5): 0.955}
  (zoom plane1 city1 city2 fl3 fl0 fl6):
    success: 0.905
    effects: {(at plane1 city1): 0.97, (at plane1 city2): 0.97, (fuel-level plane1 fl3): 0.983,
      (fuel-level plane1 fl6): 0.983}
  (zoom plane1 city1 city2 fl3 fl1 fl0):
    success: 0.954
    effects: {(at plane1 city1): 0.963, (at plane1 city2): 0.963, (fuel-level plane1 fl3): 0.953,
      (fuel-level plane1 fl0): 0.953}
  (zoom plane1 city1 city2 fl3 fl1 fl1):
    success: 0.915
    effects: {(at plane1 city1): 0.969, (at plane1 city2): 0.969, (fuel-level plane1 fl3): 0.954,
      (fuel-level plane1 fl1): 0.954}
  (zoom plane1 city1 city2 fl3 fl1 fl2):
    success: 0.9
    effects: {(at plane1 city1): 0.964, (at plane1 city2): 0.964, (fuel-level plane1 fl3): 0.987,
      (fuel-level plane1 fl2): 0.987}
  (zoom plane1 city1 city2 fl3 fl1 fl3):
    success: 0.981
    effects: {(at plane1 city1): 0.978, (at plane1 city2): 0.978, (fuel-level plane1 fl3): 0.975}
  (zoom plane1 city1 city2 fl3 fl1 fl4):
    success: 0.932
    effects: {(at plane1 city1): 0.97, (at plane1 city2): 0.97, (fuel-level plane1 fl3): 0.962,
      (fuel-level plane1 fl4): 0.962}
  (zoom plane1 city1 city2 fl3 fl1 fl5):
    success: 0.966
    effects: {(at plane1 city1): 0.983, (at plane1 city2): 0.983, (fuel-level plane1 fl3): 0.992,
      (fuel-level plane1 fl5): 0.992}
  (zoom plane1 city1 city2 fl3 fl1 fl6):
    success: 0.988
    effects: {(at plane1 city1): 0.996, (at plane1 city2): 0.996, (fuel-level plane1 fl3): 0.991,
      (fuel-level plane1 fl6): 0.991}
  (zoom plane1 city1 city2 fl3 fl2 fl0):
    success: 0.986
    effects: {(at plane1 city1): 0.951, (at plane1 city2): 0.951, (fuel-level plane1 fl3): 0.964,
      (fuel-level plane1 fl0): 0.964}
  (zoom plane1 city1 city2 fl3 fl2 fl1):
    success: 0.96
    effects: {(at plane1 city1): 0.996, (at plane1 city2): 0.996, (fuel-level plane1 fl3): 0.973,
      (fuel-level plane1 fl1): 0.973}
  (zoom plane1 city1 city2 fl3 fl2 fl2):
    success: 0.933
    effects: {(at plane1 city1): 0.998, (at plane1 city2): 0.998, (fuel-level plane1 fl3): 0.968,
      (fuel-level plane1 fl2): 0.968}
  (zoom plane1 city1 city2 fl3 fl2 fl3):
    success: 0.983
    effects: {(at plane1 city1): 0.981, (at plane1 city2): 0.981, (fuel-level plane1 fl3): 0.991}
  (zoom plane1 city1 city2 fl3 fl2 fl4):
    success: 0.98
    effects: {(at plane1 city1): 0.99, (at plane1 city2): 0.99, (fuel-level plane1 fl3): 0.995,
      (fuel-level plane1 fl4): 0.995}
  (zoom plane1 city1 city2 fl3 fl2 fl5):
    success: 0.936
    effects: {(at plane1 city1): 0.965, (at plane1 city2): 0.965, (fuel-level plane1 fl3): 0.992,
      (fuel-level plane1 fl5): 0.992}
  (zoom plane1 city1 city2 fl3 fl2 fl6):
    success: 0.95
    effects: {(at plane1 city1): 0.967, (at plane1 city2): 0.967, (fuel-level plane1 fl3): 0.978,
      (fuel-level plane1 fl6): 0.978}
  (zoom plane1 city1 city2 fl3 fl3 fl0):
    success: 0.933
    effects: {(at plane1 city1): 0.955, (at plane1 city2): 0.955, (fuel-level plane1 fl3): 0.969,
      (fuel-level plane1 fl0): 0.969}
  (zoom plane1 city1 city2 fl3 fl3 fl1):
    success: 0.966
    effects: {(at plane1 city1): 0.969, (at plane1 city2): 0.969, (fuel-level plane1 fl3): 0.984,
      (fuel-level plane1 fl1): 0.984}
  (zoom plane1 city1 city2 fl3 fl3 fl2):
    success: 0.911
    effects: {(at plane1 city1): 0.992, (at plane1 city2): 0.992, (fuel-level plane1 fl3): 0.964,
      (fuel-level plane1 fl2): 0.964}
  (zoom plane1 city1 city2 fl3 fl3 fl3):
    success: 0.932
    effects: {(at plane1 city1): 0.988, (at plane1 city2): 0.988, (fuel-level plane1 fl3): 0.979}
  (zoom plane1 city1 city2 fl3 fl3 fl4):
    success: 0.918
    effects: {(at plane1 city1): 0.993, (at plane1 city2): 0.993, (fuel-level plane1 fl3): 0.957,
      (fuel-level plane1 fl4): 0.957}
  (zoom plane1 city1 city2 fl3 fl3 fl5):
    success: 0.974
    effects: {(at plane1 city1): 0.97, (at plane1 city2): 0.97, (fuel-level plane1 fl3): 0.993,
      (fuel-level plane1 fl5): 0.993}
  (zoom plane1 city1 city2 fl3 fl3 fl6):
    success: 0.976
    effects: {(at plane1 city1): 0.953, (at plane1 city2): 0.953, (fuel-level plane1 fl3): 0.955,
      (fuel-level plane1 fl6): 0.955}
  (zoom plane1 city1 city2 fl3 fl4 fl0):
    success: 0.9
    effects: {(at plane1 city1): 0.977, (at plane1 city2): 0.977, (fuel-level plane1 fl3): 0.997,
      (fuel-level plane1 fl0): 0.997}
  (zoom plane1 city1 city2 fl3 fl4 fl1):
    success: 0.968
    effects: {(at plane1 city1): 0.961, (at plane1 city2): 0.961, (fuel-level plane1 fl3): 0.993,
      (fuel-level plane1 fl1): 0.993}
  (zoom plane1 city1 city2 fl3 fl4 fl2):
    success: 0.939
    effects: {(at plane1 city1): 0.982, (at plane1 city2): 0.982, (fuel-level plane1 fl3): 0.986,
      (fuel-level plane1 fl2): 0.986}
  (zoom plane1 city1 city2 fl3 fl4 fl3):
    success: 0.941
    effects: {(at plane1 city1): 0.972, (at plane1 city2): 0.972, (fuel-level plane1 fl3): 0.952}
  (zoom plane1 city1 city2 fl3 fl4 fl4):
    success: 0.974
    effects: {(fuel-level plane1 fl3): 0.965, (fuel-level plane1 fl4): 0.965}
  (zoom plane1 city1 city2 fl3 fl4 fl5):
    success: 0.931
    effects: {(at plane1 city1): 0.997, (at plane1 city2): 0.997, (fuel-level plane1 fl3): 0.963,
      (fuel-level plane1 fl5): 0.963}
  (zoom plane1 city1 city2 fl3 fl4 fl6):
    success: 0.902
    effects: {(at plane1 city1): 0.984, (at plane1 city2): 0.984, (fuel-level plane1 fl3): 0.98,
      (fuel-level plane1 fl6): 0.98}
  (zoom plane1 city1 city2 fl3 fl5 fl0):
    success: 0.903
    effects: {(at plane1 city1): 0.983, (at plane1 city2): 0.983, (fuel-level plane1 fl3): 0.986,
      (fuel-level plane1 fl0): 0.986}
  (zoom plane1 city1 city2 fl3 fl5 fl1):
    success: 0.922
    effects: {(at plane1 city1): 0.988, (at plane1 city2): 0.988, (fuel-level plane1 fl3): 0.987,
      (fuel-level plane1 fl1): 0.987}
  (zoom plane1 city1 city2 fl3 fl5 fl2):
    success: 0.912
    effects: {(at plane1 city1): 0.979, (at plane1 city2): 0.979, (fuel-level plane1 fl3): 0.954,
      (fuel-level plane1 fl2): 0.954}
  (zoom plane1 city1 city2 fl3 fl5 fl3):
    success: 0.977
    effects: {(at plane1 city1): 0.988, (at plane1 city2): 0.988, (fuel-level plane1 fl3): 0.991}
  (zoom plane1 city1 city2 fl3 fl5 fl4):
    success: 0.923
    effects: {(at plane1 city1): 0.958, (at plane1 city2): 0.958, (fuel-level plane1 fl3): 0.971,
      (fuel-level plane1 fl4): 0.971}
  (zoom plane1 city1 city2 fl3 fl5 fl5):
    success: 0.985
    effects: {(at plane1 city1): 0.99, (at plane1 city2): 0.99, (fuel-level plane1 fl3): 0.981,
      (fuel-level plane1 fl5): 0.981}
  (zoom plane1 city1 city2 fl3 fl5 fl6):
    success: 0.927
    effects: {(at plane1 city1): 0.972, (at plane1 city2): 0.972, (fuel-level plane1 fl3): 0.954,
      (fuel-level plane1 fl6): 0.954}
  (zoom plane1 city1 city2 fl3 fl6 fl0):
    success: 0.906
    effects: {(at plane1 city1): 0.953, (at plane1 city2): 0.953, (fuel-level plane1 fl3): 0.961,
      (fuel-level plane1 fl0): 0.961}
  (zoom plane1 city1 city2 fl3 fl6 fl1):
    success: 0.943
    effects: {(at plane1 city1): 0.989, (at plane1 city2): 0.989, (fuel-level plane1 fl3): 0.971,
      (fuel-level plane1 fl1): 0.971}
  (zoom plane1 city1 city2 fl3 fl6 fl2):
    success: 0.952
    effects: {(at plane1 city1): 0.965, (at plane1 city2): 0.965, (fuel-level plane1 fl3): 0.998,
      (fuel-level plane1 fl2): 0.998}
  (zoom plane1 city1 city2 fl3 fl6 fl3):
    success: 0.963
    effects: {(at plane1 city1): 0.967, (at plane1 city2): 0.967, (fuel-level plane1 fl3): 0.991}
  (zoom plane1 city1 city2 fl3 fl6 fl4):
    success: 0.965
    effects: {(at plane1 city1): 0.995, (at plane1 city2): 0.995, (fuel-level plane1 fl3): 0.966,
      (fuel-level plane1 fl4): 0.966}
  (zoom plane1 city1 city2 fl3 fl6 fl5):
    success: 0.933
    effects: {(at plane1 city1): 0.975, (at plane1 city2): 0.975, (fuel-level plane1 fl3): 0.985,
      (fuel-level plane1 fl5): 0.985}
  (zoom plane1 city1 city2 fl3 fl6 fl6):
    success: 0.902
    effects: {(at plane1 city1): 0.979, (at plane1 city2): 0.979, (fuel-level plane1 fl3): 0.997,
      (fuel-level plane1 fl6): 0.997}
  (zoom plane1 city1 city2 fl4 fl0 fl0):
    success: 0.909
    effects: {(at plane1 city1): 0.987, (at plane1 city2): 0.987, (fuel-level plane1 fl4): 0.997,
      (fuel-level plane1 fl0): 0.997}
  (zoom plane1 city1 city2 fl4 fl0 fl1):
    success: 0.968
    effects: {(at plane1 city1): 0.987, (at plane1 city2): 0.987, (fuel-level plane1 fl4): 0.953,
      (fuel-level plane1 fl1): 0.953}
  (zoom plane1 city1 city2 fl4 fl0 fl2):
    success: 0.909
    effects: {(at plane1 city1): 0.973, (at plane1 city2): 0.973, (fuel-level plane1 fl4): 0.995,
      (fuel-level plane1 fl2): 0.995}
  (zoom plane1 city1 city2 fl4 fl0 fl3):
    success: 0.971
    effects: {(at plane1 city1): 0.955, (at plane1 city2): 0.955, (fuel-level plane1 fl4): 0.964,
      (fuel-level plane1 fl3): 0.964}
  (zoom plane1 city1 city2 fl4 fl0 fl4):
    success: 0.91
    effects: {(at plane1 city1): 0.975, (at plane1 city2): 0.975, (fuel-level plane1 fl4): 0.984}
  (zoom plane1 city1 city2 fl4 fl0 fl5):
    success: 0.927
    effects: {(at plane1 city1): 0.955, (at plane1 city2): 0.955, (fuel-level plane1 fl4): 0.956,
      (fuel-level plane1 fl5): 0.956}
  (zoom plane1 city1 city2 fl4 fl0 fl6):
    success: 0.954
    effects: {(at plane1 city1): 0.953, (at plane1 city2): 0.953, (fuel-level plane1 fl4): 0.963,
      (fuel-level plane1 fl6): 0.963}
  (zoom plane1 city1 city2 fl4 fl1 fl0):
    success: 0.975
    effects: {(at plane1 city1): 0.969, (at plane1 city2): 0.969, (fuel-level plane1 fl4): 0.99,
      (fuel-level plane1 fl0): 0.99}
  (zoom plane1 city1 city2 fl4 fl1 fl1):
    success: 0.949
    effects: {(at plane1 city1): 0.996, (at plane1 city2): 0.996, (fuel-level plane1 fl4): 0.964,
      (fuel-level plane1 fl1): 0.964}
  (zoom plane1 city1 city2 fl4 fl1 fl2):
    success: 0.939
    effects: {(at plane1 city1): 0.974, (at plane1 city2): 0.974, (fuel-level plane1 fl4): 0.979,
      (fuel-level plane1 fl2): 0.979}
  (zoom plane1 city1 city2 fl4 fl1 fl3):
    success: 0.98
    effects: {(at plane1 city1): 0.977, (at plane1 city2): 0.977, (fuel-level plane1 fl4): 0.999,
      (fuel-level plane1 fl3): 0.999}
  (zoom plane1 city1 city2 fl4 fl1 fl4):
    success: 0.949
    effects: {(fuel-level plane1 fl4): 0.951}
  (zoom plane1 city1 city2 fl4 fl1 fl5):
    success: 0.99
    effects: {(at plane1 city1): 0.983, (at plane1 city2): 0.983, (fuel-level plane1 fl4): 0.986,
      (fuel-level plane1 fl5): 0.986}
  (zoom plane1 city1 city2 fl4 fl1 fl6):
    success: 0.958
    effects: {(at plane1 city1): 0.987, (at plane1 city2): 0.987, (fuel-level plane1 fl4): 0.953,
      (fuel-level plane1 fl6): 0.953}
  (zoom plane1 city1 city2 fl4 fl2 fl0):
    success: 0.912
    effects: {(at plane1 city1): 0.958, (at plane1 city2): 0.958, (fuel-level plane1 fl4): 0.982,
      (fuel-level plane1 fl0): 0.982}
  (zoom plane1 city1 city2 fl4 fl2 fl1):
    success: 0.925
    effects: {(at plane1 city1): 0.987, (at plane1 city2): 0.987, (fuel-level plane1 fl4): 0.976,
      (fuel-level plane1 fl1): 0.976}
  (zoom plane1 city1 city2 fl4 fl2 fl2):
    success: 0.978
    effects: {(at plane1 city1): 0.975, (at plane1 city2): 0.975, (fuel-level plane1 fl4): 0.956,
      (fuel-level plane1 fl2): 0.956}
  (zoom plane1 city1 city2 fl4 fl2 fl3):
    success: 0.925
    effects: {(at plane1 city1): 0.996, (at plane1 city2): 0.996, (fuel-level plane1 fl4): 0.956,
      (fuel-level plane1 fl3): 0.956}
  (zoom plane1 city1 city2 fl4 fl2 fl4):
    success: 0.959
    effects: {(at plane1 city1): 0.984, (at plane1 city2): 0.984, (fuel-level plane1 fl4): 0.994}
  (zoom plane1 city1 city2 fl4 fl2 fl5):
    success: 0.978
    effects: {(at plane1 city1): 0.963, (at plane1 city2): 0.963, (fuel-level plane1 fl4): 0.994,
      (fuel-level plane1 fl5): 0.994}
  (zoom plane1 city1 city2 fl4 fl2 fl6):
    success: 0.936
    effects: {(at plane1 city1): 0.981, (at plane1 city2): 0.981, (fuel-level plane1 fl4): 0.985,
      (fuel-level plane1 fl6): 0.985}
  (zoom plane1 city1 city2 fl4 fl3 fl0):
    success: 0.989
    effects: {(at plane1 city1): 0.955, (at plane1 city2): 0.955, (fuel-level plane1 fl4): 0.959,
      (fuel-level plane1 fl0): 0.959}
  (zoom plane1 city1 city2 fl4 fl3 fl1):
    success: 0.938
    effects: {(at plane1 city1): 0.994, (at plane1 city2): 0.994, (fuel-level plane1 fl4): 0.974,
      (fuel-level plane1 fl1): 0.974}
  (zoom plane1 city1 city2 fl4 fl3 fl2):
    success: 0.989
    effects: {(at plane1 city1): 0.983, (at plane1 city2): 0.983, (fuel-level plane1 fl4): 0.986,
      (fuel-level plane1 fl2): 0.986}
  (zoom plane1 city1 city2 fl4 fl3 fl3):
    success: 0.951
    effects: {(at plane1 city1): 0.957, (at plane1 city2): 0.957, (fuel-level plane1 fl4): 0.96,
      (fuel-level plane1 fl3): 0.96}
  (zoom plane1 city1 city2 fl4 fl3 fl4):
    success: 0.968
    effects: {(at plane1 city1): 0.99, (at plane1 city2): 0.99, (fuel-level plane1 fl4): 0.999}
  (zoom plane1 city1 city2 fl4 fl3 fl5):
    success: 0.949
    effects: {(at plane1 city1): 0.972, (at plane1 city2): 0.972, (fuel-level plane1 fl4): 0.979,
      (fuel-level plane1 fl5): 0.979}
  (zoom plane1 city1 city2 fl4 fl3 fl6):
    success: 0.961
    effects: {(at plane1 city1): 0.978, (at plane1 city2): 0.978, (fuel-level plane1 fl4): 0.967,
      (fuel-level plane1 fl6): 0.967}
  (zoom plane1 city1 city2 fl4 fl4 fl0):
    success: 0.935
    effects: {(at plane1 city1): 0.967, (at plane1 city2): 0.967, (fuel-level plane1 fl4): 0.999,
      (fuel-level plane1 fl0): 0.999}
  (zoom plane1 city1 city2 fl4 fl4 fl1):
    success: 0.932
    effects: {(at plane1 city1): 0.986, (at plane1 city2): 0.986, (fuel-level plane1 fl4): 0.991,
      (fuel-level plane1 fl1): 0.991}
  (zoom plane1 city1 city2 fl4 fl4 fl2):
    success: 0.915
    effects: {(at plane1 city1): 0.956, (at plane1 city2): 0.956, (fuel-level plane1 fl4): 0.964,
      (fuel-level plane1 fl2): 0.964}
  (zoom plane1 city1 city2 fl4 fl4 fl3):
    success: 0.913
    effects: {(at plane1 city1): 0.971, (at plane1 city2): 0.971, (fuel-level plane1 fl4): 0.967,
      (fuel-level plane1 fl3): 0.967}
  (zoom plane1 city1 city2 fl4 fl4 fl4):
    success: 0.933
    effects: {(at plane1 city1): 0.99, (at plane1 city2): 0.99, (fuel-level plane1 fl4): 0.995}
  (zoom plane1 city1 city2 fl4 fl4 fl5):
    success: 0.975
    effects: {(fuel-level plane1 fl4): 0.976, (fuel-level plane1 fl5): 0.976}
  (zoom plane1 city1 city2 fl4 fl4 fl6):
    success: 0.942
    effects: {(at plane1 city1): 0.976, (at plane1 city2): 0.976, (fuel-level plane1 fl4): 0.964,
      (fuel-level plane1 fl6): 0.964}
  (zoom plane1 city1 city2 fl4 fl5 fl0):
    success: 0.98
    effects: {(at plane1 city1): 0.972, (at plane1 city2): 0.972, (fuel-level plane1 fl4): 0.996,
      (fuel-level plane1 fl0): 0.996}
  (zoom plane1 city1 city2 fl4 fl5 fl1):
    success: 0.981
    effects: {(at plane1 city1): 0.954, (at plane1 city2): 0.954, (fuel-level plane1 fl4): 0.979,
      (fuel-level plane1 fl1): 0.979}
  (zoom plane1 city1 city2 fl4 fl5 fl2):
    success: 0.963
    effects: {(at plane1 city1): 0.981, (at plane1 city2): 0.981, (fuel-level plane1 fl4): 0.957,
      (fuel-level plane1 fl2): 0.957}
  (zoom plane1 city1 city2 fl4 fl5 fl3):
    success: 0.979
    effects: {(at plane1 city1): 0.996, (at plane1 city2): 0.996, (fuel-level plane1 fl4): 0.969,
      (fuel-level plane1 fl3): 0.969}
  (zoom plane1 city1 city2 fl4 fl5 fl4):
    success: 0.953
    effects: {(at plane1 city1): 0.967, (at plane1 city2): 0.967, (fuel-level plane1 fl4): 0.991}
  (zoom plane1 city1 city2 fl4 fl5 fl5):
    success: 0.985
    effects: {(at plane1 city1): 0.982, (at plane1 city2): 0.982, (fuel-level plane1 fl4): 0.991,
      (fuel-level plane1 fl5): 0.991}
  (zoom plane1 city1 city2 fl4 fl5 fl6):
    success: 0.943
    effects: {(at plane1 city1): 0.985, (at plane1 city2): 0.985, (fuel-level plane1 fl4): 0.971,
      (fuel-level plane1 fl6): 0.971}
  (zoom plane1 city1 city2 fl4 fl6 fl0):
    success: 0.96
    effects: {(at plane1 city1): 0.979, (at plane1 city2): 0.979, (fuel-level plane1 fl4): 0.97,
      (fuel-level plane1 fl0): 0.97}
  (zoom plane1 city1 city2 fl4 fl6 fl1):
    success: 0.951
    effects: {(at plane1 city1): 0.962, (at plane1 city2): 0.962, (fuel-level plane1 fl4): 0.967,
      (fuel-level plane1 fl1): 0.967}
  (zoom plane1 city1 city2 fl4 fl6 fl2):
    success: 0.907
    effects: {(at plane1 city1): 0.981, (at plane1 city2): 0.981, (fuel-level plane1 fl4): 0.955,
      (fuel-level plane1 fl2): 0.955}
  (zoom plane1 city1 city2 fl4 fl6 fl3):
    success: 0.951
    effects: {(at plane1 city1): 0.969, (at plane1 city2): 0.969, (fuel-level plane1 fl4): 0.966,
      (fuel-level plane1 fl3): 0.966}
  (zoom plane1 city1 city2 fl4 fl6 fl4):
    success: 0.934
    effects: {(at plane1 city1): 0.954, (at plane1 city2): 0.954, (fuel-level plane1 fl4): 0.971}
  (zoom plane1 city1 city2 fl4 fl6 fl5):
    success: 0.942
    effects: {(at plane1 city1): 0.96, (at plane1 city2): 0.96, (fuel-level plane1 fl4): 0.958,
      (fuel-level plane1 fl5): 0.958}
  (zoom plane1 city1 city2 fl4 fl6 fl6):
    success: 0.903
    effects: {(at plane1 city1): 0.986, (at plane1 city2): 0.986, (fuel-level plane1 fl4): 0.993,
      (fuel-level plane1 fl6): 0.993}
  (zoom plane1 city1 city2 fl5 fl0 fl0):
    success: 0.912
    effects: {(at plane1 city1): 0.956, (at plane1 city2): 0.956, (fuel-level plane1 fl5): 0.959,
      (fuel-level plane1 fl0): 0.959}
  (zoom plane1 city1 city2 fl5 fl0 fl1):
    success: 0.98
    effects: {(at plane1 city1): 0.966, (at plane1 city2): 0.966, (fuel-level plane1 fl5): 0.974,
      (fuel-level plane1 fl1): 0.974}
  (zoom plane1 city1 city2 fl5 fl0 fl2):
    success: 0.914
    effects: {(at plane1 city1): 0.992, (at plane1 city2): 0.992, (fuel-level plane1 fl5): 0.951,
      (fuel-level plane1 fl2): 0.951}
  (zoom plane1 city1 city2 fl5 fl0 fl3):
    success: 0.97
    effects: {(at plane1 city1): 0.969, (at plane1 city2): 0.969, (fuel-level plane1 fl5): 0.983,
      (fuel-level plane1 fl3): 0.983}
  (zoom plane1 city1 city2 fl5 fl0 fl4):
    success: 0.96
    effects: {(at plane1 city1): 0.961, (at plane1 city2): 0.961, (fuel-level plane1 fl5): 0.992,
      (fuel-level plane1 fl4): 0.992}
  (zoom plane1 city1 city2 fl5 fl0 fl5):
    success: 0.916
    effects: {(at plane1 city1): 0.959, (at plane1 city2): 0.959, (fuel-level plane1 fl5): 0.981}
  (zoom plane1 city1 city2 fl5 fl0 fl6):
    success: 0.949
    effects: {(at plane1 city1): 0.961, (at plane1 city2): 0.961, (fuel-level plane1 fl5): 0.994,
      (fuel-level plane1 fl6): 0.994}
  (zoom plane1 city1 city2 fl5 fl1 fl0):
    success: 0.905
    effects: {(at plane1 city1): 0.953, (at plane1 city2): 0.953, (fuel-level plane1 fl5): 0.967,
      (fuel-level plane1 fl0): 0.967}
  (zoom plane1 city1 city2 fl5 fl1 fl1):
    success: 0.906
    effects: {(at plane1 city1): 0.986, (at plane1 city2): 0.986, (fuel-level plane1 fl5): 0.99,
      (fuel-level plane1 fl1): 0.99}
  (zoom plane1 city1 city2 fl5 fl1 fl2):
    success: 0.924
    effects: {(at plane1 city1): 0.963, (at plane1 city2): 0.963, (fuel-level plane1 fl5): 0.963,
      (fuel-level plane1 fl2): 0.963}
  (zoom plane1 city1 city2 fl5 fl1 fl3):
    success: 0.917
    effects: {(at plane1 city1): 0.976, (at plane1 city2): 0.976, (fuel-level plane1 fl5): 0.996,
      (fuel-level plane1 fl3): 0.996}
  (zoom plane1 city1 city2 fl5 fl1 fl4):
    success: 0.92
    effects: {(at plane1 city1): 0.984, (at plane1 city2): 0.984, (fuel-level plane1 fl5): 0.981,
      (fuel-level plane1 fl4): 0.981}
  (zoom plane1 city1 city2 fl5 fl1 fl5):
    success: 0.932
    effects: {(at plane1 city1): 0.963, (at plane1 city2): 0.963, (fuel-level plane1 fl5): 0.961}
  (zoom plane1 city1 city2 fl5 fl1 fl6):
    success: 0.941
    effects: {(at plane1 city1): 0.967, (at plane1 city2): 0.967}
  (zoom plane1 city1 city2 fl5 fl2 fl0):
    success: 0.981
    effects: {(at plane1 city1): 0.966, (at plane1 city2): 0.966, (fuel-level plane1 fl5): 0.993,
      (fuel-level plane1 fl0): 0.993}
  (zoom plane1 city1 city2 fl5 fl2 fl1):
    success: 0.938
    effects: {(at plane1 city1): 0.966, (at plane1 city2): 0.966, (fuel-level plane1 fl5): 0.963,
      (fuel-level plane1 fl1): 0.963}
  (zoom plane1 city1 city2 fl5 fl2 fl2):
    success: 0.97
    effects: {(at plane1 city1): 0.997, (at plane1 city2): 0.997, (fuel-level plane1 fl5): 0.987,
      (fuel-level plane1 fl2): 0.987}
  (zoom plane1 city1 city2 fl5 fl2 fl3):
    success: 0.974
    effects: {(at plane1 city1): 0.955, (at plane1 city2): 0.955, (fuel-level plane1 fl5): 0.991,
      (fuel-level plane1 fl3): 0.991}
  (zoom plane1 city1 city2 fl5 fl2 fl4):
    success: 0.937
    effects: {(at plane1 city1): 0.977, (at plane1 city2): 0.977, (fuel-level plane1 fl5): 0.966,
      (fuel-level plane1 fl4): 0.966}
  (zoom plane1 city1 city2 fl5 fl2 fl5):
    success: 0.974
    effects: {(at plane1 city1): 0.961, (at plane1 city2): 0.961, (fuel-level plane1 fl5): 0.958}
  (zoom plane1 city1 city2 fl5 fl2 fl6):
    success: 0.92
    effects: {(at plane1 city1): 0.978, (at plane1 city2): 0.978, (fuel-level plane1 fl5): 0.979,
      (fuel-level plane1 fl6): 0.979}
  (zoom plane1 city1 city2 fl5 fl3 fl0):
    success: 0.937
    effects: {(fuel-level plane1 fl5): 0.98, (fuel-level plane1 fl0): 0.98}
  (zoom plane1 city1 city2 fl5 fl3 fl1):
    success: 0.961
    effects: {(at plane1 city1): 0.991, (at plane1 city2): 0.991, (fuel-level plane1 fl5): 0.966,
      (fuel-level plane1 fl1): 0.966}
  (zoom plane1 city1 city2 fl5 fl3 fl2):
    success: 0.961
    effects: {(at plane1 city1): 0.983, (at plane1 city2): 0.983, (fuel-level plane1 fl5): 0.953,
      (fuel-level plane1 fl2): 0.953}
  (zoom plane1 city1 city2 fl5 fl3 fl3):
    success: 0.966
    effects: {(at plane1 city1): 0.999, (at plane1 city2): 0.999, (fuel-level plane1 fl5): 0.954,
      (fuel-level plane1 fl3): 0.954}
  (zoom plane1 city1 city2 fl5 fl3 fl4):
    success: 0.96
    effects: {(at plane1 city1): 0.982, (at plane1 city2): 0.982, (fuel-level plane1 fl5): 0.989,
      (fuel-level plane1 fl4): 0.989}
  (zoom plane1 city1 city2 fl5 fl3 fl5):
    success: 0.954
    effects: {(at plane1 city1): 0.97, (at plane1 city2): 0.97, (fuel-level plane1 fl5): 0.97}
  (zoom plane1 city1 city2 fl5 fl3 fl6):
    success: 0.944
    effects: {(at plane1 city1): 0.97, (at plane1 city2): 0.97, (fuel-level plane1 fl5): 0.975,
      (fuel-level plane1 fl6): 0.975}
  (zoom plane1 city1 city2 fl5 fl4 fl0):
    success: 0.954
    effects: {(at plane1 city1): 0.977, (at plane1 city2): 0.977, (fuel-level plane1 fl5): 0.994,
      (fuel-level plane1 fl0): 0.994}
  (zoom plane1 city1 city2 fl5 fl4 fl1):
    success: 0.961
    effects: {(at plane1 city1): 0.985, (at plane1 city2): 0.985, (fuel-level plane1 fl5): 0.994,
      (fuel-level plane1 fl1): 0.994}
  (zoom plane1 city1 city2 fl5 fl4 fl2):
    success: 0.945
    effects: {(at plane1 city1): 0.974, (at plane1 city2): 0.974, (fuel-level plane1 fl5): 0.995,
      (fuel-level plane1 fl2): 0.995}
  (zoom plane1 city1 city2 fl5 fl4 fl3):
    success: 0.954
    effects: {(at plane1 city1): 0.989, (at plane1 city2): 0.989, (fuel-level plane1 fl5): 0.976,
      (fuel-level plane1 fl3): 0.976}
  (zoom plane1 city1 city2 fl5 fl4 fl4):
    success: 0.918
    effects: {(at plane1 city1): 0.99, (at plane1 city2): 0.99, (fuel-level plane1 fl5): 0.999,
      (fuel-level plane1 fl4): 0.999}
  (zoom plane1 city1 city2 fl5 fl4 fl5):
    success: 0.973
    effects: {(at plane1 city1): 0.958, (at plane1 city2): 0.958, (fuel-level plane1 fl5): 0.957}
  (zoom plane1 city1 city2 fl5 fl4 fl6):
    success: 0.939
    effects: {(at plane1 city1): 0.957, (at plane1 city2): 0.957, (fuel-level plane1 fl5): 0.961,
      (fuel-level plane1 fl6): 0.961}
  (zoom plane1 city1 city2 fl5 fl5 fl0):
    success: 0.961
    effects: {(at plane1 city1): 0.999, (at plane1 city2): 0.999, (fuel-level plane1 fl5): 0.982,
      (fuel-level plane1 fl0): 0.982}
  (zoom plane1 city1 city2 fl5 fl5 fl1):
    success: 0.955
    effects: {(at plane1 city1): 0.983, (at plane1 city2): 0.983, (fuel-level plane1 fl5): 0.973,
      (fuel-level plane1 fl1): 0.973}
  (zoom plane1 city1 city2 fl5 fl5 fl2):
    success: 0.947
    effects: {(at plane1 city1): 0.977, (at plane1 city2): 0.977, (fuel-level plane1 fl5): 0.988,
      (fuel-level plane1 fl2): 0.988}
  (zoom plane1 city1 city2 fl5 fl5 fl3):
    success: 0.913
    effects: {(at plane1 city1): 0.995, (at plane1 city2): 0.995, (fuel-level plane1 fl5): 0.976,
      (fuel-level plane1 fl3): 0.976}
  (zoom plane1 city1 city2 fl5 fl5 fl4):
    success: 0.964
    effects: {(at plane1 city1): 0.974, (at plane1 city2): 0.974, (fuel-level plane1 fl5): 0.957,
      (fuel-level plane1 fl4): 0.957}
  (zoom plane1 city1 city2 fl5 fl5 fl5):
    success: 0.922
    effects: {(at plane1 city1): 0.976, (at plane1 city2): 0.976, (fuel-level plane1 fl5): 0.953}
  (zoom plane1 city1 city2 fl5 fl5 fl6):
    success: 0.982
    effects: {(at plane1 city1): 0.994, (at plane1 city2): 0.994, (fuel-level plane1 fl5): 0.961,
      (fuel-level plane1 fl6): 0.961}
  (zoom plane1 city1 city2 fl5 fl6 fl0):
    success: 0.988
    effects: {(at plane1 city1): 0.964, (at plane1 city2): 0.964, (fuel-level plane1 fl5): 0.96,
      (fuel-level plane1 fl0): 0.96}
  (zoom plane1 city1 city2 fl5 fl6 fl1):
    success: 0.985
    effects: {(at plane1 city1): 0.974, (at plane1 city2): 0.974, (fuel-level plane1 fl5): 0.965,
      (fuel-level plane1 fl1): 0.965}
  (zoom plane1 city1 city2 fl5 fl6 fl2):
    success: 0.967
    effects: {(at plane1 city1): 0.973, (at plane1 city2): 0.973, (fuel-level plane1 fl5): 0.962,
      (fuel-level plane1 fl2): 0.962}
  (zoom plane1 city1 city2 fl5 fl6 fl3):
    success: 0.984
    effects: {(at plane1 city1): 0.994, (at plane1 city2): 0.994, (fuel-level plane1 fl5): 0.958,
      (fuel-level plane1 fl3): 0.958}
  (zoom plane1 city1 city2 fl5 fl6 fl4):
    success: 0.928
    effects: {(at plane1 city1): 0.979, (at plane1 city2): 0.979, (fuel-level plane1 fl5): 0.994,
      (fuel-level plane1 fl4): 0.994}
  (zoom plane1 city1 city2 fl5 fl6 fl5):
    success: 0.98
    effects: {(at plane1 city1): 0.967, (at plane1 city2): 0.967, (fuel-level plane1 fl5): 0.973}
  (zoom plane1 city1 city2 fl5 fl6 fl6):
    success: 0.921
    effects: {(at plane1 city1): 0.955, (at plane1 city2): 0.955, (fuel-level plane1 fl5): 0.997,
      (fuel-level plane1 fl6): 0.997}
  (zoom plane1 city1 city2 fl6 fl0 fl0):
    success: 0.972
    effects: {(at plane1 city1): 0.999, (at plane1 city2): 0.999, (fuel-level plane1 fl6): 0.978,
      (fuel-level plane1 fl0): 0.978}
  (zoom plane1 city1 city2 fl6 fl0 fl1):
    success: 0.901
    effects: {(at plane1 city1): 0.982, (at plane1 city2): 0.982, (fuel-level plane1 fl6): 0.975,
      (fuel-level plane1 fl1): 0.975}
  (zoom plane1 city1 city2 fl6 fl0 fl2):
    success: 0.915
    effects: {(at plane1 city1): 0.992, (at plane1 city2): 0.992, (fuel-level plane1 fl6): 0.967,
      (fuel-level plane1 fl2): 0.967}
  (zoom plane1 city1 city2 fl6 fl0 fl3):
    success: 0.94
    effects: {(at plane1 city1): 0.992, (at plane1 city2): 0.992, (fuel-level plane1 fl6): 0.98,
      (fuel-level plane1 fl3): 0.98}
  (zoom plane1 city1 city2 fl6 fl0 fl4):
    success: 0.958
    effects: {(at plane1 city1): 0.968, (at plane1 city2): 0.968, (fuel-level plane1 fl6): 0.958,
      (fuel-level plane1 fl4): 0.958}
  (zoom plane1 city1 city2 fl6 fl0 fl5):
    success: 0.915
    effects: {(at plane1 city1): 0.986, (at plane1 city2): 0.986, (fuel-level plane1 fl6): 0.986,
      (fuel-level plane1 fl5): 0.986}
  (zoom plane1 city1 city2 fl6 fl0 fl6):
    success: 0.935
    effects: {(at plane1 city1): 0.978, (at plane1 city2): 0.978, (fuel-level plane1 fl6): 0.996}
  (zoom plane1 city1 city2 fl6 fl1 fl0):
    success: 0.922
    effects: {(at plane1 city1): 0.977, (at plane1 city2): 0.977, (fuel-level plane1 fl6): 0.992,
      (fuel-level plane1 fl0): 0.992}
  (zoom plane1 city1 city2 fl6 fl1 fl1):
    success: 0.984
    effects: {(at plane1 city1): 0.965, (at plane1 city2): 0.965, (fuel-level plane1 fl6): 0.969,
      (fuel-level plane1 fl1): 0.969}
  (zoom plane1 city1 city2 fl6 fl1 fl2):
    success: 0.933
    effects: {(at plane1 city1): 0.962, (at plane1 city2): 0.962, (fuel-level plane1 fl6): 0.982,
      (fuel-level plane1 fl2): 0.982}
  (zoom plane1 city1 city2 fl6 fl1 fl3):
    success: 0.987
    effects: {(at plane1 city1): 0.995, (at plane1 city2): 0.995, (fuel-level plane1 fl6): 0.979,
      (fuel-level plane1 fl3): 0.979}
  (zoom plane1 city1 city2 fl6 fl1 fl4):
    success: 0.979
    effects: {(at plane1 city1): 0.957, (at plane1 city2): 0.957, (fuel-level plane1 fl6): 0.969,
      (fuel-level plane1 fl4): 0.969}
  (zoom plane1 city1 city2 fl6 fl1 fl5):
    success: 0.938
    effects: {(at plane1 city1): 0.988, (at plane1 city2): 0.988, (fuel-level plane1 fl6): 0.989,
      (fuel-level plane1 fl5): 0.989}
  (zoom plane1 city1 city2 fl6 fl1 fl6):
    success: 0.918
    effects: {(at plane1 city1): 0.968, (at plane1 city2): 0.968, (fuel-level plane1 fl6): 0.954}
  (zoom plane1 city1 city2 fl6 fl2 fl0):
    success: 0.912
    effects: {(at plane1 city1): 0.953, (at plane1 city2): 0.953, (fuel-level plane1 fl6): 0.99,
      (fuel-level plane1 fl0): 0.99}
  (zoom plane1 city1 city2 fl6 fl2 fl1):
    success: 0.971
    effects: {(at plane1 city1): 0.952, (at plane1 city2): 0.952, (fuel-level plane1 fl6): 0.985,
      (fuel-level plane1 fl1): 0.985}
  (zoom plane1 city1 city2 fl6 fl2 fl2):
    success: 0.913
    effects: {(at plane1 city1): 0.972, (at plane1 city2): 0.972, (fuel-level plane1 fl6): 0.964,
      (fuel-level plane1 fl2): 0.964}
  (zoom plane1 city1 city2 fl6 fl2 fl3):
    success: 0.952
    effects: {(at plane1 city1): 0.973, (at plane1 city2): 0.973, (fuel-level plane1 fl6): 0.998,
      (fuel-level plane1 fl3): 0.998}
  (zoom plane1 city1 city2 fl6 fl2 fl4):
    success: 0.986
    effects: {(at plane1 city1): 0.958, (at plane1 city2): 0.958, (fuel-level plane1 fl6): 0.977,
      (fuel-level plane1 fl4): 0.977}
  (zoom plane1 city1 city2 fl6 fl2 fl5):
    success: 0.984
    effects: {(at plane1 city1): 0.998, (at plane1 city2): 0.998, (fuel-level plane1 fl6): 0.987,
      (fuel-level plane1 fl5): 0.987}
  (zoom plane1 city1 city2 fl6 fl2 fl6):
    success: 0.959
    effects: {(at plane1 city1): 0.982, (at plane1 city2): 0.982, (fuel-level plane1 fl6): 0.964}
  (zoom plane1 city1 city2 fl6 fl3 fl0):
    success: 0.963
    effects: {(at plane1 city1): 0.975, (at plane1 city2): 0.975, (fuel-level plane1 fl6): 0.966,
      (fuel-level plane1 fl0): 0.966}
  (zoom plane1 city1 city2 fl6 fl3 fl1):
    success: 0.939
    effects: {(at plane1 city1): 0.955, (at plane1 city2): 0.955, (fuel-level plane1 fl6): 0.964,
      (fuel-level plane1 fl1): 0.964}
  (zoom plane1 city1 city2 fl6 fl3 fl2):
    success: 0.974
    effects: {(at plane1 city1): 0.964, (at plane1 city2): 0.964, (fuel-level plane1 fl6): 0.957,
      (fuel-level plane1 fl2): 0.957}
  (zoom plane1 city1 city2 fl6 fl3 fl3):
    success: 0.982
    effects: {(at plane1 city1): 0.956, (at plane1 city2): 0.956, (fuel-level plane1 fl6): 0.956,
      (fuel-level plane1 fl3): 0.956}
  (zoom plane1 city1 city2 fl6 fl3 fl4):
    success: 0.934
    effects: {(at plane1 city1): 0.961, (at plane1 city2): 0.961, (fuel-level plane1 fl6): 0.986,
      (fuel-level plane1 fl4): 0.986}
  (zoom plane1 city1 city2 fl6 fl3 fl5):
    success: 0.949
    effects: {(at plane1 city1): 0.968, (at plane1 city2): 0.968, (fuel-level plane1 fl6): 0.989,
      (fuel-level plane1 fl5): 0.989}
  (zoom plane1 city1 city2 fl6 fl3 fl6):
    success: 0.952
    effects: {(at plane1 city1): 0.997, (at plane1 city2): 0.997, (fuel-level plane1 fl6): 0.998}
  (zoom plane1 city1 city2 fl6 fl4 fl0):
    success: 0.909
    effects: {(at plane1 city1): 0.961, (at plane1 city2): 0.961, (fuel-level plane1 fl6): 0.997,
      (fuel-level plane1 fl0): 0.997}
  (zoom plane1 city1 city2 fl6 fl4 fl1):
    success: 0.912
    effects: {(at plane1 city1): 0.999, (at plane1 city2): 0.999, (fuel-level plane1 fl6): 0.989,
      (fuel-level plane1 fl1): 0.989}
  (zoom plane1 city1 city2 fl6 fl4 fl2):
    success: 0.964
    effects: {(at plane1 city1): 0.982, (at plane1 city2): 0.982, (fuel-level plane1 fl6): 0.971,
      (fuel-level plane1 fl2): 0.971}
  (zoom plane1 city1 city2 fl6 fl4 fl3):
    success: 0.931
    effects: {(at plane1 city1): 0.976, (at plane1 city2): 0.976, (fuel-level plane1 fl6): 0.979,
      (fuel-level plane1 fl3): 0.979}
  (zoom plane1 city1 city2 fl6 fl4 fl4):
    success: 0.986
    effects: {(at plane1 city1): 0.985, (at plane1 city2): 0.985, (fuel-level plane1 fl6): 0.982,
      (fuel-level plane1 fl4): 0.982}
  (zoom plane1 city1 city2 fl6 fl4 fl5):
    success: 0.986
    effects: {(at plane1 city1): 0.964, (at plane1 city2): 0.964, (fuel-level plane1 fl6): 0.951,
      (fuel-level plane1 fl5): 0.951}
  (zoom plane1 city1 city2 fl6 fl4 fl6):
    success: 0.943
    effects: {(at plane1 city1): 0.971, (at plane1 city2): 0.971, (fuel-level plane1 fl6): 0.982}
  (zoom plane1 city1 city2 fl6 fl5 fl0):
    success: 0.903
    effects: {(at plane1 city1): 0.975, (at plane1 city2): 0.975, (fuel-level plane1 fl6): 0.958,
      (fuel-level plane1 fl0): 0.958}
  (zoom plane1 city1 city2 fl6 fl5 fl1):
    success: 0.983
    effects: {(at plane1 city1): 0.973, (at plane1 city2): 0.973, (fuel-level plane1 fl6): 0.977,
      (fuel-level plane1 fl1): 0.977}
  (zoom plane1 city1 city2 fl6 fl5 fl2):
    success: 0.927
    effects: {(at plane1 city1): 0.965, (at plane1 city2): 0.965, (fuel-level plane1 fl6): 0.983,
      (fuel-level plane1 fl2): 0.983}
  (zoom plane1 city1 city2 fl6 fl5 fl3):
    success: 0.976
    effects: {(at plane1 city1): 0.997, (at plane1 city2): 0.997, (fuel-level plane1 fl6): 0.997,
      (fuel-level plane1 fl3): 0.997}
  (zoom plane1 city1 city2 fl6 fl5 fl4):
    success: 0.95
    effects: {(at plane1 city1): 0.99, (at plane1 city2): 0.99, (fuel-level plane1 fl6): 0.975,
      (fuel-level plane1 fl4): 0.975}
  (zoom plane1 city1 city2 fl6 fl5 fl5):
    success: 0.931
    effects: {(at plane1 city1): 0.993, (at plane1 city2): 0.993, (fuel-level plane1 fl6): 0.968,
      (fuel-level plane1 fl5): 0.968}
  (zoom plane1 city1 city2 fl6 fl5 fl6):
    success: 0.936
    effects: {(at plane1 city1): 0.989, (at plane1 city2): 0.989, (fuel-level plane1 fl6): 0.99}
  (zoom plane1 city1 city2 fl6 fl6 fl0):
    success: 0.955
    effects: {(at plane1 city1): 0.978, (at plane1 city2): 0.978, (fuel-level plane1 fl6): 0.967,
      (fuel-level plane1 fl0): 0.967}
  (zoom plane1 city1 city2 fl6 fl6 fl1):
    success: 0.913
    effects: {(at plane1 city1): 0.977, (at plane1 city2): 0.977, (fuel-level plane1 fl6): 0.962,
      (fuel-level plane1 fl1): 0.962}
  (zoom plane1 city1 city2 fl6 fl6 fl2):
    success: 0.925
    effects: {(at plane1 city1): 0.959, (at plane1 city2): 0.959, (fuel-level plane1 fl6): 0.957,
      (fuel-level plane1 fl2): 0.957}
  (zoom plane1 city1 city2 fl6 fl6 fl3):
    success: 0.973
    effects: {(at plane1 city1): 0.957, (at plane1 city2): 0.957, (fuel-level plane1 fl6): 0.988,
      (fuel-level plane1 fl3): 0.988}
  (zoom plane1 city1 city2 fl6 fl6 fl4):
    success: 0.93
    effects: {(at plane1 city1): 0.982, (at plane1 city2): 0.982, (fuel-level plane1 fl6): 0.955,
      (fuel-level plane1 fl4): 0.955}
  (zoom plane1 city1 city2 fl6 fl6 fl5):
    success: 0.99
    effects: {(at plane1 city1): 0.967, (at plane1 city2): 0.967, (fuel-level plane1 fl6): 0.957,
      (fuel-level plane1 fl5): 0.957}
  (zoom plane1 city1 city2 fl6 fl6 fl6):
    success: 0.961
    effects: {(at plane1 city1): 0.958, (at plane1 city2): 0.958, (fuel-level plane1 fl6): 0.952}
  (zoom plane1 city2 city0 fl0 fl0 fl0):
    success: 0.935
    effects: {(at plane1 city2): 0.994, (at plane1 city0): 0.994, (fuel-level plane1 fl0): 0.957}
  (zoom plane1 city2 city0 fl0 fl0 fl1):
    success: 0.955
    effects: {(at plane1 city2): 0.974, (at plane1 city0): 0.974, (fuel-level plane1 fl0): 0.986,
      (fuel-level plane1 fl1): 0.986}
  (zoom plane1 city2 city0 fl0 fl0 fl2):
    success: 0.901
    effects: {(at plane1 city2): 0.985, (at plane1 city0): 0.985, (fuel-level plane1 fl0): 0.952,
      (fuel-level plane1 fl2): 0.952}
  (zoom plane1 city2 city0 fl0 fl0 fl3):
    success: 0.972
    effects: {(at plane1 city2): 0.992, (at plane1 city0): 0.992, (fuel-level plane1 fl0): 0.989,
      (fuel-level plane1 fl3): 0.989}
  (zoom plane1 city2 city0 fl0 fl0 fl4):
    success: 0.909
    effects: {(at plane1 city2): 0.974, (at plane1 city0): 0.974, (fuel-level plane1 fl0): 0.954,
      (fuel-level plane1 fl4): 0.954}
  (zoom plane1 city2 city0 fl0 fl0 fl5):
    success: 0.972
    effects: {(at plane1 city2): 0.958, (at plane1 city0): 0.958, (fuel-level plane1 fl0): 0.991,
      (fuel-level plane1 fl5): 0.991}
  (zoom plane1 city2 city0 fl0 fl0 fl6):
    success: 0.91
    effects: {(at plane1 city2): 0.953, (at plane1 city0): 0.953, (fuel-level plane1 fl0): 0.992,
      (fuel-level plane1 fl6): 0.992}
  (zoom plane1 city2 city0 fl0 fl1 fl0):
    success: 0.988
    effects: {(at plane1 city2): 0.991, (at plane1 city0): 0.991, (fuel-level plane1 fl0): 0.956}
  (zoom plane1 city2 city0 fl0 fl1 fl1):
    success: 0.94
    effects: {(at plane1 city2): 0.953, (at plane1 city0): 0.953, (fuel-level plane1 fl0): 0.979,
      (fuel-level plane1 fl1): 0.979}
  (zoom plane1 city2 city0 fl0 fl1 fl2):
    success: 0.906
    effects: {(at plane1 city2): 0.984, (at plane1 city0): 0.984, (fuel-level plane1 fl0): 0.985,
      (fuel-level plane1 fl2): 0.985}
  (zoom plane1 city2 city0 fl0 fl1 fl3):
    success: 0.911
    effects: {(at plane1 city2): 0.977, (at plane1 city0): 0.977, (fuel-level plane1 fl0): 0.961,
      (fuel-level plane1 fl3): 0.961}
  (zoom plane1 city2 city0 fl0 fl1 fl4):
    success: 0.904
    effects: {(at plane1 city2): 0.996, (at plane1 city0): 0.996, (fuel-level plane1 fl0): 0.979,
      (fuel-level plane1 fl4): 0.979}
  (zoom plane1 city2 city0 fl0 fl1 fl5):
    success: 0.939
    effects: {(at plane1 city2): 0.975, (at plane1 city0): 0.975, (fuel-level plane1 fl0): 0.992,
      (fuel-level plane1 fl5): 0.992}
  (zoom plane1 city2 city0 fl0 fl1 fl6):
    success: 0.917
    effects: {(at plane1 city2): 0.984, (at plane1 city0): 0.984, (fuel-level plane1 fl0): 0.982,
      (fuel-level plane1 fl6): 0.982}
  (zoom plane1 city2 city0 fl0 fl2 fl0):
    success: 0.953
    effects: {(at plane1 city2): 0.999, (at plane1 city0): 0.999, (fuel-level plane1 fl0): 0.981}
  (zoom plane1 city2 city0 fl0 fl2 fl1):
    success: 0.965
    effects: {(at plane1 city2): 0.991, (at plane1 city0): 0.991, (fuel-level plane1 fl0): 0.982,
      (fuel-level plane1 fl1): 0.982}
  (zoom plane1 city2 city0 fl0 fl2 fl2):
    success: 0.911
    effects: {(at plane1 city2): 0.998, (at plane1 city0): 0.998, (fuel-level plane1 fl0): 0.985,
      (fuel-level plane1 fl2): 0.985}
  (zoom plane1 city2 city0 fl0 fl2 fl3):
    success: 0.961
    effects: {(at plane1 city2): 0.961, (at plane1 city0): 0.961, (fuel-level plane1 fl0): 0.96,
      (fuel-level plane1 fl3): 0.96}
  (zoom plane1 city2 city0 fl0 fl2 fl4):
    success: 0.919
    effects: {(at plane1 city2): 0.996, (at plane1 city0): 0.996, (fuel-level plane1 fl0): 0.976,
      (fuel-level plane1 fl4): 0.976}
  (zoom plane1 city2 city0 fl0 fl2 fl5):
    success: 0.932
    effects: {(at plane1 city2): 0.953, (at plane1 city0): 0.953, (fuel-level plane1 fl0): 0.961,
      (fuel-level plane1 fl5): 0.961}
  (zoom plane1 city2 city0 fl0 fl2 fl6):
    success: 0.917
    effects: {(at plane1 city2): 0.97, (at plane1 city0): 0.97, (fuel-level plane1 fl0): 0.972,
      (fuel-level plane1 fl6): 0.972}
  (zoom plane1 city2 city0 fl0 fl3 fl0):
    success: 0.944
    effects: {(at plane1 city2): 0.982, (at plane1 city0): 0.982, (fuel-level plane1 fl0): 0.964}
  (zoom plane1 city2 city0 fl0 fl3 fl1):
    success: 0.904
    effects: {(at plane1 city2): 0.984, (at plane1 city0): 0.984, (fuel-level plane1 fl0): 0.985,
      (fuel-level plane1 fl1): 0.985}
  (zoom plane1 city2 city0 fl0 fl3 fl2):
    success: 0.946
    effects: {(at plane1 city2): 0.972, (at plane1 city0): 0.972, (fuel-level plane1 fl0): 0.975,
      (fuel-level plane1 fl2): 0.975}
  (zoom plane1 city2 city0 fl0 fl3 fl3):
    success: 0.946
    effects: {(at plane1 city2): 0.984, (at plane1 city0): 0.984, (fuel-level plane1 fl0): 0.952,
      (fuel-level plane1 fl3): 0.952}
  (zoom plane1 city2 city0 fl0 fl3 fl4):
    success: 0.985
    effects: {(at plane1 city2): 0.997, (at plane1 city0): 0.997, (fuel-level plane1 fl0): 0.975,
      (fuel-level plane1 fl4): 0.975}
  (zoom plane1 city2 city0 fl0 fl3 fl5):
    success: 0.973
    effects: {(at plane1 city2): 0.974, (at plane1 city0): 0.974, (fuel-level plane1 fl0): 0.979,
      (fuel-level plane1 fl5): 0.979}
  (zoom plane1 city2 city0 fl0 fl3 fl6):
    success: 0.945
    effects: {(at plane1 city2): 0.967, (at plane1 city0): 0.967, (fuel-level plane1 fl0): 0.954,
      (fuel-level plane1 fl6): 0.954}
  (zoom plane1 city2 city0 fl0 fl4 fl0):
    success: 0.958
    effects: {(at plane1 city2): 0.97, (at plane1 city0): 0.97, (fuel-level plane1 fl0): 0.963}
  (zoom plane1 city2 city0 fl0 fl4 fl1):
    success: 0.98
    effects: {(at plane1 city2): 0.972, (at plane1 city0): 0.972, (fuel-level plane1 fl0): 0.992,
      (fuel-level plane1 fl1): 0.992}
  (zoom plane1 city2 city0 fl0 fl4 fl2):
    success: 0.974
    effects: {(at plane1 city2): 0.991, (at plane1 city0): 0.991, (fuel-level plane1 fl0): 0.953,
      (fuel-level plane1 fl2): 0.953}
  (zoom plane1 city2 city0 fl0 fl4 fl3):
    success: 0.98
    effects: {(at plane1 city2): 0.999, (at plane1 city0): 0.999, (fuel-level plane1 fl0): 0.962,
      (fuel-level plane1 fl3): 0.962}
  (zoom plane1 city2 city0 fl0 fl4 fl4):
    success: 0.963
    effects: {(at plane1 city2): 0.959, (at plane1 city0): 0.959, (fuel-level plane1 fl0): 0.998,
      (fuel-level plane1 fl4): 0.998}
  (zoom plane1 city2 city0 fl0 fl4 fl5):
    success: 0.926
    effects: {(at plane1 city2): 0.977, (at plane1 city0): 0.977, (fuel-level plane1 fl0): 0.955,
      (fuel-level plane1 fl5): 0.955}
  (zoom plane1 city2 city0 fl0 fl4 fl6):
    success: 0.942
    effects: {(at plane1 city2): 0.969, (at plane1 city0): 0.969, (fuel-level plane1 fl0): 0.976,
      (fuel-level plane1 fl6): 0.976}
  (zoom plane1 city2 city0 fl0 fl5 fl0):
    success: 0.972
    effects: {(at plane1 city2): 0.991, (at plane1 city0): 0.991, (fuel-level plane1 fl0): 0.997}
  (zoom plane1 city2 city0 fl0 fl5 fl1):
    success: 0.957
    effects: {(at plane1 city2): 0.968, (at plane1 city0): 0.968, (fuel-level plane1 fl0): 0.973,
      (fuel-level plane1 fl1): 0.973}
  (zoom plane1 city2 city0 fl0 fl5 fl2):
    success: 0.911
    effects: {(at plane1 city2): 0.956, (at plane1 city0): 0.956, (fuel-level plane1 fl0): 0.963,
      (fuel-level plane1 fl2): 0.963}
  (zoom plane1 city2 city0 fl0 fl5 fl3):
    success: 0.917
    effects: {(at plane1 city2): 0.97, (at plane1 city0): 0.97, (fuel-level plane1 fl0): 0.957,
      (fuel-level plane1 fl3): 0.957}
  (zoom plane1 city2 city0 fl0 fl5 fl4):
    success: 0.919
    effects: {(at plane1 city2): 0.994, (at plane1 city0): 0.994, (fuel-level plane1 fl0): 0.983,
      (fuel-level plane1 fl4): 0.983}
  (zoom plane1 city2 city0 fl0 fl5 fl5):
    success: 0.983
    effects: {(at plane1 city2): 0.979, (at plane1 city0): 0.979, (fuel-level plane1 fl0): 0.95,
      (fuel-level plane1 fl5): 0.95}
  (zoom plane1 city2 city0 fl0 fl5 fl6):
    success: 0.968
    effects: {(at plane1 city2): 0.984, (at plane1 city0): 0.984, (fuel-level plane1 fl0): 0.995,
      (fuel-level plane1 fl6): 0.995}
  (zoom plane1 city2 city0 fl0 fl6 fl0):
    success: 0.926
    effects: {(at plane1 city2): 0.968, (at plane1 city0): 0.968, (fuel-level plane1 fl0): 0.959}
  (zoom plane1 city2 city0 fl0 fl6 fl1):
    success: 0.98
    effects: {(at plane1 city2): 0.958, (at plane1 city0): 0.958, (fuel-level plane1 fl0): 0.958,
      (fuel-level plane1 fl1): 0.958}
  (zoom plane1 city2 city0 fl0 fl6 fl2):
    success: 0.989
    effects: {(at plane1 city2): 0.961, (at plane1 city0): 0.961, (fuel-level plane1 fl0): 0.975,
      (fuel-level plane1 fl2): 0.975}
  (zoom plane1 city2 city0 fl0 fl6 fl3):
    success: 0.923
    effects: {(at plane1 city2): 0.999, (at plane1 city0): 0.999, (fuel-level plane1 fl0): 0.965,
      (fuel-level plane1 fl3): 0.965}
  (zoom plane1 city2 city0 fl0 fl6 fl4):
    success: 0.926
    effects: {(at plane1 city2): 0.962, (at plane1 city0): 0.962}
  (zoom plane1 city2 city0 fl0 fl6 fl5):
    success: 0.906
    effects: {(at plane1 city2): 0.994, (at plane1 city0): 0.994, (fuel-level plane1 fl0): 0.992,
      (fuel-level plane1 fl5): 0.992}
  (zoom plane1 city2 city0 fl0 fl6 fl6):
    success: 0.954
    effects: {(at plane1 city2): 0.996, (at plane1 city0): 0.996, (fuel-level plane1 fl0): 0.993,
      (fuel-level plane1 fl6): 0.993}
  (zoom plane1 city2 city0 fl1 fl0 fl0):
    success: 0.953
    effects: {(at plane1 city2): 0.991, (at plane1 city0): 0.991, (fuel-level plane1 fl1): 0.985,
      (fuel-level plane1 fl0): 0.985}
  (zoom plane1 city2 city0 fl1 fl0 fl1):
    success: 0.986
    effects: {(at plane1 city2): 0.978, (at plane1 city0): 0.978, (fuel-level plane1 fl1): 0.953}
  (zoom plane1 city2 city0 fl1 fl0 fl2):
    success: 0.982
    effects: {(at plane1 city2): 0.998, (at plane1 city0): 0.998, (fuel-level plane1 fl1): 0.996,
      (fuel-level plane1 fl2): 0.996}
  (zoom plane1 city2 city0 fl1 fl0 fl3):
    success: 0.939
    effects: {(at plane1 city2): 0.989, (at plane1 city0): 0.989, (fuel-level plane1 fl1): 0.975,
      (fuel-level plane1 fl3): 0.975}
  (zoom plane1 city2 city0 fl1 fl0 fl4):
    success: 0.97
    effects: {(at plane1 city2): 0.971, (at plane1 city0): 0.971, (fuel-level plane1 fl1): 0.974,
      (fuel-level plane1 fl4): 0.974}
  (zoom plane1 city2 city0 fl1 fl0 fl5):
    success: 0.906
    effects: {(at plane1 city2): 0.959, (at plane1 city0): 0.959, (fuel-level plane1 fl1): 0.966,
      (fuel-level plane1 fl5): 0.966}
  (zoom plane1 city2 city0 fl1 fl0 fl6):
    success: 0.95
    effects: {(at plane1 city2): 0.965, (at plane1 city0): 0.965, (fuel-level plane1 fl1): 0.978,
      (fuel-level plane1 fl6): 0.978}
  (zoom plane1 city2 city0 fl1 fl1 fl0):
    success: 0.921
    effects: {(at plane1 city2): 0.972, (at plane1 city0): 0.972, (fuel-level plane1 fl1): 0.999,
      (fuel-level plane1 fl0): 0.999}
  (zoom plane1 city2 city0 fl1 fl1 fl1):
    success: 0.985
    effects: {(at plane1 city2): 0.974, (at plane1 city0): 0.974, (fuel-level plane1 fl1): 0.965}
  (zoom plane1 city2 city0 fl1 fl1 fl2):
    success: 0.981
    effects: {(at plane1 city2): 0.996, (at plane1 city0): 0.996, (fuel-level plane1 fl1): 0.986,
      (fuel-level plane1 fl2): 0.986}
  (zoom plane1 city2 city0 fl1 fl1 fl3):
    success: 0.907
    effects: {(at plane1 city2): 0.971, (at plane1 city0): 0.971, (fuel-level plane1 fl1): 0.962,
      (fuel-level plane1 fl3): 0.962}
  (zoom plane1 city2 city0 fl1 fl1 fl4):
    success: 0.921
    effects: {(at plane1 city2): 0.998, (at plane1 city0): 0.998, (fuel-level plane1 fl1): 0.988,
      (fuel-level plane1 fl4): 0.988}
  (zoom plane1 city2 city0 fl1 fl1 fl5):
    success: 0.954
    effects: {(at plane1 city2): 0.998, (at plane1 city0): 0.998, (fuel-level plane1 fl1): 0.96,
      (fuel-level plane1 fl5): 0.96}
  (zoom plane1 city2 city0 fl1 fl1 fl6):
    success: 0.91
    effects: {(at plane1 city2): 0.982, (at plane1 city0): 0.982, (fuel-level plane1 fl1): 0.954,
      (fuel-level plane1 fl6): 0.954}
  (zoom plane1 city2 city0 fl1 fl2 fl0):
    success: 0.969
    effects: {(at plane1 city2): 0.966, (at plane1 city0): 0.966, (fuel-level plane1 fl1): 0.979,
      (fuel-level plane1 fl0): 0.979}
  (zoom plane1 city2 city0 fl1 fl2 fl1):
    success: 0.935
    effects: {(at plane1 city2): 0.95, (at plane1 city0): 0.95, (fuel-level plane1 fl1): 0.988}
  (zoom plane1 city2 city0 fl1 fl2 fl2):
    success: 0.942
    effects: {(at plane1 city2): 0.96, (at plane1 city0): 0.96, (fuel-level plane1 fl1): 0.967,
      (fuel-level plane1 fl2): 0.967}
  (zoom plane1 city2 city0 fl1 fl2 fl3):
    success: 0.911
    effects: {(at plane1 city2): 0.985, (at plane1 city0): 0.985, (fuel-level plane1 fl1): 0.954,
      (fuel-level plane1 fl3): 0.954}
  (zoom plane1 city2 city0 fl1 fl2 fl4):
    success: 0.925
    effects: {(at plane1 city2): 0.998, (at plane1 city0): 0.998, (fuel-level plane1 fl1): 0.97,
      (fuel-level plane1 fl4): 0.97}
  (zoom plane1 city2 city0 fl1 fl2 fl5):
    success: 0.911
    effects: {(at plane1 city2): 0.994, (at plane1 city0): 0.994, (fuel-level plane1 fl1): 0.955,
      (fuel-level plane1 fl5): 0.955}
  (zoom plane1 city2 city0 fl1 fl2 fl6):
    success: 0.968
    effects: {(at plane1 city2): 0.956, (at plane1 city0): 0.956, (fuel-level plane1 fl1): 0.962,
      (fuel-level plane1 fl6): 0.962}
  (zoom plane1 city2 city0 fl1 fl3 fl0):
    success: 0.909
    effects: {(at plane1 city2): 0.991, (at plane1 city0): 0.991, (fuel-level plane1 fl1): 0.99,
      (fuel-level plane1 fl0): 0.99}
  (zoom plane1 city2 city0 fl1 fl3 fl1):
    success: 0.969
    effects: {(at plane1 city2): 0.989, (at plane1 city0): 0.989}
  (zoom plane1 city2 city0 fl1 fl3 fl2):
    success: 0.925
    effects: {(at plane1 city2): 0.968, (at plane1 city0): 0.968, (fuel-level plane1 fl1): 0.961,
      (fuel-level plane1 fl2): 0.961}
  (zoom plane1 city2 city0 fl1 fl3 fl3):
    success: 0.957
    effects: {(at plane1 city2): 0.984, (at plane1 city0): 0.984, (fuel-level plane1 fl1): 0.996,
      (fuel-level plane1 fl3): 0.996}
  (zoom plane1 city2 city0 fl1 fl3 fl4):
    success: 0.948
    effects: {(at plane1 city2): 0.97, (at plane1 city0): 0.97, (fuel-level plane1 fl1): 0.969,
      (fuel-level plane1 fl4): 0.969}
  (zoom plane1 city2 city0 fl1 fl3 fl5):
    success: 0.981
    effects: {(at plane1 city2): 0.988, (at plane1 city0): 0.988}
  (zoom plane1 city2 city0 fl1 fl3 fl6):
    success: 0.951
    effects: {(at plane1 city2): 0.974, (at plane1 city0): 0.974, (fuel-level plane1 fl1): 0.991,
      (fuel-level plane1 fl6): 0.991}
  (zoom plane1 city2 city0 fl1 fl4 fl0):
    success: 0.912
    effects: {(at plane1 city2): 0.952, (at plane1 city0): 0.952, (fuel-level plane1 fl1): 0.988,
      (fuel-level plane1 fl0): 0.988}
  (zoom plane1 city2 city0 fl1 fl4 fl1):
    success: 0.968
    effects: {(at plane1 city2): 0.97, (at plane1 city0): 0.97, (fuel-level plane1 fl1): 0.96}
  (zoom plane1 city2 city0 fl1 fl4 fl2):
    success: 0.942
    effects: {(at plane1 city2): 0.995, (at plane1 city0): 0.995, (fuel-level plane1 fl1): 0.999,
      (fuel-level plane1 fl2): 0.999}
  (zoom plane1 city2 city0 fl1 fl4 fl3):
    success: 0.912
    effects: {(at plane1 city2): 0.953, (at plane1 city0): 0.953, (fuel-level plane1 fl1): 0.977,
      (fuel-level plane1 fl3): 0.977}
  (zoom plane1 city2 city0 fl1 fl4 fl4):
    success: 0.925
    effects: {(at plane1 city2): 0.997, (at plane1 city0): 0.997, (fuel-level plane1 fl1): 0.972,
      (fuel-level plane1 fl4): 0.972}
  (zoom plane1 city2 city0 fl1 fl4 fl5):
    success: 0.969
    effects: {(at plane1 city2): 0.997, (at plane1 city0): 0.997, (fuel-level plane1 fl1): 0.954,
      (fuel-level plane1 fl5): 0.954}
  (zoom plane1 city2 city0 fl1 fl4 fl6):
    success: 0.963
    effects: {(at plane1 city2): 0.978, (at plane1 city0): 0.978, (fuel-level plane1 fl1): 0.993,
      (fuel-level plane1 fl6): 0.993}
  (zoom plane1 city2 city0 fl1 fl5 fl0):
    success: 0.96
    effects: {(at plane1 city2): 0.991, (at plane1 city0): 0.991, (fuel-level plane1 fl1): 0.966,
      (fuel-level plane1 fl0): 0.966}
  (zoom plane1 city2 city0 fl1 fl5 fl1):
    success: 0.946
    effects: {(at plane1 city2): 0.977, (at plane1 city0): 0.977}
  (zoom plane1 city2 city0 fl1 fl5 fl2):
    success: 0.969
    effects: {(at plane1 city2): 0.999, (at plane1 city0): 0.999, (fuel-level plane1 fl1): 0.971,
      (fuel-level plane1 fl2): 0.971}
  (zoom plane1 city2 city0 fl1 fl5 fl3):
    success: 0.914
    effects: {(at plane1 city2): 0.98, (at plane1 city0): 0.98, (fuel-level plane1 fl1): 0.97,
      (fuel-level plane1 fl3): 0.97}
  (zoom plane1 city2 city0 fl1 fl5 fl4):
    success: 0.904
    effects: {(at plane1 city2): 0.955, (at plane1 city0): 0.955, (fuel-level plane1 fl1): 0.991,
      (fuel-level plane1 fl4): 0.991}
  (zoom plane1 city2 city0 fl1 fl5 fl5):
    success: 0.967
    effects: {(at plane1 city2): 0.978, (at plane1 city0): 0.978, (fuel-level plane1 fl1): 0.95,
      (fuel-level plane1 fl5): 0.95}
  (zoom plane1 city2 city0 fl1 fl5 fl6):
    success: 0.952
    effects: {(at plane1 city2): 0.963, (at plane1 city0): 0.963, (fuel-level plane1 fl1): 0.984,
      (fuel-level plane1 fl6): 0.984}
  (zoom plane1 city2 city0 fl1 fl6 fl0):
    success: 0.972
    effects: {(at plane1 city2): 0.988, (at plane1 city0): 0.988, (fuel-level plane1 fl1): 0.965,
      (fuel-level plane1 fl0): 0.965}
  (zoom plane1 city2 city0 fl1 fl6 fl1):
    success: 0.941
    effects: {(at plane1 city2): 0.981, (at plane1 city0): 0.981, (fuel-level plane1 fl1): 0.999}
  (zoom plane1 city2 city0 fl1 fl6 fl2):
    success: 0.933
    effects: {(at plane1 city2): 0.966, (at plane1 city0): 0.966, (fuel-level plane1 fl1): 0.984,
      (fuel-level plane1 fl2): 0.984}
  (zoom plane1 city2 city0 fl1 fl6 fl3):
    success: 0.958
    effects: {(at plane1 city2): 0.975, (at plane1 city0): 0.975, (fuel-level plane1 fl1): 0.955,
      (fuel-level plane1 fl3): 0.955}
  (zoom plane1 city2 city0 fl1 fl6 fl4):
    success: 0.974
    effects: {(at plane1 city2): 0.972, (at plane1 city0): 0.972, (fuel-level plane1 fl1): 0.981,
      (fuel-level plane1 fl4): 0.981}
  (zoom plane1 city2 city0 fl1 fl6 fl5):
    success: 0.944
    effects: {(at plane1 city2): 0.979, (at plane1 city0): 0.979, (fuel-level plane1 fl1): 0.991,
      (fuel-level plane1 fl5): 0.991}
  (zoom plane1 city2 city0 fl1 fl6 fl6):
    success: 0.905
    effects: {(at plane1 city2): 0.98, (at plane1 city0): 0.98, (fuel-level plane1 fl1): 0.982,
      (fuel-level plane1 fl6): 0.982}
  (zoom plane1 city2 city0 fl2 fl0 fl0):
    success: 0.94
    effects: {(at plane1 city2): 0.998, (at plane1 city0): 0.998, (fuel-level plane1 fl2): 0.972,
      (fuel-level plane1 fl0): 0.972}
  (zoom plane1 city2 city0 fl2 fl0 fl1):
    success: 0.906
    effects: {(at plane1 city2): 0.992, (at plane1 city0): 0.992, (fuel-level plane1 fl2): 0.99,
      (fuel-level plane1 fl1): 0.99}
  (zoom plane1 city2 city0 fl2 fl0 fl2):
    success: 0.973
    effects: {(at plane1 city2): 0.992, (at plane1 city0): 0.992, (fuel-level plane1 fl2): 0.985}
  (zoom plane1 city2 city0 fl2 fl0 fl3):
    success: 0.924
    effects: {(at plane1 city2): 0.974, (at plane1 city0): 0.974, (fuel-level plane1 fl2): 0.978,
      (fuel-level plane1 fl3): 0.978}
  (zoom plane1 city2 city0 fl2 fl0 fl4):
    success: 0.985
    effects: {(at plane1 city2): 0.987, (at plane1 city0): 0.987, (fuel-level plane1 fl2): 0.994,
      (fuel-level plane1 fl4): 0.994}
  (zoom plane1 city2 city0 fl2 fl0 fl5):
    success: 0.954
    effects: {(at plane1 city2): 0.964, (at plane1 city0): 0.964, (fuel-level plane1 fl2): 0.986,
      (fuel-level plane1 fl5): 0.986}
  (zoom plane1 city2 city0 fl2 fl0 fl6):
    success: 0.933
    effects: {(at plane1 city2): 0.983, (at plane1 city0): 0.983, (fuel-level plane1 fl2): 0.956,
      (fuel-level plane1 fl6): 0.956}
  (zoom plane1 city2 city0 fl2 fl1 fl0):
    success: 0.977
    effects: {(at plane1 city2): 0.976, (at plane1 city0): 0.976, (fuel-level plane1 fl2): 0.98,
      (fuel-level plane1 fl0): 0.98}
  (zoom plane1 city2 city0 fl2 fl1 fl1):
    success: 0.904
    effects: {(at plane1 city2): 0.979, (at plane1 city0): 0.979, (fuel-level plane1 fl2): 0.976,
      (fuel-level plane1 fl1): 0.976}
  (zoom plane1 city2 city0 fl2 fl1 fl2):
    success: 0.974
    effects: {(at plane1 city2): 0.979, (at plane1 city0): 0.979, (fuel-level plane1 fl2): 0.95}
  (zoom plane1 city2 city0 fl2 fl1 fl3):
    success: 0.934
    effects: {(at plane1 city2): 0.952, (at plane1 city0): 0.952, (fuel-level plane1 fl2): 0.99,
      (fuel-level plane1 fl3): 0.99}
  (zoom plane1 city2 city0 fl2 fl1 fl4):
    success: 0.91
    effects: {(at plane1 city2): 0.958, (at plane1 city0): 0.958, (fuel-level plane1 fl2): 0.966,
      (fuel-level plane1 fl4): 0.966}
  (zoom plane1 city2 city0 fl2 fl1 fl5):
    success: 0.918
    effects: {(at plane1 city2): 0.969, (at plane1 city0): 0.969, (fuel-level plane1 fl2): 0.983,
      (fuel-level plane1 fl5): 0.983}
  (zoom plane1 city2 city0 fl2 fl1 fl6):
    success: 0.922
    effects: {(at plane1 city2): 0.97, (at plane1 city0): 0.97, (fuel-level plane1 fl2): 0.977,
      (fuel-level plane1 fl6): 0.977}
  (zoom plane1 city2 city0 fl2 fl2 fl0):
    success: 0.932
    effects: {(at plane1 city2): 0.982, (at plane1 city0): 0.982, (fuel-level plane1 fl2): 0.955,
      (fuel-level plane1 fl0): 0.955}
  (zoom plane1 city2 city0 fl2 fl2 fl1):
    success: 0.951
    effects: {(at plane1 city2): 0.967, (at plane1 city0): 0.967, (fuel-level plane1 fl2): 0.985,
      (fuel-level plane1 fl1): 0.985}
  (zoom plane1 city2 city0 fl2 fl2 fl2):
    success: 0.961
    effects: {(at plane1 city2): 0.964, (at plane1 city0): 0.964, (fuel-level plane1 fl2): 0.96}
  (zoom plane1 city2 city0 fl2 fl2 fl3):
    success: 0.948
    effects: {(at plane1 city2): 0.952, (at plane1 city0): 0.952, (fuel-level plane1 fl2): 0.96,
      (fuel-level plane1 fl3): 0.96}
  (zoom plane1 city2 city0 fl2 fl2 fl4):
    success: 0.941
    effects: {(at plane1 city2): 0.975, (at plane1 city0): 0.975, (fuel-level plane1 fl2): 0.975,
      (fuel-level plane1 fl4): 0.975}
  (zoom plane1 city2 city0 fl2 fl2 fl5):
    success: 0.944
    effects: {(at plane1 city2): 0.964, (at plane1 city0): 0.964, (fuel-level plane1 fl2): 0.994,
      (fuel-level plane1 fl5): 0.994}
  (zoom plane1 city2 city0 fl2 fl2 fl6):
    success: 0.93
    effects: {(at plane1 city2): 0.969, (at plane1 city0): 0.969, (fuel-level plane1 fl2): 0.951,
      (fuel-level plane1 fl6): 0.951}
  (zoom plane1 city2 city0 fl2 fl3 fl0):
    success: 0.942
    effects: {(at plane1 city2): 0.995, (at plane1 city0): 0.995, (fuel-level plane1 fl2): 0.964,
      (fuel-level plane1 fl0): 0.964}
  (zoom plane1 city2 city0 fl2 fl3 fl1):
    success: 0.946
    effects: {(at plane1 city2): 0.956, (at plane1 city0): 0.956, (fuel-level plane1 fl2): 0.985,
      (fuel-level plane1 fl1): 0.985}
  (zoom plane1 city2 city0 fl2 fl3 fl2):
    success: 0.956
    effects: {(at plane1 city2): 0.993, (at plane1 city0): 0.993}
  (zoom plane1 city2 city0 fl2 fl3 fl3):
    success: 0.985
    effects: {(at plane1 city2): 0.969, (at plane1 city0): 0.969, (fuel-level plane1 fl2): 0.996,
      (fuel-level plane1 fl3): 0.996}
  (zoom plane1 city2 city0 fl2 fl3 fl4):
    success: 0.94
    effects: {(at plane1 city2): 0.972, (at plane1 city0): 0.972, (fuel-level plane1 fl2): 0.99,
      (fuel-level plane1 fl4): 0.99}
  (zoom plane1 city2 city0 fl2 fl3 fl5):
    success: 0.979
    effects: {(at plane1 city2): 0.968, (at plane1 city0): 0.968, (fuel-level plane1 fl2): 0.99,
      (fuel-level plane1 fl5): 0.99}
  (zoom plane1 city2 city0 fl2 fl3 fl6):
    success: 0.929
    effects: {(at plane1 city2): 0.972, (at plane1 city0): 0.972, (fuel-level plane1 fl2): 0.989,
      (fuel-level plane1 fl6): 0.989}
  (zoom plane1 city2 city0 fl2 fl4 fl0):
    success: 0.939
    effects: {(at plane1 city2): 0.969, (at plane1 city0): 0.969, (fuel-level plane1 fl2): 0.967,
      (fuel-level plane1 fl0): 0.967}
  (zoom plane1 city2 city0 fl2 fl4 fl1):
    success: 0.961
    effects: {(at plane1 city2): 0.963, (at plane1 city0): 0.963, (fuel-level plane1 fl2): 0.978,
      (fuel-level plane1 fl1): 0.978}
  (zoom plane1 city2 city0 fl2 fl4 fl2):
    success: 0.981
    effects: {(at plane1 city2): 0.998, (at plane1 city0): 0.998, (fuel-level plane1 fl2): 0.969}
  (zoom plane1 city2 city0 fl2 fl4 fl3):
    success: 0.989
    effects: {(at plane1 city2): 0.979, (at plane1 city0): 0.979, (fuel-level plane1 fl2): 0.971,
      (fuel-level plane1 fl3): 0.971}
  (zoom plane1 city2 city0 fl2 fl4 fl4):
    success: 0.99
    effects: {(at plane1 city2): 0.983, (at plane1 city0): 0.983, (fuel-level plane1 fl2): 0.998,
      (fuel-level plane1 fl4): 0.998}
  (zoom plane1 city2 city0 fl2 fl4 fl5):
    success: 0.97
    effects: {(at plane1 city2): 0.995, (at plane1 city0): 0.995, (fuel-level plane1 fl2): 0.964,
      (fuel-level plane1 fl5): 0.964}
  (zoom plane1 city2 city0 fl2 fl4 fl6):
    success: 0.921
    effects: {(at plane1 city2): 0.986, (at plane1 city0): 0.986, (fuel-level plane1 fl2): 0.979,
      (fuel-level plane1 fl6): 0.979}
  (zoom plane1 city2 city0 fl2 fl5 fl0):
    success: 0.917
    effects: {(at plane1 city2): 0.997, (at plane1 city0): 0.997, (fuel-level plane1 fl2): 0.989,
      (fuel-level plane1 fl0): 0.989}
  (zoom plane1 city2 city0 fl2 fl5 fl1):
    success: 0.953
    effects: {(at plane1 city2): 0.994, (at plane1 city0): 0.994, (fuel-level plane1 fl2): 0.977,
      (fuel-level plane1 fl1): 0.977}
  (zoom plane1 city2 city0 fl2 fl5 fl2):
    success: 0.974
    effects: {(at plane1 city2): 0.962, (at plane1 city0): 0.962, (fuel-level plane1 fl2): 0.99}
  (zoom plane1 city2 city0 fl2 fl5 fl3):
    success: 0.981
    effects: {(at plane1 city2): 0.995, (at plane1 city0): 0.995, (fuel-level plane1 fl2): 0.967,
      (fuel-level plane1 fl3): 0.967}
  (zoom plane1 city2 city0 fl2 fl5 fl4):
    success: 0.986
    effects: {(at plane1 city2): 0.998, (at plane1 city0): 0.998, (fuel-level plane1 fl2): 0.992,
      (fuel-level plane1 fl4): 0.992}
  (zoom plane1 city2 city0 fl2 fl5 fl5):
    success: 0.92
    effects: {(at plane1 city2): 0.999, (at plane1 city0): 0.999, (fuel-level plane1 fl2): 0.986,
      (fuel-level plane1 fl5): 0.986}
  (zoom plane1 city2 city0 fl2 fl5 fl6):
    success: 0.986
    effects: {(at plane1 city2): 0.982, (at plane1 city0): 0.982, (fuel-level plane1 fl2): 0.969,
      (fuel-level plane1 fl6): 0.969}
  (zoom plane1 city2 city0 fl2 fl6 fl0):
    success: 0.951
    effects: {(at plane1 city2): 0.982, (at plane1 city0): 0.982, (fuel-level plane1 fl2): 0.986,
      (fuel-level plane1 fl0): 0.986}
  (zoom plane1 city2 city0 fl2 fl6 fl1):
    success: 0.943
    effects: {(at plane1 city2): 0.981, (at plane1 city0): 0.981, (fuel-level plane1 fl2): 0.984,
      (fuel-level plane1 fl1): 0.984}
  (zoom plane1 city2 city0 fl2 fl6 fl2):
    success: 0.972
    effects: {(at plane1 city2): 0.996, (at plane1 city0): 0.996, (fuel-level plane1 fl2): 0.996}
  (zoom plane1 city2 city0 fl2 fl6 fl3):
    success: 0.958
    effects: {(at plane1 city2): 0.99, (at plane1 city0): 0.99, (fuel-level plane1 fl2): 0.993,
      (fuel-level plane1 fl3): 0.993}
  (zoom plane1 city2 city0 fl2 fl6 fl4):
    success: 0.964
    effects: {(at plane1 city2): 0.98, (at plane1 city0): 0.98, (fuel-level plane1 fl2): 0.969,
      (fuel-level plane1 fl4): 0.969}
  (zoom plane1 city2 city0 fl2 fl6 fl5):
    success: 0.917
    effects: {(at plane1 city2): 0.96, (at plane1 city0): 0.96, (fuel-level plane1 fl2): 0.999,
      (fuel-level plane1 fl5): 0.999}
  (zoom plane1 city2 city0 fl2 fl6 fl6):
    success: 0.985
    effects: {(at plane1 city2): 0.954, (at plane1 city0): 0.954, (fuel-level plane1 fl2): 0.976,
      (fuel-level plane1 fl6): 0.976}
  (zoom plane1 city2 city0 fl3 fl0 fl0):
    success: 0.923
    effects: {(at plane1 city2): 0.982, (at plane1 city0): 0.982, (fuel-level plane1 fl3): 0.99,
      (fuel-level plane1 fl0): 0.99}
  (zoom plane1 city2 city0 fl3 fl0 fl1):
    success: 0.938
    effects: {(at plane1 city2): 0.991, (at plane1 city0): 0.991, (fuel-level plane1 fl3): 0.953,
      (fuel-level plane1 fl1): 0.953}
  (zoom plane1 city2 city0 fl3 fl0 fl2):
    success: 0.938
    effects: {(at plane1 city2): 0.971, (at plane1 city0): 0.971, (fuel-level plane1 fl3): 0.962,
      (fuel-level plane1 fl2): 0.962}
  (zoom plane1 city2 city0 fl3 fl0 fl3):
    success: 0.905
    effects: {(at plane1 city2): 0.962, (at plane1 city0): 0.962, (fuel-level plane1 fl3): 0.966}
  (zoom plane1 city2 city0 fl3 fl0 fl4):
    success: 0.956
    effects: {(at plane1 city2): 0.998, (at plane1 city0): 0.998, (fuel-level plane1 fl3): 0.977,
      (fuel-level plane1 fl4): 0.977}
  (zoom plane1 city2 city0 fl3 fl0 fl5):
    success: 0.934
    effects: {(at plane1 city2): 0.967, (at plane1 city0): 0.967, (fuel-level plane1 fl3): 0.997,
      (fuel-level plane1 fl5): 0.997}
  (zoom plane1 city2 city0 fl3 fl0 fl6):
    success: 0.916
    effects: {(at plane1 city2): 0.965, (at plane1 city0): 0.965, (fuel-level plane1 fl3): 0.996,
      (fuel-level plane1 fl6): 0.996}
  (zoom plane1 city2 city0 fl3 fl1 fl0):
    success: 0.978
    effects: {(at plane1 city2): 0.963, (at plane1 city0): 0.963, (fuel-level plane1 fl3): 0.989,
      (fuel-level plane1 fl0): 0.989}
  (zoom plane1 city2 city0 fl3 fl1 fl1):
    success: 0.932
    effects: {(at plane1 city2): 0.992, (at plane1 city0): 0.992, (fuel-level plane1 fl3): 0.972,
      (fuel-level plane1 fl1): 0.972}
  (zoom plane1 city2 city0 fl3 fl1 fl2):
    success: 0.947
    effects: {(at plane1 city2): 0.979, (at plane1 city0): 0.979, (fuel-level plane1 fl3): 0.984,
      (fuel-level plane1 fl2): 0.984}
  (zoom plane1 city2 city0 fl3 fl1 fl3):
    success: 0.925
    effects: {(at plane1 city2): 0.974, (at plane1 city0): 0.974, (fuel-level plane1 fl3): 0.996}
  (zoom plane1 city2 city0 fl3 fl1 fl4):
    success: 0.945
    effects: {(at plane1 city2): 0.967, (at plane1 city0): 0.967, (fuel-level plane1 fl3): 0.957,
      (fuel-level plane1 fl4): 0.957}
  (zoom plane1 city2 city0 fl3 fl1 fl5):
    success: 0.959
    effects: {(at plane1 city2): 0.956, (at plane1 city0): 0.956, (fuel-level plane1 fl3): 0.972,
      (fuel-level plane1 fl5): 0.972}
  (zoom plane1 city2 city0 fl3 fl1 fl6):
    success: 0.968
    effects: {(at plane1 city2): 0.979, (at plane1 city0): 0.979, (fuel-level plane1 fl3): 0.993,
      (fuel-level plane1 fl6): 0.993}
  (zoom plane1 city2 city0 fl3 fl2 fl0):
    success: 0.967
    effects: {(at plane1 city2): 0.988, (at plane1 city0): 0.988, (fuel-level plane1 fl3): 0.954,
      (fuel-level plane1 fl0): 0.954}
  (zoom plane1 city2 city0 fl3 fl2 fl1):
    success: 0.937
    effects: {(at plane1 city2): 0.989, (at plane1 city0): 0.989, (fuel-level plane1 fl3): 0.975,
      (fuel-level plane1 fl1): 0.975}
  (zoom plane1 city2 city0 fl3 fl2 fl2):
    success: 0.939
    effects: {(at plane1 city2): 0.987, (at plane1 city0): 0.987, (fuel-level plane1 fl3): 0.974,
      (fuel-level plane1 fl2): 0.974}
  (zoom plane1 city2 city0 fl3 fl2 fl3):
    success: 0.927
    effects: {(at plane1 city2): 0.983, (at plane1 city0): 0.983, (fuel-level plane1 fl3): 0.98}
  (zoom plane1 city2 city0 fl3 fl2 fl4):
    success: 0.904
    effects: {(at plane1 city2): 0.984, (at plane1 city0): 0.984, (fuel-level plane1 fl3): 0.957,
      (fuel-level plane1 fl4): 0.957}
  (zoom plane1 city2 city0 fl3 fl2 fl5):
    success: 0.94
    effects: {(at plane1 city2): 0.991, (at plane1 city0): 0.991, (fuel-level plane1 fl3): 0.977,
      (fuel-level plane1 fl5): 0.977}
  (zoom plane1 city2 city0 fl3 fl2 fl6):
    success: 0.921
    effects: {(at plane1 city2): 0.951, (at plane1 city0): 0.951, (fuel-level plane1 fl3): 0.972,
      (fuel-level plane1 fl6): 0.972}
  (zoom plane1 city2 city0 fl3 fl3 fl0):
    success: 0.907
    effects: {(at plane1 city2): 0.977, (at plane1 city0): 0.977, (fuel-level plane1 fl3): 0.959,
      (fuel-level plane1 fl0): 0.959}
  (zoom plane1 city2 city0 fl3 fl3 fl1):
    success: 0.956
    effects: {(at plane1 city2): 0.988, (at plane1 city0): 0.988, (fuel-level plane1 fl3): 0.976,
      (fuel-level plane1 fl1): 0.976}
  (zoom plane1 city2 city0 fl3 fl3 fl2):
    success: 0.99
    effects: {(at plane1 city2): 0.992, (at plane1 city0): 0.992, (fuel-level plane1 fl3): 0.971,
      (fuel-level plane1 fl2): 0.971}
  (zoom plane1 city2 city0 fl3 fl3 fl3):
    success: 0.933
    effects: {(at plane1 city2): 0.956, (at plane1 city0): 0.956, (fuel-level plane1 fl3): 0.972}
  (zoom plane1 city2 city0 fl3 fl3 fl4):
    success: 0.97
    effects: {(at plane1 city2): 0.994, (at plane1 city0): 0.994, (fuel-level plane1 fl3): 0.995,
      (fuel-level plane1 fl4): 0.995}
  (zoom plane1 city2 city0 fl3 fl3 fl5):
    success: 0.904
    effects: {(at plane1 city2): 0.967, (at plane1 city0): 0.967, (fuel-level plane1 fl3): 0.997,
      (fuel-level plane1 fl5): 0.997}
  (zoom plane1 city2 city0 fl3 fl3 fl6):
    success: 0.928
    effects: {(at plane1 city2): 0.985, (at plane1 city0): 0.985, (fuel-level plane1 fl3): 0.991,
      (fuel-level plane1 fl6): 0.991}
  (zoom plane1 city2 city0 fl3 fl4 fl0):
    success: 0.972
    effects: {(at plane1 city2): 0.953, (at plane1 city0): 0.953, (fuel-level plane1 fl3): 0.957,
      (fuel-level plane1 fl0): 0.957}
  (zoom plane1 city2 city0 fl3 fl4 fl1):
    success: 0.927
    effects: {(at plane1 city2): 0.987, (at plane1 city0): 0.987, (fuel-level plane1 fl3): 0.959,
      (fuel-level plane1 fl1): 0.959}
  (zoom plane1 city2 city0 fl3 fl4 fl2):
    success: 0.95
    effects: {(at plane1 city2): 0.963, (at plane1 city0): 0.963, (fuel-level plane1 fl3): 0.95,
      (fuel-level plane1 fl2): 0.95}
  (zoom plane1 city2 city0 fl3 fl4 fl3):
    success: 0.962
    effects: {(at plane1 city2): 0.989, (at plane1 city0): 0.989, (fuel-level plane1 fl3): 0.984}
  (zoom plane1 city2 city0 fl3 fl4 fl4):
    success: 0.919
    effects: {(at plane1 city2): 0.985, (at plane1 city0): 0.985, (fuel-level plane1 fl3): 0.995,
      (fuel-level plane1 fl4): 0.995}
  (zoom plane1 city2 city0 fl3 fl4 fl5):
    success: 0.948
    effects: {(at plane1 city2): 0.975, (at plane1 city0): 0.975, (fuel-level plane1 fl3): 0.958,
      (fuel-level plane1 fl5): 0.958}
  (zoom plane1 city2 city0 fl3 fl4 fl6):
    success: 0.966
    effects: {(at plane1 city2): 0.956, (at plane1 city0): 0.956, (fuel-level plane1 fl3): 0.979,
      (fuel-level plane1 fl6): 0.979}
  (zoom plane1 city2 city0 fl3 fl5 fl0):
    success: 0.968
    effects: {(at plane1 city2): 0.956, (at plane1 city0): 0.956, (fuel-level plane1 fl3): 0.971,
      (fuel-level plane1 fl0): 0.971}
  (zoom plane1 city2 city0 fl3 fl5 fl1):
    success: 0.907
    effects: {(at plane1 city2): 0.977, (at plane1 city0): 0.977, (fuel-level plane1 fl3): 0.994,
      (fuel-level plane1 fl1): 0.994}
  (zoom plane1 city2 city0 fl3 fl5 fl2):
    success: 0.912
    effects: {(at plane1 city2): 0.974, (at plane1 city0): 0.974, (fuel-level plane1 fl3): 0.989,
      (fuel-level plane1 fl2): 0.989}
  (zoom plane1 city2 city0 fl3 fl5 fl3):
    success: 0.94
    effects: {(at plane1 city2): 0.992, (at plane1 city0): 0.992, (fuel-level plane1 fl3): 0.951}
  (zoom plane1 city2 city0 fl3 fl5 fl4):
    success: 0.962
    effects: {(at plane1 city2): 0.997, (at plane1 city0): 0.997, (fuel-level plane1 fl3): 0.953,
      (fuel-level plane1 fl4): 0.953}
  (zoom plane1 city2 city0 fl3 fl5 fl5):
    success: 0.966
    effects: {(at plane1 city2): 0.952, (at plane1 city0): 0.952, (fuel-level plane1 fl3): 0.968,
      (fuel-level plane1 fl5): 0.968}
  (zoom plane1 city2 city0 fl3 fl5 fl6):
    success: 0.913
    effects: {(at plane1 city2): 0.986, (at plane1 city0): 0.986, (fuel-level plane1 fl3): 0.955,
      (fuel-level plane1 fl6): 0.955}
  (zoom plane1 city2 city0 fl3 fl6 fl0):
    success: 0.957
    effects: {(at plane1 city2): 0.95, (at plane1 city0): 0.95, (fuel-level plane1 fl3): 0.984,
      (fuel-level plane1 fl0): 0.984}
  (zoom plane1 city2 city0 fl3 fl6 fl1):
    success: 0.964
    effects: {(at plane1 city2): 0.951, (at plane1 city0): 0.951, (fuel-level plane1 fl3): 0.969,
      (fuel-level plane1 fl1): 0.969}
  (zoom plane1 city2 city0 fl3 fl6 fl2):
    success: 0.973
    effects: {(at plane1 city2): 0.97, (at plane1 city0): 0.97, (fuel-level plane1 fl3): 0.972,
      (fuel-level plane1 fl2): 0.972}
  (zoom plane1 city2 city0 fl3 fl6 fl3):
    success: 0.974
    effects: {(at plane1 city2): 0.979, (at plane1 city0): 0.979, (fuel-level plane1 fl3): 0.956}
  (zoom plane1 city2 city0 fl3 fl6 fl4):
    success: 0.935
    effects: {(at plane1 city2): 0.952, (at plane1 city0): 0.952, (fuel-level plane1 fl3): 0.955,
      (fuel-level plane1 fl4): 0.955}
  (zoom plane1 city2 city0 fl3 fl6 fl5):
    success: 0.938
    effects: {(at plane1 city2): 0.961, (at plane1 city0): 0.961, (fuel-level plane1 fl3): 0.983,
      (fuel-level plane1 fl5): 0.983}
  (zoom plane1 city2 city0 fl3 fl6 fl6):
    success: 0.95
    effects: {(at plane1 city2): 0.965, (at plane1 city0): 0.965, (fuel-level plane1 fl3): 0.997,
      (fuel-level plane1 fl6): 0.997}
  (zoom plane1 city2 city0 fl4 fl0 fl0):
    success: 0.92
    effects: {(at plane1 city2): 0.954, (at plane1 city0): 0.954, (fuel-level plane1 fl4): 0.97,
      (fuel-level plane1 fl0): 0.97}
  (zoom plane1 city2 city0 fl4 fl0 fl1):
    success: 0.956
    effects: {(at plane1 city2): 0.99, (at plane1 city0): 0.99, (fuel-level plane1 fl4): 0.972,
      (fuel-level plane1 fl1): 0.972}
  (zoom plane1 city2 city0 fl4 fl0 fl2):
    success: 0.949
    effects: {(at plane1 city2): 0.995, (at plane1 city0): 0.995, (fuel-level plane1 fl4): 0.973,
      (fuel-level plane1 fl2): 0.973}
  (zoom plane1 city2 city0 fl4 fl0 fl3):
    success: 0.917
    effects: {(at plane1 city2): 0.997, (at plane1 city0): 0.997, (fuel-level plane1 fl4): 0.978,
      (fuel-level plane1 fl3): 0.978}
  (zoom plane1 city2 city0 fl4 fl0 fl4):
    success: 0.988
    effects: {(at plane1 city2): 0.978, (at plane1 city0): 0.978, (fuel-level plane1 fl4): 0.966}
  (zoom plane1 city2 city0 fl4 fl0 fl5):
    success: 0.973
    effects: {(at plane1 city2): 0.988, (at plane1 city0): 0.988, (fuel-level plane1 fl4): 0.954,
      (fuel-level plane1 fl5): 0.954}
  (zoom plane1 city2 city0 fl4 fl0 fl6):
    success: 0.949
    effects: {(at plane1 city2): 0.956, (at plane1 city0): 0.956, (fuel-level plane1 fl4): 0.951,
      (fuel-level plane1 fl6): 0.951}
  (zoom plane1 city2 city0 fl4 fl1 fl0):
    success: 0.97
    effects: {(at plane1 city2): 0.953, (at plane1 city0): 0.953, (fuel-level plane1 fl4): 0.957,
      (fuel-level plane1 fl0): 0.957}
  (zoom plane1 city2 city0 fl4 fl1 fl1):
    success: 0.967
    effects: {(at plane1 city2): 0.995, (at plane1 city0): 0.995, (fuel-level plane1 fl4): 0.981,
      (fuel-level plane1 fl1): 0.981}
  (zoom plane1 city2 city0 fl4 fl1 fl2):
    success: 0.934
    effects: {(at plane1 city2): 0.969, (at plane1 city0): 0.969, (fuel-level plane1 fl4): 0.991,
      (fuel-level plane1 fl2): 0.991}
  (zoom plane1 city2 city0 fl4 fl1 fl3):
    success: 0.945
    effects: {(at plane1 city2): 0.99, (at plane1 city0): 0.99, (fuel-level plane1 fl4): 0.959,
      (fuel-level plane1 fl3): 0.959}
  (zoom plane1 city2 city0 fl4 fl1 fl4):
    success: 0.933
    effects: {(at plane1 city2): 0.952, (at plane1 city0): 0.952, (fuel-level plane1 fl4): 0.985}
  (zoom plane1 city2 city0 fl4 fl1 fl5):
    success: 0.909
    effects: {(at plane1 city2): 0.968, (at plane1 city0): 0.968, (fuel-level plane1 fl4): 0.97,
      (fuel-level plane1 fl5): 0.97}
  (zoom plane1 city2 city0 fl4 fl1 fl6):
    success: 0.935
    effects: {(at plane1 city2): 0.968, (at plane1 city0): 0.968, (fuel-level plane1 fl4): 0.997,
      (fuel-level plane1 fl6): 0.997}
  (zoom plane1 city2 city0 fl4 fl2 fl0):
    success: 0.93
    effects: {(at plane1 city2): 0.958, (at plane1 city0): 0.958, (fuel-level plane1 fl4): 0.978,
      (fuel-level plane1 fl0): 0.978}
  (zoom plane1 city2 city0 fl4 fl2 fl1):
    success: 0.989
    effects: {(at plane1 city2): 0.991, (at plane1 city0): 0.991, (fuel-level plane1 fl4): 0.956,
      (fuel-level plane1 fl1): 0.956}
  (zoom plane1 city2 city0 fl4 fl2 fl2):
    success: 0.904
    effects: {(at plane1 city2): 0.987, (at plane1 city0): 0.987, (fuel-level plane1 fl4): 0.999,
      (fuel-level plane1 fl2): 0.999}
  (zoom plane1 city2 city0 fl4 fl2 fl3):
    success: 0.982
    effects: {(at plane1 city2): 0.989, (at plane1 city0): 0.989, (fuel-level plane1 fl4): 0.997,
      (fuel-level plane1 fl3): 0.997}
  (zoom plane1 city2 city0 fl4 fl2 fl4):
    success: 0.959
    effects: {(at plane1 city2): 0.993, (at plane1 city0): 0.993, (fuel-level plane1 fl4): 0.99}
  (zoom plane1 city2 city0 fl4 fl2 fl5):
    success: 0.946
    effects: {(at plane1 city2): 0.986, (at plane1 city0): 0.986, (fuel-level plane1 fl4): 0.991,
      (fuel-level plane1 fl5): 0.991}
  (zoom plane1 city2 city0 fl4 fl2 fl6):
    success: 0.953
    effects: {(at plane1 city2): 0.995, (at plane1 city0): 0.995, (fuel-level plane1 fl4): 0.996,
      (fuel-level plane1 fl6): 0.996}
  (zoom plane1 city2 city0 fl4 fl3 fl0):
    success: 0.933
    effects: {(at plane1 city2): 0.969, (at plane1 city0): 0.969, (fuel-level plane1 fl4): 0.998,
      (fuel-level plane1 fl0): 0.998}
  (zoom plane1 city2 city0 fl4 fl3 fl1):
    success: 0.987
    effects: {(at plane1 city2): 0.976, (at plane1 city0): 0.976, (fuel-level plane1 fl4): 0.993,
      (fuel-level plane1 fl1): 0.993}
  (zoom plane1 city2 city0 fl4 fl3 fl2):
    success: 0.969
    effects: {(at plane1 city2): 0.986, (at plane1 city0): 0.986, (fuel-level plane1 fl4): 0.973,
      (fuel-level plane1 fl2): 0.973}
  (zoom plane1 city2 city0 fl4 fl3 fl3):
    success: 0.943
    effects: {(at plane1 city2): 0.999, (at plane1 city0): 0.999, (fuel-level plane1 fl4): 0.954,
      (fuel-level plane1 fl3): 0.954}
  (zoom plane1 city2 city0 fl4 fl3 fl4):
    success: 0.963
    effects: {(at plane1 city2): 0.959, (at plane1 city0): 0.959, (fuel-level plane1 fl4): 0.983}
  (zoom plane1 city2 city0 fl4 fl3 fl5):
    success: 0.951
    effects: {(at plane1 city2): 0.96, (at plane1 city0): 0.96, (fuel-level plane1 fl4): 0.998,
      (fuel-level plane1 fl5): 0.998}
  (zoom plane1 city2 city0 fl4 fl3 fl6):
    success: 0.963
    effects: {(at plane1 city2): 0.991, (at plane1 city0): 0.991, (fuel-level plane1 fl4): 0.966,
      (fuel-level plane1 fl6): 0.966}
  (zoom plane1 city2 city0 fl4 fl4 fl0):
    success: 0.976
    effects: {(at plane1 city2): 0.976, (at plane1 city0): 0.976, (fuel-level plane1 fl4): 0.992,
      (fuel-level plane1 fl0): 0.992}
  (zoom plane1 city2 city0 fl4 fl4 fl1):
    success: 0.953
    effects: {(at plane1 city2): 0.987, (at plane1 city0): 0.987, (fuel-level plane1 fl4): 0.995,
      (fuel-level plane1 fl1): 0.995}
  (zoom plane1 city2 city0 fl4 fl4 fl2):
    success: 0.988
    effects: {(at plane1 city2): 0.955, (at plane1 city0): 0.955, (fuel-level plane1 fl4): 0.965,
      (fuel-level plane1 fl2): 0.965}
  (zoom plane1 city2 city0 fl4 fl4 fl3):
    success: 0.916
    effects: {(at plane1 city2): 0.984, (at plane1 city0): 0.984, (fuel-level plane1 fl4): 0.997,
      (fuel-level plane1 fl3): 0.997}
  (zoom plane1 city2 city0 fl4 fl4 fl4):
    success: 0.971
    effects: {(at plane1 city2): 0.955, (at plane1 city0): 0.955, (fuel-level plane1 fl4): 0.972}
  (zoom plane1 city2 city0 fl4 fl4 fl5):
    success: 0.907
    effects: {(at plane1 city2): 0.969, (at plane1 city0): 0.969, (fuel-level plane1 fl4): 0.962,
      (fuel-level plane1 fl5): 0.962}
  (zoom plane1 city2 city0 fl4 fl4 fl6):
    success: 0.91
    effects: {(at plane1 city2): 0.981, (at plane1 city0): 0.981, (fuel-level plane1 fl4): 0.95,
      (fuel-level plane1 fl6): 0.95}
  (zoom plane1 city2 city0 fl4 fl5 fl0):
    success: 0.922
    effects: {(at plane1 city2): 0.952, (at plane1 city0): 0.952, (fuel-level plane1 fl4): 0.98,
      (fuel-level plane1 fl0): 0.98}
  (zoom plane1 city2 city0 fl4 fl5 fl1):
    success: 0.971
    effects: {(at plane1 city2): 0.976, (at plane1 city0): 0.976, (fuel-level plane1 fl4): 0.965,
      (fuel-level plane1 fl1): 0.965}
  (zoom plane1 city2 city0 fl4 fl5 fl2):
    success: 0.935
    effects: {(at plane1 city2): 0.974, (at plane1 city0): 0.974, (fuel-level plane1 fl4): 0.951,
      (fuel-level plane1 fl2): 0.951}
  (zoom plane1 city2 city0 fl4 fl5 fl3):
    success: 0.978
    effects: {(at plane1 city2): 0.95, (at plane1 city0): 0.95, (fuel-level plane1 fl4): 0.951,
      (fuel-level plane1 fl3): 0.951}
  (zoom plane1 city2 city0 fl4 fl5 fl4):
    success: 0.936
    effects: {(at plane1 city2): 0.99, (at plane1 city0): 0.99, (fuel-level plane1 fl4): 0.96}
  (zoom plane1 city2 city0 fl4 fl5 fl5):
    success: 0.987
    effects: {(at plane1 city2): 0.991, (at plane1 city0): 0.991, (fuel-level plane1 fl4): 0.991,
      (fuel-level plane1 fl5): 0.991}
  (zoom plane1 city2 city0 fl4 fl5 fl6):
    success: 0.925
    effects: {(at plane1 city2): 0.965, (at plane1 city0): 0.965, (fuel-level plane1 fl4): 0.954,
      (fuel-level plane1 fl6): 0.954}
  (zoom plane1 city2 city0 fl4 fl6 fl0):
    success: 0.928
    effects: {(at plane1 city2): 0.979, (at plane1 city0): 0.979, (fuel-level plane1 fl4): 0.956,
      (fuel-level plane1 fl0): 0.956}
  (zoom plane1 city2 city0 fl4 fl6 fl1):
    success: 0.984
    effects: {(at plane1 city2): 0.986, (at plane1 city0): 0.986, (fuel-level plane1 fl4): 0.975,
      (fuel-level plane1 fl1): 0.975}
  (zoom plane1 city2 city0 fl4 fl6 fl2):
    success: 0.957
    effects: {(at plane1 city2): 0.983, (at plane1 city0): 0.983, (fuel-level plane1 fl4): 0.963,
      (fuel-level plane1 fl2): 0.963}
  (zoom plane1 city2 city0 fl4 fl6 fl3):
    success: 0.905
    effects: {(at plane1 city2): 0.999, (at plane1 city0): 0.999, (fuel-level plane1 fl4): 0.966,
      (fuel-level plane1 fl3): 0.966}
  (zoom plane1 city2 city0 fl4 fl6 fl4):
    success: 0.944
    effects: {(at plane1 city2): 0.954, (at plane1 city0): 0.954, (fuel-level plane1 fl4): 0.973}
  (zoom plane1 city2 city0 fl4 fl6 fl5):
    success: 0.938
    effects: {(at plane1 city2): 0.996, (at plane1 city0): 0.996, (fuel-level plane1 fl4): 0.981,
      (fuel-level plane1 fl5): 0.981}
  (zoom plane1 city2 city0 fl4 fl6 fl6):
    success: 0.922
    effects: {(at plane1 city2): 0.994, (at plane1 city0): 0.994, (fuel-level plane1 fl4): 0.984,
      (fuel-level plane1 fl6): 0.984}
  (zoom plane1 city2 city0 fl5 fl0 fl0):
    success: 0.988
    effects: {(at plane1 city2): 0.973, (at plane1 city0): 0.973, (fuel-level plane1 fl5): 0.98,
      (fuel-level plane1 fl0): 0.98}
  (zoom plane1 city2 city0 fl5 fl0 fl1):
    success: 0.974
    effects: {(at plane1 city2): 0.951, (at plane1 city0): 0.951, (fuel-level plane1 fl5): 0.993,
      (fuel-level plane1 fl1): 0.993}
  (zoom plane1 city2 city0 fl5 fl0 fl2):
    success: 0.909
    effects: {(at plane1 city2): 0.964, (at plane1 city0): 0.964, (fuel-level plane1 fl5): 0.956,
      (fuel-level plane1 fl2): 0.956}
  (zoom plane1 city2 city0 fl5 fl0 fl3):
    success: 0.916
    effects: {(at plane1 city2): 0.973, (at plane1 city0): 0.973, (fuel-level plane1 fl5): 0.996,
      (fuel-level plane1 fl3): 0.996}
  (zoom plane1 city2 city0 fl5 fl0 fl4):
    success: 0.936
    effects: {(at plane1 city2): 0.997, (at plane1 city0): 0.997, (fuel-level plane1 fl5): 0.951,
      (fuel-level plane1 fl4): 0.951}
  (zoom plane1 city2 city0 fl5 fl0 fl5):
    success: 0.975
    effects: {(at plane1 city2): 0.955, (at plane1 city0): 0.955, (fuel-level plane1 fl5): 0.987}
  (zoom plane1 city2 city0 fl5 fl0 fl6):
    success: 0.982
    effects: {(at plane1 city2): 0.984, (at plane1 city0): 0.984, (fuel-level plane1 fl5): 0.985,
      (fuel-level plane1 fl6): 0.985}
  (zoom plane1 city2 city0 fl5 fl1 fl0):
    success: 0.983
    effects: {(at plane1 city2): 0.951, (at plane1 city0): 0.951, (fuel-level plane1 fl5): 0.983,
      (fuel-level plane1 fl0): 0.983}
  (zoom plane1 city2 city0 fl5 fl1 fl1):
    success: 0.905
    effects: {(at plane1 city2): 0.99, (at plane1 city0): 0.99, (fuel-level plane1 fl5): 0.956,
      (fuel-level plane1 fl1): 0.956}
  (zoom plane1 city2 city0 fl5 fl1 fl2):
    success: 0.942
    effects: {(at plane1 city2): 0.961, (at plane1 city0): 0.961, (fuel-level plane1 fl5): 0.993,
      (fuel-level plane1 fl2): 0.993}
  (zoom plane1 city2 city0 fl5 fl1 fl3):
    success: 0.949
    effects: {(at plane1 city2): 0.986, (at plane1 city0): 0.986, (fuel-level plane1 fl5): 0.959,
      (fuel-level plane1 fl3): 0.959}
  (zoom plane1 city2 city0 fl5 fl1 fl4):
    success: 0.989
    effects: {(at plane1 city2): 0.958, (at plane1 city0): 0.958, (fuel-level plane1 fl5): 0.998,
      (fuel-level plane1 fl4): 0.998}
  (zoom plane1 city2 city0 fl5 fl1 fl5):
    success: 0.94
    effects: {(at plane1 city2): 0.992, (at plane1 city0): 0.992, (fuel-level plane1 fl5): 0.983}
  (zoom plane1 city2 city0 fl5 fl1 fl6):
    success: 0.969
    effects: {(at plane1 city2): 0.985, (at plane1 city0): 0.985, (fuel-level plane1 fl5): 0.974,
      (fuel-level plane1 fl6): 0.974}
  (zoom plane1 city2 city0 fl5 fl2 fl0):
    success: 0.941
    effects: {(at plane1 city2): 0.964, (at plane1 city0): 0.964, (fuel-level plane1 fl5): 0.986,
      (fuel-level plane1 fl0): 0.986}
  (zoom plane1 city2 city0 fl5 fl2 fl1):
    success: 0.984
    effects: {(at plane1 city2): 0.984, (at plane1 city0): 0.984, (fuel-level plane1 fl5): 0.99,
      (fuel-level plane1 fl1): 0.99}
  (zoom plane1 city2 city0 fl5 fl2 fl2):
    success: 0.974
    effects: {(at plane1 city2): 0.959, (at plane1 city0): 0.959, (fuel-level plane1 fl5): 0.988,
      (fuel-level plane1 fl2): 0.988}
  (zoom plane1 city2 city0 fl5 fl2 fl3):
    success: 0.975
    effects: {(at plane1 city2): 0.998, (at plane1 city0): 0.998, (fuel-level plane1 fl5): 0.976,
      (fuel-level plane1 fl3): 0.976}
  (zoom plane1 city2 city0 fl5 fl2 fl4):
    success: 0.909
    effects: {(at plane1 city2): 0.972, (at plane1 city0): 0.972, (fuel-level plane1 fl5): 0.965,
      (fuel-level plane1 fl4): 0.965}
  (zoom plane1 city2 city0 fl5 fl2 fl5):
    success: 0.965
    effects: {(at plane1 city2): 0.984, (at plane1 city0): 0.984, (fuel-level plane1 fl5): 0.981}
  (zoom plane1 city2 city0 fl5 fl2 fl6):
    success: 0.987
    effects: {(at plane1 city2): 0.964, (at plane1 city0): 0.964, (fuel-level plane1 fl5): 0.97,
      (fuel-level plane1 fl6): 0.97}
  (zoom plane1 city2 city0 fl5 fl3 fl0):
    success: 0.982
    effects: {(at plane1 city2): 0.962, (at plane1 city0): 0.962, (fuel-level plane1 fl5): 0.976,
      (fuel-level plane1 fl0): 0.976}
  (zoom plane1 city2 city0 fl5 fl3 fl1):
    success: 0.954
    effects: {(at plane1 city2): 0.99, (at plane1 city0): 0.99, (fuel-level plane1 fl5): 0.988,
      (fuel-level plane1 fl1): 0.988}
  (zoom plane1 city2 city0 fl5 fl3 fl2):
    success: 0.904
    effects: {(at plane1 city2): 0.957, (at plane1 city0): 0.957, (fuel-level plane1 fl5): 0.964,
      (fuel-level plane1 fl2): 0.964}
  (zoom plane1 city2 city0 fl5 fl3 fl3):
    success: 0.976
    effects: {(at plane1 city2): 0.989, (at plane1 city0): 0.989, (fuel-level plane1 fl5): 0.993,
      (fuel-level plane1 fl3): 0.993}
  (zoom plane1 city2 city0 fl5 fl3 fl4):
    success: 0.927
    effects: {(at plane1 city2): 0.985, (at plane1 city0): 0.985, (fuel-level plane1 fl5): 0.997,
      (fuel-level plane1 fl4): 0.997}
  (zoom plane1 city2 city0 fl5 fl3 fl5):
    success: 0.951
    effects: {(at plane1 city2): 0.983, (at plane1 city0): 0.983, (fuel-level plane1 fl5): 0.998}
  (zoom plane1 city2 city0 fl5 fl3 fl6):
    success: 0.922
    effects: {(at plane1 city2): 0.978, (at plane1 city0): 0.978, (fuel-level plane1 fl5): 0.957,
      (fuel-level plane1 fl6): 0.957}
  (zoom plane1 city2 city0 fl5 fl4 fl0):
    success: 0.931
    effects: {(at plane1 city2): 0.977, (at plane1 city0): 0.977, (fuel-level plane1 fl5): 0.98,
      (fuel-level plane1 fl0): 0.98}
  (zoom plane1 city2 city0 fl5 fl4 fl1):
    success: 0.913
    effects: {(at plane1 city2): 0.952, (at plane1 city0): 0.952, (fuel-level plane1 fl5): 0.984,
      (fuel-level plane1 fl1): 0.984}
  (zoom plane1 city2 city0 fl5 fl4 fl2):
    success: 0.927
    effects: {(at plane1 city2): 0.99, (at plane1 city0): 0.99, (fuel-level plane1 fl5): 0.983,
      (fuel-level plane1 fl2): 0.983}
  (zoom plane1 city2 city0 fl5 fl4 fl3):
    success: 0.966
    effects: {(at plane1 city2): 0.993, (at plane1 city0): 0.993, (fuel-level plane1 fl5): 0.953,
      (fuel-level plane1 fl3): 0.953}
  (zoom plane1 city2 city0 fl5 fl4 fl4):
    success: 0.913
    effects: {(at plane1 city2): 0.973, (at plane1 city0): 0.973, (fuel-level plane1 fl5): 0.966,
      (fuel-level plane1 fl4): 0.966}
  (zoom plane1 city2 city0 fl5 fl4 fl5):
    success: 0.9
    effects: {(at plane1 city2): 0.98, (at plane1 city0): 0.98, (fuel-level plane1 fl5): 0.966}
  (zoom plane1 city2 city0 fl5 fl4 fl6):
    success: 0.908
    effects: {(at plane1 city2): 0.978, (at plane1 city0): 0.978, (fuel-level plane1 fl5): 0.989,
      (fuel-level plane1 fl6): 0.989}
  (zoom plane1 city2 city0 fl5 fl5 fl0):
    success: 0.926
    effects: {(at plane1 city2): 0.952, (at plane1 city0): 0.952, (fuel-level plane1 fl5): 0.977,
      (fuel-level plane1 fl0): 0.977}
  (zoom plane1 city2 city0 fl5 fl5 fl1):
    success: 0.911
    effects: {(at plane1 city2): 0.969, (at plane1 city0): 0.969, (fuel-level plane1 fl5): 0.968,
      (fuel-level plane1 fl1): 0.968}
  (zoom plane1 city2 city0 fl5 fl5 fl2):
    success: 0.989
    effects: {(at plane1 city2): 0.964, (at plane1 city0): 0.964, (fuel-level plane1 fl5): 0.982,
      (fuel-level plane1 fl2): 0.982}
  (zoom plane1 city2 city0 fl5 fl5 fl3):
    success: 0.944
    effects: {(at plane1 city2): 0.969, (at plane1 city0): 0.969, (fuel-level plane1 fl5): 0.993,
      (fuel-level plane1 fl3): 0.993}
  (zoom plane1 city2 city0 fl5 fl5 fl4):
    success: 0.973
    effects: {(at plane1 city2): 0.987, (at plane1 city0): 0.987, (fuel-level plane1 fl5): 0.985,
      (fuel-level plane1 fl4): 0.985}
  (zoom plane1 city2 city0 fl5 fl5 fl5):
    success: 0.924
    effects: {(at plane1 city2): 0.955, (at plane1 city0): 0.955, (fuel-level plane1 fl5): 0.984}
  (zoom plane1 city2 city0 fl5 fl5 fl6):
    success: 0.934
    effects: {(at plane1 city2): 0.99, (at plane1 city0): 0.99, (fuel-level plane1 fl5): 0.985,
      (fuel-level plane1 fl6): 0.985}
  (zoom plane1 city2 city0 fl5 fl6 fl0):
    success: 0.912
    effects: {(at plane1 city2): 0.987, (at plane1 city0): 0.987, (fuel-level plane1 fl5): 0.984,
      (fuel-level plane1 fl0): 0.984}
  (zoom plane1 city2 city0 fl5 fl6 fl1):
    success: 0.943
    effects: {(at plane1 city2): 0.964, (at plane1 city0): 0.964, (fuel-level plane1 fl5): 0.969,
      (fuel-level plane1 fl1): 0.969}
  (zoom plane1 city2 city0 fl5 fl6 fl2):
    success: 0.984
    effects: {(at plane1 city2): 0.958, (at plane1 city0): 0.958, (fuel-level plane1 fl5): 0.974,
      (fuel-level plane1 fl2): 0.974}
  (zoom plane1 city2 city0 fl5 fl6 fl3):
    success: 0.946
    effects: {(at plane1 city2): 0.982, (at plane1 city0): 0.982, (fuel-level plane1 fl5): 0.969,
      (fuel-level plane1 fl3): 0.969}
  (zoom plane1 city2 city0 fl5 fl6 fl4):
    success: 0.985
    effects: {(at plane1 city2): 0.995, (at plane1 city0): 0.995, (fuel-level plane1 fl5): 0.974,
      (fuel-level plane1 fl4): 0.974}
  (zoom plane1 city2 city0 fl5 fl6 fl5):
    success: 0.978
    effects: {(at plane1 city2): 0.959, (at plane1 city0): 0.959, (fuel-level plane1 fl5): 0.95}
  (zoom plane1 city2 city0 fl5 fl6 fl6):
    success: 0.906
    effects: {(at plane1 city2): 0.977, (at plane1 city0): 0.977, (fuel-level plane1 fl5): 0.964,
      (fuel-level plane1 fl6): 0.964}
  (zoom plane1 city2 city0 fl6 fl0 fl0):
    success: 0.905
    effects: {(at plane1 city2): 0.999, (at plane1 city0): 0.999, (fuel-level plane1 fl6): 0.957,
      (fuel-level plane1 fl0): 0.957}
  (zoom plane1 city2 city0 fl6 fl0 fl1):
    success: 0.922
    effects: {(at plane1 city2): 0.974, (at plane1 city0): 0.974, (fuel-level plane1 fl6): 0.975,
      (fuel-level plane1 fl1): 0.975}
  (zoom plane1 city2 city0 fl6 fl0 fl2):
    success: 0.92
    effects: {(at plane1 city2): 0.978, (at plane1 city0): 0.978, (fuel-level plane1 fl6): 0.977,
      (fuel-level plane1 fl2): 0.977}
  (zoom plane1 city2 city0 fl6 fl0 fl3):
    success: 0.926
    effects: {(at plane1 city2): 0.981, (at plane1 city0): 0.981, (fuel-level plane1 fl6): 0.997,
      (fuel-level plane1 fl3): 0.997}
  (zoom plane1 city2 city0 fl6 fl0 fl4):
    success: 0.978
    effects: {(at plane1 city2): 0.997, (at plane1 city0): 0.997, (fuel-level plane1 fl6): 0.987,
      (fuel-level plane1 fl4): 0.987}
  (zoom plane1 city2 city0 fl6 fl0 fl5):
    success: 0.962
    effects: {(at plane1 city2): 0.962, (at plane1 city0): 0.962, (fuel-level plane1 fl6): 0.99,
      (fuel-level plane1 fl5): 0.99}
  (zoom plane1 city2 city0 fl6 fl0 fl6):
    success: 0.951
    effects: {(at plane1 city2): 0.983, (at plane1 city0): 0.983, (fuel-level plane1 fl6): 0.955}
  (zoom plane1 city2 city0 fl6 fl1 fl0):
    success: 0.953
    effects: {(at plane1 city2): 0.971, (at plane1 city0): 0.971, (fuel-level plane1 fl6): 0.972,
      (fuel-level plane1 fl0): 0.972}
  (zoom plane1 city2 city0 fl6 fl1 fl1):
    success: 0.933
    effects: {(at plane1 city2): 0.977, (at plane1 city0): 0.977, (fuel-level plane1 fl6): 0.958,
      (fuel-level plane1 fl1): 0.958}
  (zoom plane1 city2 city0 fl6 fl1 fl2):
    success: 0.953
    effects: {(at plane1 city2): 0.994, (at plane1 city0): 0.994, (fuel-level plane1 fl6): 0.999,
      (fuel-level plane1 fl2): 0.999}
  (zoom plane1 city2 city0 fl6 fl1 fl3):
    success: 0.971
    effects: {(at plane1 city2): 0.972, (at plane1 city0): 0.972, (fuel-level plane1 fl6): 0.998,
      (fuel-level plane1 fl3): 0.998}
  (zoom plane1 city2 city0 fl6 fl1 fl4):
    success: 0.944
    effects: {(at plane1 city2): 0.997, (at plane1 city0): 0.997, (fuel-level plane1 fl6): 0.978,
      (fuel-level plane1 fl4): 0.978}
  (zoom plane1 city2 city0 fl6 fl1 fl5):
    success: 0.912
    effects: {(at plane1 city2): 0.959, (at plane1 city0): 0.959, (fuel-level plane1 fl6): 0.977,
      (fuel-level plane1 fl5): 0.977}
  (zoom plane1 city2 city0 fl6 fl1 fl6):
    success: 0.966
    effects: {(at plane1 city2): 0.978, (at plane1 city0): 0.978, (fuel-level plane1 fl6): 0.99}
  (zoom plane1 city2 city0 fl6 fl2 fl0):
    success: 0.989
    effects: {(at plane1 city2): 0.984, (at plane1 city0): 0.984, (fuel-level plane1 fl6): 0.999,
      (fuel-level plane1 fl0): 0.999}
  (zoom plane1 city2 city0 fl6 fl2 fl1):
    success: 0.959
    effects: {(at plane1 city2): 0.959, (at plane1 city0): 0.959, (fuel-level plane1 fl6): 0.97,
      (fuel-level plane1 fl1): 0.97}
  (zoom plane1 city2 city0 fl6 fl2 fl2):
    success: 0.929
    effects: {(at plane1 city2): 0.952, (at plane1 city0): 0.952, (fuel-level plane1 fl6): 0.964,
      (fuel-level plane1 fl2): 0.964}
  (zoom plane1 city2 city0 fl6 fl2 fl3):
    success: 0.948
    effects: {(at plane1 city2): 0.986, (at plane1 city0): 0.986, (fuel-level plane1 fl6): 0.988,
      (fuel-level plane1 fl3): 0.988}
  (zoom plane1 city2 city0 fl6 fl2 fl4):
    success: 0.963
    effects: {(at plane1 city2): 0.983, (at plane1 city0): 0.983, (fuel-level plane1 fl6): 0.986,
      (fuel-level plane1 fl4): 0.986}
  (zoom plane1 city2 city0 fl6 fl2 fl5):
    success: 0.902
    effects: {(at plane1 city2): 0.967, (at plane1 city0): 0.967, (fuel-level plane1 fl6): 0.98,
      (fuel-level plane1 fl5): 0.98}
  (zoom plane1 city2 city0 fl6 fl2 fl6):
    success: 0.931
    effects: {(at plane1 city2): 0.96, (at plane1 city0): 0.96, (fuel-level plane1 fl6): 0.969}
  (zoom plane1 city2 city0 fl6 fl3 fl0):
    success: 0.929
    effects: {(at plane1 city2): 0.976, (at plane1 city0): 0.976, (fuel-level plane1 fl6): 0.983,
      (fuel-level plane1 fl0): 0.983}
  (zoom plane1 city2 city0 fl6 fl3 fl1):
    success: 0.981
    effects: {(at plane1 city2): 0.95, (at plane1 city0): 0.95, (fuel-level plane1 fl6): 0.96,
      (fuel-level plane1 fl1): 0.96}
  (zoom plane1 city2 city0 fl6 fl3 fl2):
    success: 0.94
    effects: {(at plane1 city2): 0.972, (at plane1 city0): 0.972, (fuel-level plane1 fl6): 0.998,
      (fuel-level plane1 fl2): 0.998}
  (zoom plane1 city2 city0 fl6 fl3 fl3):
    success: 0.924
    effects: {(at plane1 city2): 0.987, (at plane1 city0): 0.987, (fuel-level plane1 fl6): 0.962,
      (fuel-level plane1 fl3): 0.962}
  (zoom plane1 city2 city0 fl6 fl3 fl4):
    success: 0.958
    effects: {(at plane1 city2): 0.957, (at plane1 city0): 0.957, (fuel-level plane1 fl6): 0.978,
      (fuel-level plane1 fl4): 0.978}
  (zoom plane1 city2 city0 fl6 fl3 fl5):
    success: 0.95
    effects: {(at plane1 city2): 0.96, (at plane1 city0): 0.96, (fuel-level plane1 fl6): 0.989,
      (fuel-level plane1 fl5): 0.989}
  (zoom plane1 city2 city0 fl6 fl3 fl6):
    success: 0.915
    effects: {(at plane1 city2): 0.97, (at plane1 city0): 0.97, (fuel-level plane1 fl6): 0.997}
  (zoom plane1 city2 city0 fl6 fl4 fl0):
    success: 0.933
    effects: {(at plane1 city2): 0.978, (at plane1 city0): 0.978, (fuel-level plane1 fl6): 0.95,
      (fuel-level plane1 fl0): 0.95}
  (zoom plane1 city2 city0 fl6 fl4 fl1):
    success: 0.963
    effects: {(at plane1 city2): 0.985, (at plane1 city0): 0.985, (fuel-level plane1 fl6): 0.956,
      (fuel-level plane1 fl1): 0.956}
  (zoom plane1 city2 city0 fl6 fl4 fl2):
    success: 0.921
    effects: {(at plane1 city2): 0.998, (at plane1 city0): 0.998, (fuel-level plane1 fl6): 0.97,
      (fuel-level plane1 fl2): 0.97}
  (zoom plane1 city2 city0 fl6 fl4 fl3):
    success: 0.941
    effects: {(at plane1 city2): 0.962, (at plane1 city0): 0.962, (fuel-level plane1 fl6): 0.96,
      (fuel-level plane1 fl3): 0.96}
  (zoom plane1 city2 city0 fl6 fl4 fl4):
    success: 0.953
    effects: {(at plane1 city2): 0.968, (at plane1 city0): 0.968, (fuel-level plane1 fl6): 0.962,
      (fuel-level plane1 fl4): 0.962}
  (zoom plane1 city2 city0 fl6 fl4 fl5):
    success: 0.97
    effects: {(at plane1 city2): 0.962, (at plane1 city0): 0.962, (fuel-level plane1 fl6): 0.994,
      (fuel-level plane1 fl5): 0.994}
  (zoom plane1 city2 city0 fl6 fl4 fl6):
    success: 0.944
    effects: {(at plane1 city2): 0.993, (at plane1 city0): 0.993, (fuel-level plane1 fl6): 0.952}
  (zoom plane1 city2 city0 fl6 fl5 fl0):
    success: 0.919
    effects: {(at plane1 city2): 0.996, (at plane1 city0): 0.996, (fuel-level plane1 fl6): 0.957,
      (fuel-level plane1 fl0): 0.957}
  (zoom plane1 city2 city0 fl6 fl5 fl1):
    success: 0.95
    effects: {(at plane1 city2): 0.997, (at plane1 city0): 0.997, (fuel-level plane1 fl6): 0.955,
      (fuel-level plane1 fl1): 0.955}
  (zoom plane1 city2 city0 fl6 fl5 fl2):
    success: 0.908
    effects: {(at plane1 city2): 0.987, (at plane1 city0): 0.987, (fuel-level plane1 fl6): 0.976,
      (fuel-level plane1 fl2): 0.976}
  (zoom plane1 city2 city0 fl6 fl5 fl3):
    success: 0.986
    effects: {(at plane1 city2): 0.981, (at plane1 city0): 0.981, (fuel-level plane1 fl6): 0.976,
      (fuel-level plane1 fl3): 0.976}
  (zoom plane1 city2 city0 fl6 fl5 fl4):
    success: 0.958
    effects: {(at plane1 city2): 0.984, (at plane1 city0): 0.984, (fuel-level plane1 fl6): 0.955,
      (fuel-level plane1 fl4): 0.955}
  (zoom plane1 city2 city0 fl6 fl5 fl5):
    success: 0.92
    effects: {(at plane1 city2): 0.98, (at plane1 city0): 0.98, (fuel-level plane1 fl6): 0.951,
      (fuel-level plane1 fl5): 0.951}
  (zoom plane1 city2 city0 fl6 fl5 fl6):
    success: 0.936
    effects: {(at plane1 city2): 0.99, (at plane1 city0): 0.99, (fuel-level plane1 fl6): 0.993}
  (zoom plane1 city2 city0 fl6 fl6 fl0):
    success: 0.966
    effects: {(at plane1 city2): 0.971, (at plane1 city0): 0.971, (fuel-level plane1 fl6): 0.967,
      (fuel-level plane1 fl0): 0.967}
  (zoom plane1 city2 city0 fl6 fl6 fl1):
    success: 0.975
    effects: {(at plane1 city2): 0.953, (at plane1 city0): 0.953, (fuel-level plane1 fl6): 0.963,
      (fuel-level plane1 fl1): 0.963}
  (zoom plane1 city2 city0 fl6 fl6 fl2):
    success: 0.976
    effects: {(at plane1 city2): 0.979, (at plane1 city0): 0.979, (fuel-level plane1 fl6): 0.969,
      (fuel-level plane1 fl2): 0.969}
  (zoom plane1 city2 city0 fl6 fl6 fl3):
    success: 0.949
    effects: {(at plane1 city2): 0.998, (at plane1 city0): 0.998, (fuel-level plane1 fl6): 0.976,
      (fuel-level plane1 fl3): 0.976}
  (zoom plane1 city2 city0 fl6 fl6 fl4):
    success: 0.967
    effects: {(at plane1 city2): 0.962, (at plane1 city0): 0.962, (fuel-level plane1 fl6): 0.981,
      (fuel-level plane1 fl4): 0.981}
  (zoom plane1 city2 city0 fl6 fl6 fl5):
    success: 0.983
    effects: {(at plane1 city2): 0.983, (at plane1 city0): 0.983, (fuel-level plane1 fl6): 0.951,
      (fuel-level plane1 fl5): 0.951}
  (zoom plane1 city2 city0 fl6 fl6 fl6):
    success: 0.909
    effects: {(at plane1 city2): 0.969, (at plane1 city0): 0.969, (fuel-level plane1 fl6): 0.989}
  (zoom plane1 city2 city1 fl0 fl0 fl0):
    success: 0.962
    effects: {(at plane1 city2): 0.989, (at plane1 city1): 0.989, (fuel-level plane1 fl0): 0.985}
  (zoom plane1 city2 city1 fl0 fl0 fl1):
    success: 0.937
    effects: {(at plane1 city2): 0.992, (at plane1 city1): 0.992, (fuel-level plane1 fl0): 0.97,
      (fuel-level plane1 fl1): 0.97}
  (zoom plane1 city2 city1 fl0 fl0 fl2):
    success: 0.951
    effects: {(at plane1 city2): 0.979, (at plane1 city1): 0.979, (fuel-level plane1 fl0): 0.992,
      (fuel-level plane1 fl2): 0.992}
  (zoom plane1 city2 city1 fl0 fl0 fl3):
    success: 0.96
    effects: {(at plane1 city2): 0.995, (at plane1 city1): 0.995, (fuel-level plane1 fl0): 0.975,
      (fuel-level plane1 fl3): 0.975}
  (zoom plane1 city2 city1 fl0 fl0 fl4):
    success: 0.958
    effects: {(at plane1 city2): 0.984, (at plane1 city1): 0.984, (fuel-level plane1 fl0): 0.969,
      (fuel-level plane1 fl4): 0.969}
  (zoom plane1 city2 city1 fl0 fl0 fl5):
    success: 0.954
    effects: {(at plane1 city2): 0.987, (at plane1 city1): 0.987, (fuel-level plane1 fl0): 0.979,
      (fuel-level plane1 fl5): 0.979}
  (zoom plane1 city2 city1 fl0 fl0 fl6):
    success: 0.939
    effects: {(at plane1 city2): 0.971, (at plane1 city1): 0.971, (fuel-level plane1 fl0): 0.984,
      (fuel-level plane1 fl6): 0.984}
  (zoom plane1 city2 city1 fl0 fl1 fl0):
    success: 0.965
    effects: {(at plane1 city2): 0.993, (at plane1 city1): 0.993, (fuel-level plane1 fl0): 0.977}
  (zoom plane1 city2 city1 fl0 fl1 fl1):
    success: 0.975
    effects: {(at plane1 city2): 0.994, (at plane1 city1): 0.994, (fuel-level plane1 fl0): 0.988,
      (fuel-level plane1 fl1): 0.988}
  (zoom plane1 city2 city1 fl0 fl1 fl2):
    success: 0.946
    effects: {(at plane1 city2): 0.994, (at plane1 city1): 0.994, (fuel-level plane1 fl0): 0.964,
      (fuel-level plane1 fl2): 0.964}
  (zoom plane1 city2 city1 fl0 fl1 fl3):
    success: 0.912
    effects: {(at plane1 city2): 0.986, (at plane1 city1): 0.986, (fuel-level plane1 fl0): 0.974,
      (fuel-level plane1 fl3): 0.974}
  (zoom plane1 city2 city1 fl0 fl1 fl4):
    success: 0.961
    effects: {(at plane1 city2): 0.993, (at plane1 city1): 0.993, (fuel-level plane1 fl0): 0.956,
      (fuel-level plane1 fl4): 0.956}
  (zoom plane1 city2 city1 fl0 fl1 fl5):
    success: 0.914
    effects: {(at plane1 city2): 0.973, (at plane1 city1): 0.973, (fuel-level plane1 fl0): 0.985,
      (fuel-level plane1 fl5): 0.985}
  (zoom plane1 city2 city1 fl0 fl1 fl6):
    success: 0.954
    effects: {(at plane1 city2): 0.957, (at plane1 city1): 0.957, (fuel-level plane1 fl0): 0.971,
      (fuel-level plane1 fl6): 0.971}
  (zoom plane1 city2 city1 fl0 fl2 fl0):
    success: 0.906
    effects: {(at plane1 city2): 0.952, (at plane1 city1): 0.952, (fuel-level plane1 fl0): 0.966}
  (zoom plane1 city2 city1 fl0 fl2 fl1):
    success: 0.956
    effects: {(at plane1 city2): 0.968, (at plane1 city1): 0.968, (fuel-level plane1 fl0): 0.963,
      (fuel-level plane1 fl1): 0.963}
  (zoom plane1 city2 city1 fl0 fl2 fl2):
    success: 0.97
    effects: {(at plane1 city2): 0.968, (at plane1 city1): 0.968, (fuel-level plane1 fl0): 0.963,
      (fuel-level plane1 fl2): 0.963}
  (zoom plane1 city2 city1 fl0 fl2 fl3):
    success: 0.955
    effects: {(at plane1 city2): 0.968, (at plane1 city1): 0.968, (fuel-level plane1 fl0): 0.954,
      (fuel-level plane1 fl3): 0.954}
  (zoom plane1 city2 city1 fl0 fl2 fl4):
    success: 0.976
    effects: {(at plane1 city2): 0.963, (at plane1 city1): 0.963, (fuel-level plane1 fl0): 0.994,
      (fuel-level plane1 fl4): 0.994}
  (zoom plane1 city2 city1 fl0 fl2 fl5):
    success: 0.936
    effects: {(at plane1 city2): 0.996, (at plane1 city1): 0.996, (fuel-level plane1 fl0): 0.96,
      (fuel-level plane1 fl5): 0.96}
  (zoom plane1 city2 city1 fl0 fl2 fl6):
    success: 0.947
    effects: {(fuel-level plane1 fl0): 0.974, (fuel-level plane1 fl6): 0.974}
  (zoom plane1 city2 city1 fl0 fl3 fl0):
    success: 0.977
    effects: {(at plane1 city2): 0.998, (at plane1 city1): 0.998, (fuel-level plane1 fl0): 0.993}
  (zoom plane1 city2 city1 fl0 fl3 fl1):
    success: 0.944
    effects: {(at plane1 city2): 0.991, (at plane1 city1): 0.991, (fuel-level plane1 fl0): 0.966,
      (fuel-level plane1 fl1): 0.966}
  (zoom plane1 city2 city1 fl0 fl3 fl2):
    success: 0.981
    effects: {(at plane1 city2): 0.995, (at plane1 city1): 0.995, (fuel-level plane1 fl0): 0.959,
      (fuel-level plane1 fl2): 0.959}
  (zoom plane1 city2 city1 fl0 fl3 fl3):
    success: 0.947
    effects: {(at plane1 city2): 0.99, (at plane1 city1): 0.99, (fuel-level plane1 fl0): 0.956,
      (fuel-level plane1 fl3): 0.956}
  (zoom plane1 city2 city1 fl0 fl3 fl4):
    success: 0.968
    effects: {(at plane1 city2): 0.969, (at plane1 city1): 0.969, (fuel-level plane1 fl0): 0.992,
      (fuel-level plane1 fl4): 0.992}
  (zoom plane1 city2 city1 fl0 fl3 fl5):
    success: 0.918
    effects: {(at plane1 city2): 0.966, (at plane1 city1): 0.966, (fuel-level plane1 fl0): 0.978,
      (fuel-level plane1 fl5): 0.978}
  (zoom plane1 city2 city1 fl0 fl3 fl6):
    success: 0.922
    effects: {(at plane1 city2): 0.975, (at plane1 city1): 0.975, (fuel-level plane1 fl0): 0.953,
      (fuel-level plane1 fl6): 0.953}
  (zoom plane1 city2 city1 fl0 fl4 fl0):
    success: 0.917
    effects: {(at plane1 city2): 0.981, (at plane1 city1): 0.981, (fuel-level plane1 fl0): 0.986}
  (zoom plane1 city2 city1 fl0 fl4 fl1):
    success: 0.97
    effects: {(at plane1 city2): 0.984, (at plane1 city1): 0.984, (fuel-level plane1 fl0): 0.973,
      (fuel-level plane1 fl1): 0.973}
  (zoom plane1 city2 city1 fl0 fl4 fl2):
    success: 0.981
    effects: {(at plane1 city2): 0.957, (at plane1 city1): 0.957, (fuel-level plane1 fl0): 0.978,
      (fuel-level plane1 fl2): 0.978}
  (zoom plane1 city2 city1 fl0 fl4 fl3):
    success: 0.964
    effects: {(at plane1 city2): 0.98, (at plane1 city1): 0.98, (fuel-level plane1 fl0): 0.983,
      (fuel-level plane1 fl3): 0.983}
  (zoom plane1 city2 city1 fl0 fl4 fl4):
    success: 0.92
    effects: {(at plane1 city2): 0.957, (at plane1 city1): 0.957, (fuel-level plane1 fl0): 0.953,
      (fuel-level plane1 fl4): 0.953}
  (zoom plane1 city2 city1 fl0 fl4 fl5):
    success: 0.97
    effects: {(at plane1 city2): 0.951, (at plane1 city1): 0.951, (fuel-level plane1 fl0): 0.993,
      (fuel-level plane1 fl5): 0.993}
  (zoom plane1 city2 city1 fl0 fl4 fl6):
    success: 0.933
    effects: {(at plane1 city2): 0.954, (at plane1 city1): 0.954, (fuel-level plane1 fl0): 0.993,
      (fuel-level plane1 fl6): 0.993}
  (zoom plane1 city2 city1 fl0 fl5 fl0):
    success: 0.958
    effects: {(at plane1 city2): 0.998, (at plane1 city1): 0.998, (fuel-level plane1 fl0): 0.982}
  (zoom plane1 city2 city1 fl0 fl5 fl1):
    success: 0.949
    effects: {(at plane1 city2): 0.968, (at plane1 city1): 0.968, (fuel-level plane1 fl0): 0.999,
      (fuel-level plane1 fl1): 0.999}
  (zoom plane1 city2 city1 fl0 fl5 fl2):
    success: 0.91
    effects: {(at plane1 city2): 0.973, (at plane1 city1): 0.973, (fuel-level plane1 fl0): 0.986,
      (fuel-level plane1 fl2): 0.986}
  (zoom plane1 city2 city1 fl0 fl5 fl3):
    success: 0.941
    effects: {(at plane1 city2): 0.959, (at plane1 city1): 0.959, (fuel-level plane1 fl0): 0.952,
      (fuel-level plane1 fl3): 0.952}
  (zoom plane1 city2 city1 fl0 fl5 fl4):
    success: 0.972
    effects: {(at plane1 city2): 0.98, (at plane1 city1): 0.98, (fuel-level plane1 fl0): 0.999,
      (fuel-level plane1 fl4): 0.999}
  (zoom plane1 city2 city1 fl0 fl5 fl5):
    success: 0.978
    effects: {(at plane1 city2): 0.951, (at plane1 city1): 0.951, (fuel-level plane1 fl0): 0.998,
      (fuel-level plane1 fl5): 0.998}
  (zoom plane1 city2 city1 fl0 fl5 fl6):
    success: 0.979
    effects: {(at plane1 city2): 0.965, (at plane1 city1): 0.965, (fuel-level plane1 fl0): 0.955,
      (fuel-level plane1 fl6): 0.955}
  (zoom plane1 city2 city1 fl0 fl6 fl0):
    success: 0.959
    effects: {(at plane1 city2): 0.951, (at plane1 city1): 0.951, (fuel-level plane1 fl0): 0.979}
  (zoom plane1 city2 city1 fl0 fl6 fl1):
    success: 0.911
    effects: {(at plane1 city2): 0.997, (at plane1 city1): 0.997, (fuel-level plane1 fl0): 0.951,
      (fuel-level plane1 fl1): 0.951}
  (zoom plane1 city2 city1 fl0 fl6 fl2):
    success: 0.973
    effects: {(at plane1 city2): 0.984, (at plane1 city1): 0.984, (fuel-level plane1 fl0): 0.993,
      (fuel-level plane1 fl2): 0.993}
  (zoom plane1 city2 city1 fl0 fl6 fl3):
    success: 0.981
    effects: {(at plane1 city2): 0.951, (at plane1 city1): 0.951, (fuel-level plane1 fl0): 0.958,
      (fuel-level plane1 fl3): 0.958}
  (zoom plane1 city2 city1 fl0 fl6 fl4):
    success: 0.966
    effects: {(at plane1 city2): 0.999, (at plane1 city1): 0.999, (fuel-level plane1 fl0): 0.96,
      (fuel-level plane1 fl4): 0.96}
  (zoom plane1 city2 city1 fl0 fl6 fl5):
    success: 0.919
    effects: {(at plane1 city2): 0.973, (at plane1 city1): 0.973, (fuel-level plane1 fl0): 0.991,
      (fuel-level plane1 fl5): 0.991}
  (zoom plane1 city2 city1 fl0 fl6 fl6):
    success: 0.989
    effects: {(at plane1 city2): 0.981, (at plane1 city1): 0.981, (fuel-level plane1 fl0): 0.974,
      (fuel-level plane1 fl6): 0.974}
  (zoom plane1 city2 city1 fl1 fl0 fl0):
    success: 0.913
    effects: {(at plane1 city2): 0.978, (at plane1 city1): 0.978, (fuel-level plane1 fl1): 0.963,
      (fuel-level plane1 fl0): 0.963}
  (zoom plane1 city2 city1 fl1 fl0 fl1):
    success: 0.907
    effects: {(at plane1 city2): 0.967, (at plane1 city1): 0.967, (fuel-level plane1 fl1): 0.957}
  (zoom plane1 city2 city1 fl1 fl0 fl2):
    success: 0.931
    effects: {(at plane1 city2): 0.961, (at plane1 city1): 0.961, (fuel-level plane1 fl1): 0.976,
      (fuel-level plane1 fl2): 0.976}
  (zoom plane1 city2 city1 fl1 fl0 fl3):
    success: 0.958
    effects: {(at plane1 city2): 0.978, (at plane1 city1): 0.978, (fuel-level plane1 fl1): 0.998,
      (fuel-level plane1 fl3): 0.998}
  (zoom plane1 city2 city1 fl1 fl0 fl4):
    success: 0.931
    effects: {(at plane1 city2): 0.972, (at plane1 city1): 0.972, (fuel-level plane1 fl1): 0.987,
      (fuel-level plane1 fl4): 0.987}
  (zoom plane1 city2 city1 fl1 fl0 fl5):
    success: 0.947
    effects: {(at plane1 city2): 0.96, (at plane1 city1): 0.96, (fuel-level plane1 fl1): 0.983,
      (fuel-level plane1 fl5): 0.983}
  (zoom plane1 city2 city1 fl1 fl0 fl6):
    success: 0.928
    effects: {(at plane1 city2): 0.989, (at plane1 city1): 0.989, (fuel-level plane1 fl1): 0.956,
      (fuel-level plane1 fl6): 0.956}
  (zoom plane1 city2 city1 fl1 fl1 fl0):
    success: 0.912
    effects: {(at plane1 city2): 0.98, (at plane1 city1): 0.98, (fuel-level plane1 fl1): 0.994,
      (fuel-level plane1 fl0): 0.994}
  (zoom plane1 city2 city1 fl1 fl1 fl1):
    success: 0.91
    effects: {(at plane1 city2): 0.982, (at plane1 city1): 0.982, (fuel-level plane1 fl1): 0.958}
  (zoom plane1 city2 city1 fl1 fl1 fl2):
    success: 0.932
    effects: {(at plane1 city2): 0.975, (at plane1 city1): 0.975, (fuel-level plane1 fl1): 0.974,
      (fuel-level plane1 fl2): 0.974}
  (zoom plane1 city2 city1 fl1 fl1 fl3):
    success: 0.98
    effects: {(at plane1 city2): 0.979, (at plane1 city1): 0.979, (fuel-level plane1 fl1): 0.969,
      (fuel-level plane1 fl3): 0.969}
  (zoom plane1 city2 city1 fl1 fl1 fl4):
    success: 0.909
    effects: {(at plane1 city2): 0.989, (at plane1 city1): 0.989, (fuel-level plane1 fl1): 0.957,
      (fuel-level plane1 fl4): 0.957}
  (zoom plane1 city2 city1 fl1 fl1 fl5):
    success: 0.943
    effects: {(at plane1 city2): 0.983, (at plane1 city1): 0.983, (fuel-level plane1 fl1): 0.987,
      (fuel-level plane1 fl5): 0.987}
  (zoom plane1 city2 city1 fl1 fl1 fl6):
    success: 0.959
    effects: {(at plane1 city2): 0.96, (at plane1 city1): 0.96, (fuel-level plane1 fl1): 0.962,
      (fuel-level plane1 fl6): 0.962}
  (zoom plane1 city2 city1 fl1 fl2 fl0):
    success: 0.945
    effects: {(at plane1 city2): 0.954, (at plane1 city1): 0.954, (fuel-level plane1 fl1): 0.994,
      (fuel-level plane1 fl0): 0.994}
  (zoom plane1 city2 city1 fl1 fl2 fl1):
    success: 0.936
    effects: {(at plane1 city2): 0.965, (at plane1 city1): 0.965, (fuel-level plane1 fl1): 0.986}
  (zoom plane1 city2 city1 fl1 fl2 fl2):
    success: 0.941
    effects: {(at plane1 city2): 0.979, (at plane1 city1): 0.979, (fuel-level plane1 fl1): 0.991,
      (fuel-level plane1 fl2): 0.991}
  (zoom plane1 city2 city1 fl1 fl2 fl3):
    success: 0.918
    effects: {(at plane1 city2): 0.996, (at plane1 city1): 0.996, (fuel-level plane1 fl1): 0.991,
      (fuel-level plane1 fl3): 0.991}
  (zoom plane1 city2 city1 fl1 fl2 fl4):
    success: 0.959
    effects: {(at plane1 city2): 0.99, (at plane1 city1): 0.99, (fuel-level plane1 fl1): 0.988,
      (fuel-level plane1 fl4): 0.988}
  (zoom plane1 city2 city1 fl1 fl2 fl5):
    success: 0.965
    effects: {(at plane1 city2): 0.955, (at plane1 city1): 0.955, (fuel-level plane1 fl1): 0.976,
      (fuel-level plane1 fl5): 0.976}
  (zoom plane1 city2 city1 fl1 fl2 fl6):
    success: 0.926
    effects: {(at plane1 city2): 0.959, (at plane1 city1): 0.959, (fuel-level plane1 fl1): 0.987,
      (fuel-level plane1 fl6): 0.987}
  (zoom plane1 city2 city1 fl1 fl3 fl0):
    success: 0.985
    effects: {(at plane1 city2): 0.951, (at plane1 city1): 0.951, (fuel-level plane1 fl1): 0.978,
      (fuel-level plane1 fl0): 0.978}
  (zoom plane1 city2 city1 fl1 fl3 fl1):
    success: 0.906
    effects: {(at plane1 city2): 0.984, (at plane1 city1): 0.984, (fuel-level plane1 fl1): 0.984}
  (zoom plane1 city2 city1 fl1 fl3 fl2):
    success: 0.955
    effects: {(at plane1 city2): 0.975, (at plane1 city1): 0.975, (fuel-level plane1 fl1): 0.983,
      (fuel-level plane1 fl2): 0.983}
  (zoom plane1 city2 city1 fl1 fl3 fl3):
    success: 0.985
    effects: {(at plane1 city2): 0.989, (at plane1 city1): 0.989, (fuel-level plane1 fl1): 0.952,
      (fuel-level plane1 fl3): 0.952}
  (zoom plane1 city2 city1 fl1 fl3 fl4):
    success: 0.908
    effects: {(at plane1 city2): 0.967, (at plane1 city1): 0.967, (fuel-level plane1 fl1): 0.972,
      (fuel-level plane1 fl4): 0.972}
  (zoom plane1 city2 city1 fl1 fl3 fl5):
    success: 0.985
    effects: {(at plane1 city2): 0.971, (at plane1 city1): 0.971, (fuel-level plane1 fl1): 0.977,
      (fuel-level plane1 fl5): 0.977}
  (zoom plane1 city2 city1 fl1 fl3 fl6):
    success: 0.906
    effects: {(at plane1 city2): 0.967, (at plane1 city1): 0.967, (fuel-level plane1 fl1): 0.981,
      (fuel-level plane1 fl6): 0.981}
  (zoom plane1 city2 city1 fl1 fl4 fl0):
    success: 0.979
    effects: {(at plane1 city2): 0.993, (at plane1 city1): 0.993, (fuel-level plane1 fl1): 0.986,
      (fuel-level plane1 fl0): 0.986}
  (zoom plane1 city2 city1 fl1 fl4 fl1):
    success: 0.976
    effects: {(at plane1 city2): 0.957, (at plane1 city1): 0.957, (fuel-level plane1 fl1): 0.988}
  (zoom plane1 city2 city1 fl1 fl4 fl2):
    success: 0.986
    effects: {(at plane1 city2): 0.998, (at plane1 city1): 0.998, (fuel-level plane1 fl1): 0.976,
      (fuel-level plane1 fl2): 0.976}
  (zoom plane1 city2 city1 fl1 fl4 fl3):
    success: 0.933
    effects: {(at plane1 city2): 0.977, (at plane1 city1): 0.977, (fuel-level plane1 fl1): 0.956,
      (fuel-level plane1 fl3): 0.956}
  (zoom plane1 city2 city1 fl1 fl4 fl4):
    success: 0.936
    effects: {(at plane1 city2): 0.968, (at plane1 city1): 0.968, (fuel-level plane1 fl1): 0.984,
      (fuel-level plane1 fl4): 0.984}
  (zoom plane1 city2 city1 fl1 fl4 fl5):
    success: 0.956
    effects: {(at plane1 city2): 0.997, (at plane1 city1): 0.997, (fuel-level plane1 fl1): 0.954,
      (fuel-level plane1 fl5): 0.954}
  (zoom plane1 city2 city1 fl1 fl4 fl6):
    success: 0.963
    effects: {(at plane1 city2): 0.961, (at plane1 city1): 0.961, (fuel-level plane1 fl1): 0.999,
      (fuel-level plane1 fl6): 0.999}
  (zoom plane1 city2 city1 fl1 fl5 fl0):
    success: 0.937
    effects: {(at plane1 city2): 0.951, (at plane1 city1): 0.951, (fuel-level plane1 fl1): 0.966,
      (fuel-level plane1 fl0): 0.966}
  (zoom plane1 city2 city1 fl1 fl5 fl1):
    success: 0.923
    effects: {(at plane1 city2): 0.987, (at plane1 city1): 0.987, (fuel-level plane1 fl1): 0.957}
  (zoom plane1 city2 city1 fl1 fl5 fl2):
    success: 0.952
    effects: {(at plane1 city2): 0.994, (at plane1 city1): 0.994, (fuel-level plane1 fl1): 0.964,
      (fuel-level plane1 fl2): 0.964}
  (zoom plane1 city2 city1 fl1 fl5 fl3):
    success: 0.926
    effects: {(at plane1 city2): 0.951, (at plane1 city1): 0.951, (fuel-level plane1 fl1): 0.963,
      (fuel-level plane1 fl3): 0.963}
  (zoom plane1 city2 city1 fl1 fl5 fl4):
    success: 0.95
    effects: {(at plane1 city2): 0.965, (at plane1 city1): 0.965, (fuel-level plane1 fl1): 0.957,
      (fuel-level plane1 fl4): 0.957}
  (zoom plane1 city2 city1 fl1 fl5 fl5):
    success: 0.984
    effects: {(at plane1 city2): 0.96, (at plane1 city1): 0.96, (fuel-level plane1 fl1): 0.96,
      (fuel-level plane1 fl5): 0.96}
  (zoom plane1 city2 city1 fl1 fl5 fl6):
    success: 0.986
    effects: {(at plane1 city2): 0.957, (at plane1 city1): 0.957, (fuel-level plane1 fl1): 0.968,
      (fuel-level plane1 fl6): 0.968}
  (zoom plane1 city2 city1 fl1 fl6 fl0):
    success: 0.971
    effects: {(at plane1 city2): 0.961, (at plane1 city1): 0.961, (fuel-level plane1 fl1): 0.991,
      (fuel-level plane1 fl0): 0.991}
  (zoom plane1 city2 city1 fl1 fl6 fl1):
    success: 0.942
    effects: {(at plane1 city2): 0.959, (at plane1 city1): 0.959, (fuel-level plane1 fl1): 0.985}
  (zoom plane1 city2 city1 fl1 fl6 fl2):
    success: 0.974
    effects: {(at plane1 city2): 0.96, (at plane1 city1): 0.96, (fuel-level plane1 fl1): 0.995,
      (fuel-level plane1 fl2): 0.995}
  (zoom plane1 city2 city1 fl1 fl6 fl3):
    success: 0.951
    effects: {(at plane1 city2): 0.951, (at plane1 city1): 0.951, (fuel-level plane1 fl1): 0.989,
      (fuel-level plane1 fl3): 0.989}
  (zoom plane1 city2 city1 fl1 fl6 fl4):
    success: 0.972
    effects: {(at plane1 city2): 0.951, (at plane1 city1): 0.951, (fuel-level plane1 fl1): 0.973,
      (fuel-level plane1 fl4): 0.973}
  (zoom plane1 city2 city1 fl1 fl6 fl5):
    success: 0.939
    effects: {(at plane1 city2): 0.978, (at plane1 city1): 0.978, (fuel-level plane1 fl1): 0.983,
      (fuel-level plane1 fl5): 0.983}
  (zoom plane1 city2 city1 fl1 fl6 fl6):
    success: 0.98
    effects: {(at plane1 city2): 0.992, (at plane1 city1): 0.992, (fuel-level plane1 fl1): 0.998,
      (fuel-level plane1 fl6): 0.998}
  (zoom plane1 city2 city1 fl2 fl0 fl0):
    success: 0.924
    effects: {(fuel-level plane1 fl2): 0.968, (fuel-level plane1 fl0): 0.968}
  (zoom plane1 city2 city1 fl2 fl0 fl1):
    success: 0.946
    effects: {(at plane1 city2): 0.985, (at plane1 city1): 0.985, (fuel-level plane1 fl2): 0.952,
      (fuel-level plane1 fl1): 0.952}
  (zoom plane1 city2 city1 fl2 fl0 fl2):
    success: 0.904
    effects: {(at plane1 city2): 0.966, (at plane1 city1): 0.966, (fuel-level plane1 fl2): 0.97}
  (zoom plane1 city2 city1 fl2 fl0 fl3):
    success: 0.944
    effects: {(at plane1 city2): 0.997, (at plane1 city1): 0.997, (fuel-level plane1 fl2): 0.991,
      (fuel-level plane1 fl3): 0.991}
  (zoom plane1 city2 city1 fl2 fl0 fl4):
    success: 0.97
    effects: {(at plane1 city2): 0.978, (at plane1 city1): 0.978, (fuel-level plane1 fl2): 0.971,
      (fuel-level plane1 fl4): 0.971}
  (zoom plane1 city2 city1 fl2 fl0 fl5):
    success: 0.903
    effects: {(at plane1 city2): 0.97, (at plane1 city1): 0.97, (fuel-level plane1 fl2): 0.973,
      (fuel-level plane1 fl5): 0.973}
  (zoom plane1 city2 city1 fl2 fl0 fl6):
    success: 0.971
    effects: {(at plane1 city2): 0.967, (at plane1 city1): 0.967, (fuel-level plane1 fl2): 0.953,
      (fuel-level plane1 fl6): 0.953}
  (zoom plane1 city2 city1 fl2 fl1 fl0):
    success: 0.943
    effects: {(at plane1 city2): 0.976, (at plane1 city1): 0.976, (fuel-level plane1 fl2): 0.962,
      (fuel-level plane1 fl0): 0.962}
  (zoom plane1 city2 city1 fl2 fl1 fl1):
    success: 0.918
    effects: {(at plane1 city2): 0.986, (at plane1 city1): 0.986, (fuel-level plane1 fl2): 0.969,
      (fuel-level plane1 fl1): 0.969}
  (zoom plane1 city2 city1 fl2 fl1 fl2):
    success: 0.927
    effects: {(at plane1 city2): 0.951, (at plane1 city1): 0.951}
  (zoom plane1 city2 city1 fl2 fl1 fl3):
    success: 0.969
    effects: {(at plane1 city2): 0.985, (at plane1 city1): 0.985, (fuel-level plane1 fl2): 0.957,
      (fuel-level plane1 fl3): 0.957}
  (zoom plane1 city2 city1 fl2 fl1 fl4):
    success: 0.908
    effects: {(at plane1 city2): 0.951, (at plane1 city1): 0.951, (fuel-level plane1 fl2): 0.969,
      (fuel-level plane1 fl4): 0.969}
  (zoom plane1 city2 city1 fl2 fl1 fl5):
    success: 0.99
    effects: {(at plane1 city2): 0.977, (at plane1 city1): 0.977, (fuel-level plane1 fl2): 0.982,
      (fuel-level plane1 fl5): 0.982}
  (zoom plane1 city2 city1 fl2 fl1 fl6):
    success: 0.952
    effects: {(at plane1 city2): 0.993, (at plane1 city1): 0.993, (fuel-level plane1 fl2): 0.978,
      (fuel-level plane1 fl6): 0.978}
  (zoom plane1 city2 city1 fl2 fl2 fl0):
    success: 0.903
    effects: {(at plane1 city2): 0.997, (at plane1 city1): 0.997, (fuel-level plane1 fl2): 0.962,
      (fuel-level plane1 fl0): 0.962}
  (zoom plane1 city2 city1 fl2 fl2 fl1):
    success: 0.952
    effects: {(at plane1 city2): 0.995, (at plane1 city1): 0.995, (fuel-level plane1 fl2): 0.974,
      (fuel-level plane1 fl1): 0.974}
  (zoom plane1 city2 city1 fl2 fl2 fl2):
    success: 0.906
    effects: {(at plane1 city2): 0.962, (at plane1 city1): 0.962, (fuel-level plane1 fl2): 0.989}
  (zoom plane1 city2 city1 fl2 fl2 fl3):
    success: 0.928
    effects: {(at plane1 city2): 0.961, (at plane1 city1): 0.961, (fuel-level plane1 fl2): 0.996,
      (fuel-level plane1 fl3): 0.996}
  (zoom plane1 city2 city1 fl2 fl2 fl4):
    success: 0.944
    effects: {(at plane1 city2): 0.962, (at plane1 city1): 0.962, (fuel-level plane1 fl2): 0.979,
      (fuel-level plane1 fl4): 0.979}
  (zoom plane1 city2 city1 fl2 fl2 fl5):
    success: 0.988
    effects: {(at plane1 city2): 0.968, (at plane1 city1): 0.968, (fuel-level plane1 fl2): 0.959,
      (fuel-level plane1 fl5): 0.959}
  (zoom plane1 city2 city1 fl2 fl2 fl6):
    success: 0.919
    effects: {(at plane1 city2): 0.972, (at plane1 city1): 0.972, (fuel-level plane1 fl2): 0.969,
      (fuel-level plane1 fl6): 0.969}
  (zoom plane1 city2 city1 fl2 fl3 fl0):
    success: 0.931
    effects: {(at plane1 city2): 0.966, (at plane1 city1): 0.966, (fuel-level plane1 fl2): 0.987,
      (fuel-level plane1 fl0): 0.987}
  (zoom plane1 city2 city1 fl2 fl3 fl1):
    success: 0.934
    effects: {(at plane1 city2): 0.976, (at plane1 city1): 0.976, (fuel-level plane1 fl2): 0.985,
      (fuel-level plane1 fl1): 0.985}
  (zoom plane1 city2 city1 fl2 fl3 fl2):
    success: 0.918
    effects: {(at plane1 city2): 0.983, (at plane1 city1): 0.983, (fuel-level plane1 fl2): 0.986}
  (zoom plane1 city2 city1 fl2 fl3 fl3):
    success: 0.956
    effects: {(at plane1 city2): 0.968, (at plane1 city1): 0.968, (fuel-level plane1 fl2): 0.98,
      (fuel-level plane1 fl3): 0.98}
  (zoom plane1 city2 city1 fl2 fl3 fl4):
    success: 0.959
    effects: {(at plane1 city2): 0.983, (at plane1 city1): 0.983, (fuel-level plane1 fl2): 0.965,
      (fuel-level plane1 fl4): 0.965}
  (zoom plane1 city2 city1 fl2 fl3 fl5):
    success: 0.917
    effects: {(at plane1 city2): 0.991, (at plane1 city1): 0.991, (fuel-level plane1 fl2): 0.967,
      (fuel-level plane1 fl5): 0.967}
  (zoom plane1 city2 city1 fl2 fl3 fl6):
    success: 0.913
    effects: {(at plane1 city2): 0.989, (at plane1 city1): 0.989, (fuel-level plane1 fl2): 0.951,
      (fuel-level plane1 fl6): 0.951}
  (zoom plane1 city2 city1 fl2 fl4 fl0):
    success: 0.933
    effects: {(at plane1 city2): 0.983, (at plane1 city1): 0.983, (fuel-level plane1 fl2): 0.96,
      (fuel-level plane1 fl0): 0.96}
  (zoom plane1 city2 city1 fl2 fl4 fl1):
    success: 0.976
    effects: {(at plane1 city2): 0.984, (at plane1 city1): 0.984, (fuel-level plane1 fl2): 0.997,
      (fuel-level plane1 fl1): 0.997}
  (zoom plane1 city2 city1 fl2 fl4 fl2):
    success: 0.955
    effects: {(at plane1 city2): 0.999, (at plane1 city1): 0.999, (fuel-level plane1 fl2): 0.991}
  (zoom plane1 city2 city1 fl2 fl4 fl3):
    success: 0.957
    effects: {(at plane1 city2): 0.961, (at plane1 city1): 0.961, (fuel-level plane1 fl2): 0.996,
      (fuel-level plane1 fl3): 0.996}
  (zoom plane1 city2 city1 fl2 fl4 fl4):
    success: 0.961
    effects: {(at plane1 city2): 0.999, (at plane1 city1): 0.999, (fuel-level plane1 fl2): 0.971,
      (fuel-level plane1 fl4): 0.971}
  (zoom plane1 city2 city1 fl2 fl4 fl5):
    success: 0.976
    effects: {(at plane1 city2): 0.96, (at plane1 city1): 0.96, (fuel-level plane1 fl2): 0.957,
      (fuel-level plane1 fl5): 0.957}
  (zoom plane1 city2 city1 fl2 fl4 fl6):
    success: 0.957
    effects: {(at plane1 city2): 0.999, (at plane1 city1): 0.999, (fuel-level plane1 fl2): 0.954,
      (fuel-level plane1 fl6): 0.954}
  (zoom plane1 city2 city1 fl2 fl5 fl0):
    success: 0.972
    effects: {(at plane1 city2): 0.984, (at plane1 city1): 0.984, (fuel-level plane1 fl2): 0.986,
      (fuel-level plane1 fl0): 0.986}
  (zoom plane1 city2 city1 fl2 fl5 fl1):
    success: 0.958
    effects: {(at plane1 city2): 0.983, (at plane1 city1): 0.983, (fuel-level plane1 fl2): 0.95,
      (fuel-level plane1 fl1): 0.95}
  (zoom plane1 city2 city1 fl2 fl5 fl2):
    success: 0.941
    effects: {(at plane1 city2): 0.968, (at plane1 city1): 0.968, (fuel-level plane1 fl2): 0.999}
  (zoom plane1 city2 city1 fl2 fl5 fl3):
    success: 0.961
    effects: {(at plane1 city2): 0.965, (at plane1 city1): 0.965, (fuel-level plane1 fl2): 0.99,
      (fuel-level plane1 fl3): 0.99}
  (zoom plane1 city2 city1 fl2 fl5 fl4):
    success: 0.964
    effects: {(at plane1 city2): 0.959, (at plane1 city1): 0.959, (fuel-level plane1 fl2): 0.958,
      (fuel-level plane1 fl4): 0.958}
  (zoom plane1 city2 city1 fl2 fl5 fl5):
    success: 0.982
    effects: {(at plane1 city2): 0.986, (at plane1 city1): 0.986, (fuel-level plane1 fl2): 0.974,
      (fuel-level plane1 fl5): 0.974}
  (zoom plane1 city2 city1 fl2 fl5 fl6):
    success: 0.986
    effects: {(at plane1 city2): 0.99, (at plane1 city1): 0.99, (fuel-level plane1 fl2): 0.963,
      (fuel-level plane1 fl6): 0.963}
  (zoom plane1 city2 city1 fl2 fl6 fl0):
    success: 0.917
    effects: {(at plane1 city2): 0.983, (at plane1 city1): 0.983, (fuel-level plane1 fl2): 0.951,
      (fuel-level plane1 fl0): 0.951}
  (zoom plane1 city2 city1 fl2 fl6 fl1):
    success: 0.91
    effects: {(at plane1 city2): 0.999, (at plane1 city1): 0.999, (fuel-level plane1 fl2): 0.957,
      (fuel-level plane1 fl1): 0.957}
  (zoom plane1 city2 city1 fl2 fl6 fl2):
    success: 0.964
    effects: {(at plane1 city2): 0.995, (at plane1 city1): 0.995, (fuel-level plane1 fl2): 0.951}
  (zoom plane1 city2 city1 fl2 fl6 fl3):
    success: 0.925
    effects: {(at plane1 city2): 0.957, (at plane1 city1): 0.957, (fuel-level plane1 fl2): 0.997,
      (fuel-level plane1 fl3): 0.997}
  (zoom plane1 city2 city1 fl2 fl6 fl4):
    success: 0.903
    effects: {(at plane1 city2): 0.983, (at plane1 city1): 0.983}
  (zoom plane1 city2 city1 fl2 fl6 fl5):
    success: 0.988
    effects: {(at plane1 city2): 0.966, (at plane1 city1): 0.966, (fuel-level plane1 fl2): 0.985,
      (fuel-level plane1 fl5): 0.985}
  (zoom plane1 city2 city1 fl2 fl6 fl6):
    success: 0.949
    effects: {(at plane1 city2): 0.997, (at plane1 city1): 0.997, (fuel-level plane1 fl2): 0.975,
      (fuel-level plane1 fl6): 0.975}
  (zoom plane1 city2 city1 fl3 fl0 fl0):
    success: 0.958
    effects: {(at plane1 city2): 0.951, (at plane1 city1): 0.951, (fuel-level plane1 fl3): 0.971,
      (fuel-level plane1 fl0): 0.971}
  (zoom plane1 city2 city1 fl3 fl0 fl1):
    success: 0.949
    effects: {(at plane1 city2): 0.993, (at plane1 city1): 0.993, (fuel-level plane1 fl3): 0.971,
      (fuel-level plane1 fl1): 0.971}
  (zoom plane1 city2 city1 fl3 fl0 fl2):
    success: 0.96
    effects: {(at plane1 city2): 0.987, (at plane1 city1): 0.987, (fuel-level plane1 fl3): 0.976,
      (fuel-level plane1 fl2): 0.976}
  (zoom plane1 city2 city1 fl3 fl0 fl3):
    success: 0.914
    effects: {(at plane1 city2): 0.951, (at plane1 city1): 0.951, (fuel-level plane1 fl3): 0.961}
  (zoom plane1 city2 city1 fl3 fl0 fl4):
    success: 0.949
    effects: {(at plane1 city2): 0.969, (at plane1 city1): 0.969, (fuel-level plane1 fl3): 0.971,
      (fuel-level plane1 fl4): 0.971}
  (zoom plane1 city2 city1 fl3 fl0 fl5):
    success: 0.969
    effects: {(at plane1 city2): 0.994, (at plane1 city1): 0.994, (fuel-level plane1 fl3): 0.993,
      (fuel-level plane1 fl5): 0.993}
  (zoom plane1 city2 city1 fl3 fl0 fl6):
    success: 0.907
    effects: {(at plane1 city2): 0.962, (at plane1 city1): 0.962, (fuel-level plane1 fl3): 0.963,
      (fuel-level plane1 fl6): 0.963}
  (zoom plane1 city2 city1 fl3 fl1 fl0):
    success: 0.923
    effects: {(at plane1 city2): 0.982, (at plane1 city1): 0.982, (fuel-level plane1 fl3): 0.974,
      (fuel-level plane1 fl0): 0.974}
  (zoom plane1 city2 city1 fl3 fl1 fl1):
    success: 0.986
    effects: {(at plane1 city2): 0.996, (at plane1 city1): 0.996, (fuel-level plane1 fl3): 0.952,
      (fuel-level plane1 fl1): 0.952}
  (zoom plane1 city2 city1 fl3 fl1 fl2):
    success: 0.959
    effects: {(at plane1 city2): 0.996, (at plane1 city1): 0.996, (fuel-level plane1 fl3): 0.953,
      (fuel-level plane1 fl2): 0.953}
  (zoom plane1 city2 city1 fl3 fl1 fl3):
    success: 0.924
    effects: {(at plane1 city2): 0.983, (at plane1 city1): 0.983, (fuel-level plane1 fl3): 0.962}
  (zoom plane1 city2 city1 fl3 fl1 fl4):
    success: 0.92
    effects: {(at plane1 city2): 0.969, (at plane1 city1): 0.969, (fuel-level plane1 fl3): 0.953,
      (fuel-level plane1 fl4): 0.953}
  (zoom plane1 city2 city1 fl3 fl1 fl5):
    success: 0.977
    effects: {(at plane1 city2): 0.957, (at plane1 city1): 0.957, (fuel-level plane1 fl3): 0.975,
      (fuel-level plane1 fl5): 0.975}
  (zoom plane1 city2 city1 fl3 fl1 fl6):
    success: 0.957
    effects: {(at plane1 city2): 0.986, (at plane1 city1): 0.986, (fuel-level plane1 fl3): 0.998,
      (fuel-level plane1 fl6): 0.998}
  (zoom plane1 city2 city1 fl3 fl2 fl0):
    success: 0.938
    effects: {(at plane1 city2): 0.955, (at plane1 city1): 0.955, (fuel-level plane1 fl3): 0.996,
      (fuel-level plane1 fl0): 0.996}
  (zoom plane1 city2 city1 fl3 fl2 fl1):
    success: 0.969
    effects: {(at plane1 city2): 0.995, (at plane1 city1): 0.995, (fuel-level plane1 fl3): 0.981,
      (fuel-level plane1 fl1): 0.981}
  (zoom plane1 city2 city1 fl3 fl2 fl2):
    success: 0.973
    effects: {(at plane1 city2): 0.978, (at plane1 city1): 0.978, (fuel-level plane1 fl3): 0.978,
      (fuel-level plane1 fl2): 0.978}
  (zoom plane1 city2 city1 fl3 fl2 fl3):
    success: 0.939
    effects: {(at plane1 city2): 0.968, (at plane1 city1): 0.968, (fuel-level plane1 fl3): 0.971}
  (zoom plane1 city2 city1 fl3 fl2 fl4):
    success: 0.962
    effects: {(at plane1 city2): 0.953, (at plane1 city1): 0.953, (fuel-level plane1 fl3): 0.96,
      (fuel-level plane1 fl4): 0.96}
  (zoom plane1 city2 city1 fl3 fl2 fl5):
    success: 0.94
    effects: {(at plane1 city2): 0.997, (at plane1 city1): 0.997, (fuel-level plane1 fl3): 0.958,
      (fuel-level plane1 fl5): 0.958}
  (zoom plane1 city2 city1 fl3 fl2 fl6):
    success: 0.926
    effects: {(at plane1 city2): 0.982, (at plane1 city1): 0.982, (fuel-level plane1 fl3): 0.999,
      (fuel-level plane1 fl6): 0.999}
  (zoom plane1 city2 city1 fl3 fl3 fl0):
    success: 0.989
    effects: {(at plane1 city2): 0.994, (at plane1 city1): 0.994, (fuel-level plane1 fl3): 0.98,
      (fuel-level plane1 fl0): 0.98}
  (zoom plane1 city2 city1 fl3 fl3 fl1):
    success: 0.946
    effects: {(at plane1 city2): 0.952, (at plane1 city1): 0.952, (fuel-level plane1 fl3): 0.973,
      (fuel-level plane1 fl1): 0.973}
  (zoom plane1 city2 city1 fl3 fl3 fl2):
    success: 0.989
    effects: {(at plane1 city2): 0.986, (at plane1 city1): 0.986, (fuel-level plane1 fl3): 0.996,
      (fuel-level plane1 fl2): 0.996}
  (zoom plane1 city2 city1 fl3 fl3 fl3):
    success: 0.986
    effects: {(at plane1 city2): 0.975, (at plane1 city1): 0.975, (fuel-level plane1 fl3): 0.994}
  (zoom plane1 city2 city1 fl3 fl3 fl4):
    success: 0.99
    effects: {(at plane1 city2): 0.996, (at plane1 city1): 0.996, (fuel-level plane1 fl3): 0.996,
      (fuel-level plane1 fl4): 0.996}
  (zoom plane1 city2 city1 fl3 fl3 fl5):
    success: 0.925
    effects: {(at plane1 city2): 0.984, (at plane1 city1): 0.984, (fuel-level plane1 fl3): 0.997,
      (fuel-level plane1 fl5): 0.997}
  (zoom plane1 city2 city1 fl3 fl3 fl6):
    success: 0.953
    effects: {(at plane1 city2): 0.988, (at plane1 city1): 0.988, (fuel-level plane1 fl3): 0.982,
      (fuel-level plane1 fl6): 0.982}
  (zoom plane1 city2 city1 fl3 fl4 fl0):
    success: 0.977
    effects: {(at plane1 city2): 0.964, (at plane1 city1): 0.964, (fuel-level plane1 fl3): 0.955,
      (fuel-level plane1 fl0): 0.955}
  (zoom plane1 city2 city1 fl3 fl4 fl1):
    success: 0.98
    effects: {(at plane1 city2): 0.962, (at plane1 city1): 0.962, (fuel-level plane1 fl3): 0.967,
      (fuel-level plane1 fl1): 0.967}
  (zoom plane1 city2 city1 fl3 fl4 fl2):
    success: 0.962
    effects: {(at plane1 city2): 0.954, (at plane1 city1): 0.954, (fuel-level plane1 fl3): 0.975,
      (fuel-level plane1 fl2): 0.975}
  (zoom plane1 city2 city1 fl3 fl4 fl3):
    success: 0.954
    effects: {(at plane1 city2): 0.966, (at plane1 city1): 0.966, (fuel-level plane1 fl3): 0.991}
  (zoom plane1 city2 city1 fl3 fl4 fl4):
    success: 0.912
    effects: {(at plane1 city2): 0.994, (at plane1 city1): 0.994, (fuel-level plane1 fl3): 0.959,
      (fuel-level plane1 fl4): 0.959}
  (zoom plane1 city2 city1 fl3 fl4 fl5):
    success: 0.948
    effects: {(at plane1 city2): 0.982, (at plane1 city1): 0.982, (fuel-level plane1 fl3): 0.952,
      (fuel-level plane1 fl5): 0.952}
  (zoom plane1 city2 city1 fl3 fl4 fl6):
    success: 0.928
    effects: {(at plane1 city2): 0.961, (at plane1 city1): 0.961, (fuel-level plane1 fl3): 0.98,
      (fuel-level plane1 fl6): 0.98}
  (zoom plane1 city2 city1 fl3 fl5 fl0):
    success: 0.935
    effects: {(at plane1 city2): 0.985, (at plane1 city1): 0.985, (fuel-level plane1 fl3): 0.986,
      (fuel-level plane1 fl0): 0.986}
  (zoom plane1 city2 city1 fl3 fl5 fl1):
    success: 0.957
    effects: {(at plane1 city2): 0.977, (at plane1 city1): 0.977}
  (zoom plane1 city2 city1 fl3 fl5 fl2):
    success: 0.945
    effects: {(at plane1 city2): 0.987, (at plane1 city1): 0.987, (fuel-level plane1 fl3): 0.955,
      (fuel-level plane1 fl2): 0.955}
  (zoom plane1 city2 city1 fl3 fl5 fl3):
    success: 0.97
    effects: {(at plane1 city2): 0.974, (at plane1 city1): 0.974, (fuel-level plane1 fl3): 0.998}
  (zoom plane1 city2 city1 fl3 fl5 fl4):
    success: 0.935
    effects: {(at plane1 city2): 0.995, (at plane1 city1): 0.995, (fuel-level plane1 fl3): 0.98,
      (fuel-level plane1 fl4): 0.98}
  (zoom plane1 city2 city1 fl3 fl5 fl5):
    success: 0.959
    effects: {(at plane1 city2): 0.955, (at plane1 city1): 0.955}
  (zoom plane1 city2 city1 fl3 fl5 fl6):
    success: 0.906
    effects: {(at plane1 city2): 0.965, (at plane1 city1): 0.965, (fuel-level plane1 fl3): 0.976,
      (fuel-level plane1 fl6): 0.976}
  (zoom plane1 city2 city1 fl3 fl6 fl0):
    success: 0.933
    effects: {(at plane1 city2): 0.951, (at plane1 city1): 0.951, (fuel-level plane1 fl3): 0.991,
      (fuel-level plane1 fl0): 0.991}
  (zoom plane1 city2 city1 fl3 fl6 fl1):
    success: 0.93
    effects: {(at plane1 city2): 0.964, (at plane1 city1): 0.964, (fuel-level plane1 fl3): 0.977,
      (fuel-level plane1 fl1): 0.977}
  (zoom plane1 city2 city1 fl3 fl6 fl2):
    success: 0.914
    effects: {(at plane1 city2): 0.998, (at plane1 city1): 0.998, (fuel-level plane1 fl3): 0.991,
      (fuel-level plane1 fl2): 0.991}
  (zoom plane1 city2 city1 fl3 fl6 fl3):
    success: 0.903
    effects: {(at plane1 city2): 0.958, (at plane1 city1): 0.958, (fuel-level plane1 fl3): 0.979}
  (zoom plane1 city2 city1 fl3 fl6 fl4):
    success: 0.981
    effects: {(at plane1 city2): 0.972, (at plane1 city1): 0.972, (fuel-level plane1 fl3): 0.999,
      (fuel-level plane1 fl4): 0.999}
  (zoom plane1 city2 city1 fl3 fl6 fl5):
    success: 0.97
    effects: {(at plane1 city2): 0.953, (at plane1 city1): 0.953, (fuel-level plane1 fl3): 0.954,
      (fuel-level plane1 fl5): 0.954}
  (zoom plane1 city2 city1 fl3 fl6 fl6):
    success: 0.939
    effects: {(at plane1 city2): 0.957, (at plane1 city1): 0.957, (fuel-level plane1 fl3): 0.974,
      (fuel-level plane1 fl6): 0.974}
  (zoom plane1 city2 city1 fl4 fl0 fl0):
    success: 0.963
    effects: {(at plane1 city2): 0.994, (at plane1 city1): 0.994, (fuel-level plane1 fl4): 0.957,
      (fuel-level plane1 fl0): 0.957}
  (zoom plane1 city2 city1 fl4 fl0 fl1):
    success: 0.976
    effects: {(at plane1 city2): 0.984, (at plane1 city1): 0.984, (fuel-level plane1 fl4): 0.963,
      (fuel-level plane1 fl1): 0.963}
  (zoom plane1 city2 city1 fl4 fl0 fl2):
    success: 0.926
    effects: {(at plane1 city2): 0.951, (at plane1 city1): 0.951, (fuel-level plane1 fl4): 0.969,
      (fuel-level plane1 fl2): 0.969}
  (zoom plane1 city2 city1 fl4 fl0 fl3):
    success: 0.912
    effects: {(at plane1 city2): 0.958, (at plane1 city1): 0.958, (fuel-level plane1 fl4): 0.997,
      (fuel-level plane1 fl3): 0.997}
  (zoom plane1 city2 city1 fl4 fl0 fl4):
    success: 0.966
    effects: {(at plane1 city2): 0.991, (at plane1 city1): 0.991, (fuel-level plane1 fl4): 0.999}
  (zoom plane1 city2 city1 fl4 fl0 fl5):
    success: 0.913
    effects: {(at plane1 city2): 0.955, (at plane1 city1): 0.955, (fuel-level plane1 fl4): 0.993,
      (fuel-level plane1 fl5): 0.993}
  (zoom plane1 city2 city1 fl4 fl0 fl6):
    success: 0.911
    effects: {(at plane1 city2): 0.993, (at plane1 city1): 0.993, (fuel-level plane1 fl4): 0.977,
      (fuel-level plane1 fl6): 0.977}
  (zoom plane1 city2 city1 fl4 fl1 fl0):
    success: 0.98
    effects: {(at plane1 city2): 0.967, (at plane1 city1): 0.967, (fuel-level plane1 fl4): 0.988,
      (fuel-level plane1 fl0): 0.988}
  (zoom plane1 city2 city1 fl4 fl1 fl1):
    success: 0.984
    effects: {(at plane1 city2): 0.991, (at plane1 city1): 0.991, (fuel-level plane1 fl4): 0.96,
      (fuel-level plane1 fl1): 0.96}
  (zoom plane1 city2 city1 fl4 fl1 fl2):
    success: 0.978
    effects: {(at plane1 city2): 0.977, (at plane1 city1): 0.977, (fuel-level plane1 fl4): 0.997,
      (fuel-level plane1 fl2): 0.997}
  (zoom plane1 city2 city1 fl4 fl1 fl3):
    success: 0.944
    effects: {(at plane1 city2): 0.972, (at plane1 city1): 0.972, (fuel-level plane1 fl4): 0.988,
      (fuel-level plane1 fl3): 0.988}
  (zoom plane1 city2 city1 fl4 fl1 fl4):
    success: 0.947
    effects: {(at plane1 city2): 0.976, (at plane1 city1): 0.976, (fuel-level plane1 fl4): 0.994}
  (zoom plane1 city2 city1 fl4 fl1 fl5):
    success: 0.937
    effects: {(at plane1 city2): 0.969, (at plane1 city1): 0.969, (fuel-level plane1 fl4): 0.962,
      (fuel-level plane1 fl5): 0.962}
  (zoom plane1 city2 city1 fl4 fl1 fl6):
    success: 0.949
    effects: {(at plane1 city2): 0.991, (at plane1 city1): 0.991, (fuel-level plane1 fl4): 0.971,
      (fuel-level plane1 fl6): 0.971}
  (zoom plane1 city2 city1 fl4 fl2 fl0):
    success: 0.952
    effects: {(at plane1 city2): 0.983, (at plane1 city1): 0.983, (fuel-level plane1 fl4): 0.975,
      (fuel-level plane1 fl0): 0.975}
  (zoom plane1 city2 city1 fl4 fl2 fl1):
    success: 0.931
    effects: {(at plane1 city2): 0.968, (at plane1 city1): 0.968, (fuel-level plane1 fl4): 0.957,
      (fuel-level plane1 fl1): 0.957}
  (zoom plane1 city2 city1 fl4 fl2 fl2):
    success: 0.935
    effects: {(at plane1 city2): 0.992, (at plane1 city1): 0.992, (fuel-level plane1 fl4): 0.962,
      (fuel-level plane1 fl2): 0.962}
  (zoom plane1 city2 city1 fl4 fl2 fl3):
    success: 0.902
    effects: {(at plane1 city2): 0.999, (at plane1 city1): 0.999, (fuel-level plane1 fl4): 0.978,
      (fuel-level plane1 fl3): 0.978}
  (zoom plane1 city2 city1 fl4 fl2 fl4):
    success: 0.945
    effects: {(at plane1 city2): 0.995, (at plane1 city1): 0.995, (fuel-level plane1 fl4): 0.993}
  (zoom plane1 city2 city1 fl4 fl2 fl5):
    success: 0.956
    effects: {(at plane1 city2): 0.954, (at plane1 city1): 0.954, (fuel-level plane1 fl4): 0.96,
      (fuel-level plane1 fl5): 0.96}
  (zoom plane1 city2 city1 fl4 fl2 fl6):
    success: 0.945
    effects: {(at plane1 city2): 0.96, (at plane1 city1): 0.96, (fuel-level plane1 fl4): 0.956,
      (fuel-level plane1 fl6): 0.956}
  (zoom plane1 city2 city1 fl4 fl3 fl0):
    success: 0.914
    effects: {(at plane1 city2): 0.997, (at plane1 city1): 0.997, (fuel-level plane1 fl4): 0.965,
      (fuel-level plane1 fl0): 0.965}
  (zoom plane1 city2 city1 fl4 fl3 fl1):
    success: 0.913
    effects: {(at plane1 city2): 0.994, (at plane1 city1): 0.994, (fuel-level plane1 fl4): 0.993,
      (fuel-level plane1 fl1): 0.993}
  (zoom plane1 city2 city1 fl4 fl3 fl2):
    success: 0.987
    effects: {(at plane1 city2): 0.973, (at plane1 city1): 0.973, (fuel-level plane1 fl4): 0.972,
      (fuel-level plane1 fl2): 0.972}
  (zoom plane1 city2 city1 fl4 fl3 fl3):
    success: 0.99
    effects: {(at plane1 city2): 0.983, (at plane1 city1): 0.983, (fuel-level plane1 fl4): 0.972,
      (fuel-level plane1 fl3): 0.972}
  (zoom plane1 city2 city1 fl4 fl3 fl4):
    success: 0.968
    effects: {(at plane1 city2): 0.989, (at plane1 city1): 0.989, (fuel-level plane1 fl4): 0.964}
  (zoom plane1 city2 city1 fl4 fl3 fl5):
    success: 0.901
    effects: {(fuel-level plane1 fl4): 0.961, (fuel-level plane1 fl5): 0.961}
  (zoom plane1 city2 city1 fl4 fl3 fl6):
    success: 0.978
    effects: {(at plane1 city2): 0.959, (at plane1 city1): 0.959, (fuel-level plane1 fl4): 0.984,
      (fuel-level plane1 fl6): 0.984}
  (zoom plane1 city2 city1 fl4 fl4 fl0):
    success: 0.931
    effects: {(at plane1 city2): 0.974, (at plane1 city1): 0.974, (fuel-level plane1 fl4): 0.991,
      (fuel-level plane1 fl0): 0.991}
  (zoom plane1 city2 city1 fl4 fl4 fl1):
    success: 0.984
    effects: {(at plane1 city2): 0.985, (at plane1 city1): 0.985, (fuel-level plane1 fl4): 0.976,
      (fuel-level plane1 fl1): 0.976}
  (zoom plane1 city2 city1 fl4 fl4 fl2):
    success: 0.952
    effects: {(at plane1 city2): 0.958, (at plane1 city1): 0.958, (fuel-level plane1 fl4): 0.978,
      (fuel-level plane1 fl2): 0.978}
  (zoom plane1 city2 city1 fl4 fl4 fl3):
    success: 0.94
    effects: {(at plane1 city2): 0.957, (at plane1 city1): 0.957, (fuel-level plane1 fl4): 0.953,
      (fuel-level plane1 fl3): 0.953}
  (zoom plane1 city2 city1 fl4 fl4 fl4):
    success: 0.923
    effects: {(at plane1 city2): 0.976, (at plane1 city1): 0.976, (fuel-level plane1 fl4): 0.991}
  (zoom plane1 city2 city1 fl4 fl4 fl5):
    success: 0.939
    effects: {(at plane1 city2): 0.972, (at plane1 city1): 0.972, (fuel-level plane1 fl4): 0.962,
      (fuel-level plane1 fl5): 0.962}
  (zoom plane1 city2 city1 fl4 fl4 fl6):
    success: 0.936
    effects: {(at plane1 city2): 0.982, (at plane1 city1): 0.982, (fuel-level plane1 fl4): 0.96,
      (fuel-level plane1 fl6): 0.96}
  (zoom plane1 city2 city1 fl4 fl5 fl0):
    success: 0.922
    effects: {(at plane1 city2): 0.995, (at plane1 city1): 0.995, (fuel-level plane1 fl4): 0.996,
      (fuel-level plane1 fl0): 0.996}
  (zoom plane1 city2 city1 fl4 fl5 fl1):
    success: 0.914
    effects: {(at plane1 city2): 0.983, (at plane1 city1): 0.983, (fuel-level plane1 fl4): 0.984,
      (fuel-level plane1 fl1): 0.984}
  (zoom plane1 city2 city1 fl4 fl5 fl2):
    success: 0.929
    effects: {(at plane1 city2): 0.978, (at plane1 city1): 0.978, (fuel-level plane1 fl4): 0.987,
      (fuel-level plane1 fl2): 0.987}
  (zoom plane1 city2 city1 fl4 fl5 fl3):
    success: 0.946
    effects: {(at plane1 city2): 0.982, (at plane1 city1): 0.982, (fuel-level plane1 fl4): 0.973,
      (fuel-level plane1 fl3): 0.973}
  (zoom plane1 city2 city1 fl4 fl5 fl4):
    success: 0.977
    effects: {(at plane1 city2): 0.975, (at plane1 city1): 0.975, (fuel-level plane1 fl4): 0.964}
  (zoom plane1 city2 city1 fl4 fl5 fl5):
    success: 0.938
    effects: {(at plane1 city2): 0.966, (at plane1 city1): 0.966, (fuel-level plane1 fl4): 0.985,
      (fuel-level plane1 fl5): 0.985}
  (zoom plane1 city2 city1 fl4 fl5 fl6):
    success: 0.901
    effects: {(at plane1 city2): 0.96, (at plane1 city1): 0.96, (fuel-level plane1 fl4): 0.986,
      (fuel-level plane1 fl6): 0.986}
  (zoom plane1 city2 city1 fl4 fl6 fl0):
    success: 0.987
    effects: {(at plane1 city2): 0.988, (at plane1 city1): 0.988, (fuel-level plane1 fl4): 0.976,
      (fuel-level plane1 fl0): 0.976}
  (zoom plane1 city2 city1 fl4 fl6 fl1):
    success: 0.923
    effects: {(at plane1 city2): 0.976, (at plane1 city1): 0.976, (fuel-level plane1 fl4): 0.974,
      (fuel-level plane1 fl1): 0.974}
  (zoom plane1 city2 city1 fl4 fl6 fl2):
    success: 0.914
    effects: {(at plane1 city2): 0.995, (at plane1 city1): 0.995, (fuel-level plane1 fl4): 0.997,
      (fuel-level plane1 fl2): 0.997}
  (zoom plane1 city2 city1 fl4 fl6 fl3):
    success: 0.958
    effects: {(at plane1 city2): 0.966, (at plane1 city1): 0.966, (fuel-level plane1 fl4): 0.983,
      (fuel-level plane1 fl3): 0.983}
  (zoom plane1 city2 city1 fl4 fl6 fl4):
    success: 0.969
    effects: {(at plane1 city2): 0.964, (at plane1 city1): 0.964, (fuel-level plane1 fl4): 0.999}
  (zoom plane1 city2 city1 fl4 fl6 fl5):
    success: 0.916
    effects: {(at plane1 city2): 0.965, (at plane1 city1): 0.965, (fuel-level plane1 fl4): 0.978,
      (fuel-level plane1 fl5): 0.978}
  (zoom plane1 city2 city1 fl4 fl6 fl6):
    success: 0.985
    effects: {(at plane1 city2): 0.957, (at plane1 city1): 0.957, (fuel-level plane1 fl4): 0.992,
      (fuel-level plane1 fl6): 0.992}
  (zoom plane1 city2 city1 fl5 fl0 fl0):
    success: 0.911
    effects: {(at plane1 city2): 0.961, (at plane1 city1): 0.961, (fuel-level plane1 fl5): 0.958,
      (fuel-level plane1 fl0): 0.958}
  (zoom plane1 city2 city1 fl5 fl0 fl1):
    success: 0.957
    effects: {(at plane1 city2): 0.962, (at plane1 city1): 0.962, (fuel-level plane1 fl5): 0.95,
      (fuel-level plane1 fl1): 0.95}
  (zoom plane1 city2 city1 fl5 fl0 fl2):
    success: 0.98
    effects: {(at plane1 city2): 0.968, (at plane1 city1): 0.968, (fuel-level plane1 fl5): 0.961,
      (fuel-level plane1 fl2): 0.961}
  (zoom plane1 city2 city1 fl5 fl0 fl3):
    success: 0.925
    effects: {(at plane1 city2): 0.995, (at plane1 city1): 0.995, (fuel-level plane1 fl5): 0.961,
      (fuel-level plane1 fl3): 0.961}
  (zoom plane1 city2 city1 fl5 fl0 fl4):
    success: 0.96
    effects: {(at plane1 city2): 0.976, (at plane1 city1): 0.976, (fuel-level plane1 fl5): 0.982,
      (fuel-level plane1 fl4): 0.982}
  (zoom plane1 city2 city1 fl5 fl0 fl5):
    success: 0.954
    effects: {(at plane1 city2): 0.99, (at plane1 city1): 0.99, (fuel-level plane1 fl5): 0.969}
  (zoom plane1 city2 city1 fl5 fl0 fl6):
    success: 0.907
    effects: {(at plane1 city2): 0.977, (at plane1 city1): 0.977, (fuel-level plane1 fl5): 0.959,
      (fuel-level plane1 fl6): 0.959}
  (zoom plane1 city2 city1 fl5 fl1 fl0):
    success: 0.901
    effects: {(at plane1 city2): 0.974, (at plane1 city1): 0.974, (fuel-level plane1 fl5): 0.977,
      (fuel-level plane1 fl0): 0.977}
  (zoom plane1 city2 city1 fl5 fl1 fl1):
    success: 0.961
    effects: {(at plane1 city2): 0.979, (at plane1 city1): 0.979, (fuel-level plane1 fl5): 0.995,
      (fuel-level plane1 fl1): 0.995}
  (zoom plane1 city2 city1 fl5 fl1 fl2):
    success: 0.908
    effects: {(at plane1 city2): 0.984, (at plane1 city1): 0.984, (fuel-level plane1 fl5): 0.966,
      (fuel-level plane1 fl2): 0.966}
  (zoom plane1 city2 city1 fl5 fl1 fl3):
    success: 0.984
    effects: {(at plane1 city2): 0.964, (at plane1 city1): 0.964, (fuel-level plane1 fl5): 0.997,
      (fuel-level plane1 fl3): 0.997}
  (zoom plane1 city2 city1 fl5 fl1 fl4):
    success: 0.942
    effects: {(at plane1 city2): 0.964, (at plane1 city1): 0.964, (fuel-level plane1 fl5): 0.978,
      (fuel-level plane1 fl4): 0.978}
  (zoom plane1 city2 city1 fl5 fl1 fl5):
    success: 0.939
    effects: {(at plane1 city2): 0.968, (at plane1 city1): 0.968, (fuel-level plane1 fl5): 0.98}
  (zoom plane1 city2 city1 fl5 fl1 fl6):
    success: 0.988
    effects: {(at plane1 city2): 0.969, (at plane1 city1): 0.969, (fuel-level plane1 fl5): 0.989,
      (fuel-level plane1 fl6): 0.989}
  (zoom plane1 city2 city1 fl5 fl2 fl0):
    success: 0.964
    effects: {(at plane1 city2): 0.988, (at plane1 city1): 0.988, (fuel-level plane1 fl5): 0.965,
      (fuel-level plane1 fl0): 0.965}
  (zoom plane1 city2 city1 fl5 fl2 fl1):
    success: 0.944
    effects: {(at plane1 city2): 0.994, (at plane1 city1): 0.994, (fuel-level plane1 fl5): 0.97,
      (fuel-level plane1 fl1): 0.97}
  (zoom plane1 city2 city1 fl5 fl2 fl2):
    success: 0.938
    effects: {(at plane1 city2): 0.956, (at plane1 city1): 0.956, (fuel-level plane1 fl5): 0.96,
      (fuel-level plane1 fl2): 0.96}
  (zoom plane1 city2 city1 fl5 fl2 fl3):
    success: 0.965
    effects: {(at plane1 city2): 0.953, (at plane1 city1): 0.953, (fuel-level plane1 fl5): 0.956,
      (fuel-level plane1 fl3): 0.956}
  (zoom plane1 city2 city1 fl5 fl2 fl4):
    success: 0.937
    effects: {(at plane1 city2): 0.953, (at plane1 city1): 0.953, (fuel-level plane1 fl5): 0.974,
      (fuel-level plane1 fl4): 0.974}
  (zoom plane1 city2 city1 fl5 fl2 fl5):
    success: 0.905
    effects: {(at plane1 city2): 0.986, (at plane1 city1): 0.986, (fuel-level plane1 fl5): 0.971}
  (zoom plane1 city2 city1 fl5 fl2 fl6):
    success: 0.96
    effects: {(at plane1 city2): 0.962, (at plane1 city1): 0.962, (fuel-level plane1 fl5): 0.985,
      (fuel-level plane1 fl6): 0.985}
  (zoom plane1 city2 city1 fl5 fl3 fl0):
    success: 0.94
    effects: {(at plane1 city2): 0.99, (at plane1 city1): 0.99, (fuel-level plane1 fl5): 0.958,
      (fuel-level plane1 fl0): 0.958}
  (zoom plane1 city2 city1 fl5 fl3 fl1):
    success: 0.968
    effects: {(at plane1 city2): 0.972, (at plane1 city1): 0.972, (fuel-level plane1 fl5): 0.953,
      (fuel-level plane1 fl1): 0.953}
  (zoom plane1 city2 city1 fl5 fl3 fl2):
    success: 0.919
    effects: {(at plane1 city2): 0.975, (at plane1 city1): 0.975, (fuel-level plane1 fl5): 0.999,
      (fuel-level plane1 fl2): 0.999}
  (zoom plane1 city2 city1 fl5 fl3 fl3):
    success: 0.951
    effects: {(at plane1 city2): 0.973, (at plane1 city1): 0.973, (fuel-level plane1 fl5): 0.989,
      (fuel-level plane1 fl3): 0.989}
  (zoom plane1 city2 city1 fl5 fl3 fl4):
    success: 0.917
    effects: {(at plane1 city2): 0.991, (at plane1 city1): 0.991, (fuel-level plane1 fl5): 0.997,
      (fuel-level plane1 fl4): 0.997}
  (zoom plane1 city2 city1 fl5 fl3 fl5):
    success: 0.979
    effects: {(at plane1 city2): 0.987, (at plane1 city1): 0.987, (fuel-level plane1 fl5): 0.994}
  (zoom plane1 city2 city1 fl5 fl3 fl6):
    success: 0.973
    effects: {(at plane1 city2): 0.977, (at plane1 city1): 0.977, (fuel-level plane1 fl5): 0.974,
      (fuel-level plane1 fl6): 0.974}
  (zoom plane1 city2 city1 fl5 fl4 fl0):
    success: 0.979
    effects: {(at plane1 city2): 0.993, (at plane1 city1): 0.993, (fuel-level plane1 fl5): 0.958,
      (fuel-level plane1 fl0): 0.958}
  (zoom plane1 city2 city1 fl5 fl4 fl1):
    success: 0.959
    effects: {(at plane1 city2): 0.992, (at plane1 city1): 0.992, (fuel-level plane1 fl5): 0.977,
      (fuel-level plane1 fl1): 0.977}
  (zoom plane1 city2 city1 fl5 fl4 fl2):
    success: 0.927
    effects: {(at plane1 city2): 0.975, (at plane1 city1): 0.975, (fuel-level plane1 fl5): 0.962,
      (fuel-level plane1 fl2): 0.962}
  (zoom plane1 city2 city1 fl5 fl4 fl3):
    success: 0.985
    effects: {(at plane1 city2): 0.951, (at plane1 city1): 0.951, (fuel-level plane1 fl5): 0.98,
      (fuel-level plane1 fl3): 0.98}
  (zoom plane1 city2 city1 fl5 fl4 fl4):
    success: 0.945
    effects: {(at plane1 city2): 0.998, (at plane1 city1): 0.998, (fuel-level plane1 fl5): 0.959,
      (fuel-level plane1 fl4): 0.959}
  (zoom plane1 city2 city1 fl5 fl4 fl5):
    success: 0.98
    effects: {(at plane1 city2): 0.99, (at plane1 city1): 0.99, (fuel-level plane1 fl5): 0.988}
  (zoom plane1 city2 city1 fl5 fl4 fl6):
    success: 0.916
    effects: {(at plane1 city2): 0.997, (at plane1 city1): 0.997, (fuel-level plane1 fl5): 0.979,
      (fuel-level plane1 fl6): 0.979}
  (zoom plane1 city2 city1 fl5 fl5 fl0):
    success: 0.901
    effects: {(at plane1 city2): 0.979, (at plane1 city1): 0.979, (fuel-level plane1 fl5): 0.976,
      (fuel-level plane1 fl0): 0.976}
  (zoom plane1 city2 city1 fl5 fl5 fl1):
    success: 0.948
    effects: {(at plane1 city2): 0.999, (at plane1 city1): 0.999, (fuel-level plane1 fl5): 0.961,
      (fuel-level plane1 fl1): 0.961}
  (zoom plane1 city2 city1 fl5 fl5 fl2):
    success: 0.919
    effects: {(at plane1 city2): 0.999, (at plane1 city1): 0.999, (fuel-level plane1 fl5): 0.965,
      (fuel-level plane1 fl2): 0.965}
  (zoom plane1 city2 city1 fl5 fl5 fl3):
    success: 0.925
    effects: {(at plane1 city2): 0.98, (at plane1 city1): 0.98}
  (zoom plane1 city2 city1 fl5 fl5 fl4):
    success: 0.941
    effects: {(at plane1 city2): 0.958, (at plane1 city1): 0.958, (fuel-level plane1 fl5): 0.959,
      (fuel-level plane1 fl4): 0.959}
  (zoom plane1 city2 city1 fl5 fl5 fl5):
    success: 0.941
    effects: {(fuel-level plane1 fl5): 0.978}
  (zoom plane1 city2 city1 fl5 fl5 fl6):
    success: 0.942
    effects: {(at plane1 city2): 0.953, (at plane1 city1): 0.953, (fuel-level plane1 fl5): 0.993,
      (fuel-level plane1 fl6): 0.993}
  (zoom plane1 city2 city1 fl5 fl6 fl0):
    success: 0.939
    effects: {(at plane1 city2): 0.955, (at plane1 city1): 0.955, (fuel-level plane1 fl5): 0.987,
      (fuel-level plane1 fl0): 0.987}
  (zoom plane1 city2 city1 fl5 fl6 fl1):
    success: 0.915
    effects: {(at plane1 city2): 0.976, (at plane1 city1): 0.976, (fuel-level plane1 fl5): 0.976,
      (fuel-level plane1 fl1): 0.976}
  (zoom plane1 city2 city1 fl5 fl6 fl2):
    success: 0.987
    effects: {(at plane1 city2): 0.964, (at plane1 city1): 0.964, (fuel-level plane1 fl5): 0.989,
      (fuel-level plane1 fl2): 0.989}
  (zoom plane1 city2 city1 fl5 fl6 fl3):
    success: 0.91
    effects: {(at plane1 city2): 0.988, (at plane1 city1): 0.988, (fuel-level plane1 fl5): 0.984,
      (fuel-level plane1 fl3): 0.984}
  (zoom plane1 city2 city1 fl5 fl6 fl4):
    success: 0.956
    effects: {(at plane1 city2): 0.965, (at plane1 city1): 0.965, (fuel-level plane1 fl5): 0.996,
      (fuel-level plane1 fl4): 0.996}
  (zoom plane1 city2 city1 fl5 fl6 fl5):
    success: 0.929
    effects: {(at plane1 city2): 0.995, (at plane1 city1): 0.995, (fuel-level plane1 fl5): 0.983}
  (zoom plane1 city2 city1 fl5 fl6 fl6):
    success: 0.963
    effects: {(at plane1 city2): 0.979, (at plane1 city1): 0.979, (fuel-level plane1 fl5): 0.991,
      (fuel-level plane1 fl6): 0.991}
  (zoom plane1 city2 city1 fl6 fl0 fl0):
    success: 0.987
    effects: {(at plane1 city2): 0.995, (at plane1 city1): 0.995, (fuel-level plane1 fl6): 0.974,
      (fuel-level plane1 fl0): 0.974}
  (zoom plane1 city2 city1 fl6 fl0 fl1):
    success: 0.964
    effects: {(at plane1 city2): 0.981, (at plane1 city1): 0.981}
  (zoom plane1 city2 city1 fl6 fl0 fl2):
    success: 0.926
    effects: {(at plane1 city2): 0.995, (at plane1 city1): 0.995, (fuel-level plane1 fl6): 0.953,
      (fuel-level plane1 fl2): 0.953}
  (zoom plane1 city2 city1 fl6 fl0 fl3):
    success: 0.902
    effects: {(at plane1 city2): 0.963, (at plane1 city1): 0.963, (fuel-level plane1 fl6): 0.997,
      (fuel-level plane1 fl3): 0.997}
  (zoom plane1 city2 city1 fl6 fl0 fl4):
    success: 0.966
    effects: {(at plane1 city2): 0.991, (at plane1 city1): 0.991, (fuel-level plane1 fl6): 0.998,
      (fuel-level plane1 fl4): 0.998}
  (zoom plane1 city2 city1 fl6 fl0 fl5):
    success: 0.96
    effects: {(at plane1 city2): 0.979, (at plane1 city1): 0.979, (fuel-level plane1 fl6): 0.959,
      (fuel-level plane1 fl5): 0.959}
  (zoom plane1 city2 city1 fl6 fl0 fl6):
    success: 0.901
    effects: {(at plane1 city2): 0.967, (at plane1 city1): 0.967, (fuel-level plane1 fl6): 0.968}
  (zoom plane1 city2 city1 fl6 fl1 fl0):
    success: 0.971
    effects: {(at plane1 city2): 0.996, (at plane1 city1): 0.996, (fuel-level plane1 fl6): 0.997,
      (fuel-level plane1 fl0): 0.997}
  (zoom plane1 city2 city1 fl6 fl1 fl1):
    success: 0.985
    effects: {(at plane1 city2): 0.978, (at plane1 city1): 0.978, (fuel-level plane1 fl6): 0.957,
      (fuel-level plane1 fl1): 0.957}
  (zoom plane1 city2 city1 fl6 fl1 fl2):
    success: 0.926
    effects: {(at plane1 city2): 0.974, (at plane1 city1): 0.974, (fuel-level plane1 fl6): 0.962,
      (fuel-level plane1 fl2): 0.962}
  (zoom plane1 city2 city1 fl6 fl1 fl3):
    success: 0.979
    effects: {(at plane1 city2): 0.958, (at plane1 city1): 0.958, (fuel-level plane1 fl6): 0.995,
      (fuel-level plane1 fl3): 0.995}
  (zoom plane1 city2 city1 fl6 fl1 fl4):
    success: 0.99
    effects: {(at plane1 city2): 0.974, (at plane1 city1): 0.974, (fuel-level plane1 fl6): 0.995,
      (fuel-level plane1 fl4): 0.995}
  (zoom plane1 city2 city1 fl6 fl1 fl5):
    success: 0.957
    effects: {(at plane1 city2): 0.99, (at plane1 city1): 0.99, (fuel-level plane1 fl6): 0.984,
      (fuel-level plane1 fl5): 0.984}
  (zoom plane1 city2 city1 fl6 fl1 fl6):
    success: 0.926
    effects: {(at plane1 city2): 0.952, (at plane1 city1): 0.952, (fuel-level plane1 fl6): 0.983}
  (zoom plane1 city2 city1 fl6 fl2 fl0):
    success: 0.979
    effects: {(at plane1 city2): 0.965, (at plane1 city1): 0.965, (fuel-level plane1 fl6): 0.982,
      (fuel-level plane1 fl0): 0.982}
  (zoom plane1 city2 city1 fl6 fl2 fl1):
    success: 0.917
    effects: {(at plane1 city2): 0.955, (at plane1 city1): 0.955, (fuel-level plane1 fl6): 0.989,
      (fuel-level plane1 fl1): 0.989}
  (zoom plane1 city2 city1 fl6 fl2 fl2):
    success: 0.967
    effects: {(at plane1 city2): 0.954, (at plane1 city1): 0.954, (fuel-level plane1 fl6): 0.953,
      (fuel-level plane1 fl2): 0.953}
  (zoom plane1 city2 city1 fl6 fl2 fl3):
    success: 0.951
    effects: {(at plane1 city2): 0.983, (at plane1 city1): 0.983, (fuel-level plane1 fl6): 0.969,
      (fuel-level plane1 fl3): 0.969}
  (zoom plane1 city2 city1 fl6 fl2 fl4):
    success: 0.97
    effects: {(at plane1 city2): 0.994, (at plane1 city1): 0.994, (fuel-level plane1 fl6): 0.952,
      (fuel-level plane1 fl4): 0.952}
  (zoom plane1 city2 city1 fl6 fl2 fl5):
    success: 0.904
    effects: {(at plane1 city2): 0.959, (at plane1 city1): 0.959, (fuel-level plane1 fl6): 0.96,
      (fuel-level plane1 fl5): 0.96}
  (zoom plane1 city2 city1 fl6 fl2 fl6):
    success: 0.986
    effects: {(at plane1 city2): 0.978, (at plane1 city1): 0.978, (fuel-level plane1 fl6): 0.986}
  (zoom plane1 city2 city1 fl6 fl3 fl0):
    success: 0.964
    effects: {(at plane1 city2): 0.966, (at plane1 city1): 0.966, (fuel-level plane1 fl6): 0.974,
      (fuel-level plane1 fl0): 0.974}
  (zoom plane1 city2 city1 fl6 fl3 fl1):
    success: 0.928
    effects: {(at plane1 city2): 0.979, (at plane1 city1): 0.979, (fuel-level plane1 fl6): 0.985,
      (fuel-level plane1 fl1): 0.985}
  (zoom plane1 city2 city1 fl6 fl3 fl2):
    success: 0.935
    effects: {(at plane1 city2): 0.981, (at plane1 city1): 0.981, (fuel-level plane1 fl6): 0.99,
      (fuel-level plane1 fl2): 0.99}
  (zoom plane1 city2 city1 fl6 fl3 fl3):
    success: 0.909
    effects: {(at plane1 city2): 0.991, (at plane1 city1): 0.991, (fuel-level plane1 fl6): 0.984,
      (fuel-level plane1 fl3): 0.984}
  (zoom plane1 city2 city1 fl6 fl3 fl4):
    success: 0.965
    effects: {(at plane1 city2): 0.964, (at plane1 city1): 0.964, (fuel-level plane1 fl6): 0.998,
      (fuel-level plane1 fl4): 0.998}
  (zoom plane1 city2 city1 fl6 fl3 fl5):
    success: 0.917
    effects: {(at plane1 city2): 0.958, (at plane1 city1): 0.958, (fuel-level plane1 fl6): 0.988,
      (fuel-level plane1 fl5): 0.988}
  (zoom plane1 city2 city1 fl6 fl3 fl6):
    success: 0.944
    effects: {(at plane1 city2): 0.953, (at plane1 city1): 0.953, (fuel-level plane1 fl6): 0.974}
  (zoom plane1 city2 city1 fl6 fl4 fl0):
    success: 0.918
    effects: {(at plane1 city2): 0.988, (at plane1 city1): 0.988, (fuel-level plane1 fl6): 0.955,
      (fuel-level plane1 fl0): 0.955}
  (zoom plane1 city2 city1 fl6 fl4 fl1):
    success: 0.934
    effects: {(at plane1 city2): 0.967, (at plane1 city1): 0.967, (fuel-level plane1 fl6): 0.973,
      (fuel-level plane1 fl1): 0.973}
  (zoom plane1 city2 city1 fl6 fl4 fl2):
    success: 0.969
    effects: {(at plane1 city2): 0.985, (at plane1 city1): 0.985, (fuel-level plane1 fl6): 0.95,
      (fuel-level plane1 fl2): 0.95}
  (zoom plane1 city2 city1 fl6 fl4 fl3):
    success: 0.909
    effects: {(at plane1 city2): 0.976, (at plane1 city1): 0.976, (fuel-level plane1 fl6): 0.983,
      (fuel-level plane1 fl3): 0.983}
  (zoom plane1 city2 city1 fl6 fl4 fl4):
    success: 0.986
    effects: {(at plane1 city2): 0.964, (at plane1 city1): 0.964, (fuel-level plane1 fl6): 0.951,
      (fuel-level plane1 fl4): 0.951}
  (zoom plane1 city2 city1 fl6 fl4 fl5):
    success: 0.924
    effects: {(at plane1 city2): 0.979, (at plane1 city1): 0.979, (fuel-level plane1 fl6): 0.969,
      (fuel-level plane1 fl5): 0.969}
  (zoom plane1 city2 city1 fl6 fl4 fl6):
    success: 0.944
    effects: {(at plane1 city2): 0.968, (at plane1 city1): 0.968, (fuel-level plane1 fl6): 0.976}
  (zoom plane1 city2 city1 fl6 fl5 fl0):
    success: 0.951
    effects: {(at plane1 city2): 0.961, (at plane1 city1): 0.961, (fuel-level plane1 fl6): 0.968,
      (fuel-level plane1 fl0): 0.968}
  (zoom plane1 city2 city1 fl6 fl5 fl1):
    success: 0.943
    effects: {(at plane1 city2): 0.961, (at plane1 city1): 0.961, (fuel-level plane1 fl6): 0.97,
      (fuel-level plane1 fl1): 0.97}
  (zoom plane1 city2 city1 fl6 fl5 fl2):
    success: 0.969
    effects: {(at plane1 city2): 0.997, (at plane1 city1): 0.997, (fuel-level plane1 fl6): 0.987,
      (fuel-level plane1 fl2): 0.987}
  (zoom plane1 city2 city1 fl6 fl5 fl3):
    success: 0.954
    effects: {(at plane1 city2): 0.991, (at plane1 city1): 0.991, (fuel-level plane1 fl6): 0.959,
      (fuel-level plane1 fl3): 0.959}
  (zoom plane1 city2 city1 fl6 fl5 fl4):
    success: 0.923
    effects: {(at plane1 city2): 0.987, (at plane1 city1): 0.987, (fuel-level plane1 fl6): 0.959,
      (fuel-level plane1 fl4): 0.959}
  (zoom plane1 city2 city1 fl6 fl5 fl5):
    success: 0.961
    effects: {(at plane1 city2): 0.98, (at plane1 city1): 0.98, (fuel-level plane1 fl6): 0.969,
      (fuel-level plane1 fl5): 0.969}
  (zoom plane1 city2 city1 fl6 fl5 fl6):
    success: 0.914
    effects: {(at plane1 city2): 0.955, (at plane1 city1): 0.955, (fuel-level plane1 fl6): 0.953}
  (zoom plane1 city2 city1 fl6 fl6 fl0):
    success: 0.975
    effects: {(at plane1 city2): 0.957, (at plane1 city1): 0.957, (fuel-level plane1 fl6): 0.96,
      (fuel-level plane1 fl0): 0.96}
  (zoom plane1 city2 city1 fl6 fl6 fl1):
    success: 0.953
    effects: {(at plane1 city2): 0.987, (at plane1 city1): 0.987, (fuel-level plane1 fl6): 0.95,
      (fuel-level plane1 fl1): 0.95}
  (zoom plane1 city2 city1 fl6 fl6 fl2):
    success: 0.954
    effects: {(at plane1 city2): 0.952, (at plane1 city1): 0.952, (fuel-level plane1 fl6): 0.998,
      (fuel-level plane1 fl2): 0.998}
  (zoom plane1 city2 city1 fl6 fl6 fl3):
    success: 0.985
    effects: {(at plane1 city2): 0.953, (at plane1 city1): 0.953, (fuel-level plane1 fl6): 0.994,
      (fuel-level plane1 fl3): 0.994}
  (zoom plane1 city2 city1 fl6 fl6 fl4):
    success: 0.923
    effects: {(at plane1 city2): 0.989, (at plane1 city1): 0.989, (fuel-level plane1 fl6): 0.957,
      (fuel-level plane1 fl4): 0.957}
  (zoom plane1 city2 city1 fl6 fl6 fl5):
    success: 0.931
    effects: {(at plane1 city2): 0.995, (at plane1 city1): 0.995, (fuel-level plane1 fl6): 0.957,
      (fuel-level plane1 fl5): 0.957}
  (zoom plane1 city2 city1 fl6 fl6 fl6):
    success: 0.935
    effects: {(at plane1 city2): 0.995, (at plane1 city1): 0.995, (fuel-level plane1 fl6): 0.971}
  (zoom plane1 city2 city2 fl0 fl0 fl0):
    success: 0.965
    effects: {(at plane1 city2): 0.991, (fuel-level plane1 fl0): 0.991}
  (zoom plane1 city2 city2 fl0 fl0 fl1):
    success: 0.902
    effects: {(at plane1 city2): 0.976, (fuel-level plane1 fl0): 0.979, (fuel-level plane1 fl1): 0.979}
  (zoom plane1 city2 city2 fl0 fl0 fl2):
    success: 0.92
    effects: {(at plane1 city2): 0.97, (fuel-level plane1 fl0): 0.963, (fuel-level plane1 fl2): 0.963}
  (zoom plane1 city2 city2 fl0 fl0 fl3):
    success: 0.923
    effects: {(at plane1 city2): 0.968, (fuel-level plane1 fl0): 0.964, (fuel-level plane1 fl3): 0.964}
  (zoom plane1 city2 city2 fl0 fl0 fl4):
    success: 0.914
    effects: {(at plane1 city2): 0.982, (fuel-level plane1 fl0): 0.975, (fuel-level plane1 fl4): 0.975}
  (zoom plane1 city2 city2 fl0 fl0 fl5):
    success: 0.93
    effects: {(at plane1 city2): 0.954, (fuel-level plane1 fl0): 0.968, (fuel-level plane1 fl5): 0.968}
  (zoom plane1 city2 city2 fl0 fl0 fl6):
    success: 0.928
    effects: {(at plane1 city2): 0.962, (fuel-level plane1 fl0): 0.951, (fuel-level plane1 fl6): 0.951}
  (zoom plane1 city2 city2 fl0 fl1 fl0):
    success: 0.908
    effects: {(at plane1 city2): 0.964, (fuel-level plane1 fl0): 0.971}
  (zoom plane1 city2 city2 fl0 fl1 fl1):
    success: 0.958
    effects: {(at plane1 city2): 0.966, (fuel-level plane1 fl0): 0.967, (fuel-level plane1 fl1): 0.967}
  (zoom plane1 city2 city2 fl0 fl1 fl2):
    success: 0.969
    effects: {(at plane1 city2): 0.99, (fuel-level plane1 fl0): 0.956, (fuel-level plane1 fl2): 0.956}
  (zoom plane1 city2 city2 fl0 fl1 fl3):
    success: 0.947
    effects: {(at plane1 city2): 0.971, (fuel-level plane1 fl0): 0.994, (fuel-level plane1 fl3): 0.994}
  (zoom plane1 city2 city2 fl0 fl1 fl4):
    success: 0.985
    effects: {(at plane1 city2): 0.983, (fuel-level plane1 fl0): 0.989, (fuel-level plane1 fl4): 0.989}
  (zoom plane1 city2 city2 fl0 fl1 fl5):
    success: 0.954
    effects: {(at plane1 city2): 0.997, (fuel-level plane1 fl0): 0.959, (fuel-level plane1 fl5): 0.959}
  (zoom plane1 city2 city2 fl0 fl1 fl6):
    success: 0.919
    effects: {(at plane1 city2): 0.974, (fuel-level plane1 fl0): 0.959, (fuel-level plane1 fl6): 0.959}
  (zoom plane1 city2 city2 fl0 fl2 fl0):
    success: 0.985
    effects: {(at plane1 city2): 0.976, (fuel-level plane1 fl0): 0.996}
  (zoom plane1 city2 city2 fl0 fl2 fl1):
    success: 0.917
    effects: {(at plane1 city2): 0.982}
  (zoom plane1 city2 city2 fl0 fl2 fl2):
    success: 0.98
    effects: {(at plane1 city2): 0.964, (fuel-level plane1 fl0): 0.972, (fuel-level plane1 fl2): 0.972}
  (zoom plane1 city2 city2 fl0 fl2 fl3):
    success: 0.985
    effects: {(at plane1 city2): 0.96, (fuel-level plane1 fl0): 0.995, (fuel-level plane1 fl3): 0.995}
  (zoom plane1 city2 city2 fl0 fl2 fl4):
    success: 0.936
    effects: {(at plane1 city2): 0.965}
  (zoom plane1 city2 city2 fl0 fl2 fl5):
    success: 0.949
    effects: {(at plane1 city2): 0.997, (fuel-level plane1 fl0): 0.998, (fuel-level plane1 fl5): 0.998}
  (zoom plane1 city2 city2 fl0 fl2 fl6):
    success: 0.988
    effects: {(at plane1 city2): 0.985, (fuel-level plane1 fl0): 0.979, (fuel-level plane1 fl6): 0.979}
  (zoom plane1 city2 city2 fl0 fl3 fl0):
    success: 0.91
    effects: {(at plane1 city2): 0.974, (fuel-level plane1 fl0): 0.96}
  (zoom plane1 city2 city2 fl0 fl3 fl1):
    success: 0.927
    effects: {(at plane1 city2): 0.983, (fuel-level plane1 fl0): 0.958, (fuel-level plane1 fl1): 0.958}
  (zoom plane1 city2 city2 fl0 fl3 fl2):
    success: 0.907
    effects: {(at plane1 city2): 0.964, (fuel-level plane1 fl0): 0.958, (fuel-level plane1 fl2): 0.958}
  (zoom plane1 city2 city2 fl0 fl3 fl3):
    success: 0.914
    effects: {(at plane1 city2): 0.98, (fuel-level plane1 fl0): 0.991, (fuel-level plane1 fl3): 0.991}
  (zoom plane1 city2 city2 fl0 fl3 fl4):
    success: 0.928
    effects: {(at plane1 city2): 0.995, (fuel-level plane1 fl0): 0.975, (fuel-level plane1 fl4): 0.975}
  (zoom plane1 city2 city2 fl0 fl3 fl5):
    success: 0.987
    effects: {(at plane1 city2): 0.997, (fuel-level plane1 fl0): 0.958, (fuel-level plane1 fl5): 0.958}
  (zoom plane1 city2 city2 fl0 fl3 fl6):
    success: 0.953
    effects: {(at plane1 city2): 0.962, (fuel-level plane1 fl0): 0.966, (fuel-level plane1 fl6): 0.966}
  (zoom plane1 city2 city2 fl0 fl4 fl0):
    success: 0.973
    effects: {(at plane1 city2): 0.998, (fuel-level plane1 fl0): 0.965}
  (zoom plane1 city2 city2 fl0 fl4 fl1):
    success: 0.929
    effects: {(at plane1 city2): 0.989, (fuel-level plane1 fl0): 0.972, (fuel-level plane1 fl1): 0.972}
  (zoom plane1 city2 city2 fl0 fl4 fl2):
    success: 0.978
    effects: {(at plane1 city2): 0.955, (fuel-level plane1 fl0): 0.959, (fuel-level plane1 fl2): 0.959}
  (zoom plane1 city2 city2 fl0 fl4 fl3):
    success: 0.962
    effects: {(at plane1 city2): 0.993, (fuel-level plane1 fl0): 0.978, (fuel-level plane1 fl3): 0.978}
  (zoom plane1 city2 city2 fl0 fl4 fl4):
    success: 0.95
    effects: {(at plane1 city2): 0.967, (fuel-level plane1 fl0): 0.982, (fuel-level plane1 fl4): 0.982}
  (zoom plane1 city2 city2 fl0 fl4 fl5):
    success: 0.951
    effects: {(at plane1 city2): 0.976, (fuel-level plane1 fl0): 0.998, (fuel-level plane1 fl5): 0.998}
  (zoom plane1 city2 city2 fl0 fl4 fl6):
    success: 0.961
    effects: {(at plane1 city2): 0.969, (fuel-level plane1 fl0): 0.965, (fuel-level plane1 fl6): 0.965}
  (zoom plane1 city2 city2 fl0 fl5 fl0):
    success: 0.901
    effects: {(at plane1 city2): 0.99, (fuel-level plane1 fl0): 0.98}
  (zoom plane1 city2 city2 fl0 fl5 fl1):
    success: 0.965
    effects: {(at plane1 city2): 0.989, (fuel-level plane1 fl0): 0.979, (fuel-level plane1 fl1): 0.979}
  (zoom plane1 city2 city2 fl0 fl5 fl2):
    success: 0.909
    effects: {(at plane1 city2): 0.958, (fuel-level plane1 fl0): 0.978, (fuel-level plane1 fl2): 0.978}
  (zoom plane1 city2 city2 fl0 fl5 fl3):
    success: 0.964
    effects: {(at plane1 city2): 0.969, (fuel-level plane1 fl0): 0.991, (fuel-level plane1 fl3): 0.991}
  (zoom plane1 city2 city2 fl0 fl5 fl4):
    success: 0.975
    effects: {(at plane1 city2): 0.988, (fuel-level plane1 fl0): 0.951, (fuel-level plane1 fl4): 0.951}
  (zoom plane1 city2 city2 fl0 fl5 fl5):
    success: 0.934
    effects: {(at plane1 city2): 0.963, (fuel-level plane1 fl0): 0.965, (fuel-level plane1 fl5): 0.965}
  (zoom plane1 city2 city2 fl0 fl5 fl6):
    success: 0.933
    effects: {(at plane1 city2): 0.984, (fuel-level plane1 fl0): 0.957, (fuel-level plane1 fl6): 0.957}
  (zoom plane1 city2 city2 fl0 fl6 fl0):
    success: 0.936
    effects: {(at plane1 city2): 0.985, (fuel-level plane1 fl0): 0.964}
  (zoom plane1 city2 city2 fl0 fl6 fl1):
    success: 0.917
    effects: {(at plane1 city2): 0.954, (fuel-level plane1 fl0): 0.985, (fuel-level plane1 fl1): 0.985}
  (zoom plane1 city2 city2 fl0 fl6 fl2):
    success: 0.921
    effects: {(at plane1 city2): 0.99, (fuel-level plane1 fl0): 0.972, (fuel-level plane1 fl2): 0.972}
  (zoom plane1 city2 city2 fl0 fl6 fl3):
    success: 0.989
    effects: {(at plane1 city2): 0.999, (fuel-level plane1 fl0): 0.974, (fuel-level plane1 fl3): 0.974}
  (zoom plane1 city2 city2 fl0 fl6 fl4):
    success: 0.981
    effects: {(at plane1 city2): 0.963, (fuel-level plane1 fl0): 0.994, (fuel-level plane1 fl4): 0.994}
  (zoom plane1 city2 city2 fl0 fl6 fl5):
    success: 0.979
    effects: {(at plane1 city2): 0.96, (fuel-level plane1 fl0): 0.998, (fuel-level plane1 fl5): 0.998}
  (zoom plane1 city2 city2 fl0 fl6 fl6):
    success: 0.911
    effects: {(at plane1 city2): 0.974, (fuel-level plane1 fl0): 0.981, (fuel-level plane1 fl6): 0.981}
  (zoom plane1 city2 city2 fl1 fl0 fl0):
    success: 0.969
    effects: {(at plane1 city2): 0.952, (fuel-level plane1 fl1): 0.972, (fuel-level plane1 fl0): 0.972}
  (zoom plane1 city2 city2 fl1 fl0 fl1):
    success: 0.947
    effects: {(at plane1 city2): 0.952, (fuel-level plane1 fl1): 0.995}
  (zoom plane1 city2 city2 fl1 fl0 fl2):
    success: 0.912
    effects: {(at plane1 city2): 0.976, (fuel-level plane1 fl1): 0.999, (fuel-level plane1 fl2): 0.999}
  (zoom plane1 city2 city2 fl1 fl0 fl3):
    success: 0.943
    effects: {(fuel-level plane1 fl1): 0.985, (fuel-level plane1 fl3): 0.985}
  (zoom plane1 city2 city2 fl1 fl0 fl4):
    success: 0.985
    effects: {(at plane1 city2): 0.99, (fuel-level plane1 fl1): 0.97, (fuel-level plane1 fl4): 0.97}
  (zoom plane1 city2 city2 fl1 fl0 fl5):
    success: 0.977
    effects: {(at plane1 city2): 0.988, (fuel-level plane1 fl1): 0.993, (fuel-level plane1 fl5): 0.993}
  (zoom plane1 city2 city2 fl1 fl0 fl6):
    success: 0.934
    effects: {(at plane1 city2): 0.993, (fuel-level plane1 fl1): 0.982, (fuel-level plane1 fl6): 0.982}
  (zoom plane1 city2 city2 fl1 fl1 fl0):
    success: 0.928
    effects: {(at plane1 city2): 0.951, (fuel-level plane1 fl1): 0.994, (fuel-level plane1 fl0): 0.994}
  (zoom plane1 city2 city2 fl1 fl1 fl1):
    success: 0.956
    effects: {(at plane1 city2): 0.973, (fuel-level plane1 fl1): 0.958}
  (zoom plane1 city2 city2 fl1 fl1 fl2):
    success: 0.957
    effects: {(at plane1 city2): 0.959, (fuel-level plane1 fl1): 0.988, (fuel-level plane1 fl2): 0.988}
  (zoom plane1 city2 city2 fl1 fl1 fl3):
    success: 0.938
    effects: {(at plane1 city2): 0.966, (fuel-level plane1 fl1): 0.99, (fuel-level plane1 fl3): 0.99}
  (zoom plane1 city2 city2 fl1 fl1 fl4):
    success: 0.918
    effects: {(at plane1 city2): 0.959, (fuel-level plane1 fl1): 0.958, (fuel-level plane1 fl4): 0.958}
  (zoom plane1 city2 city2 fl1 fl1 fl5):
    success: 0.988
    effects: {(at plane1 city2): 0.975, (fuel-level plane1 fl1): 0.967, (fuel-level plane1 fl5): 0.967}
  (zoom plane1 city2 city2 fl1 fl1 fl6):
    success: 0.935
    effects: {(at plane1 city2): 0.968, (fuel-level plane1 fl1): 0.972, (fuel-level plane1 fl6): 0.972}
  (zoom plane1 city2 city2 fl1 fl2 fl0):
    success: 0.965
    effects: {(at plane1 city2): 0.957, (fuel-level plane1 fl1): 0.965, (fuel-level plane1 fl0): 0.965}
  (zoom plane1 city2 city2 fl1 fl2 fl1):
    success: 0.909
    effects: {(at plane1 city2): 0.952, (fuel-level plane1 fl1): 0.962}
  (zoom plane1 city2 city2 fl1 fl2 fl2):
    success: 0.952
    effects: {(at plane1 city2): 0.993, (fuel-level plane1 fl1): 0.979, (fuel-level plane1 fl2): 0.979}
  (zoom plane1 city2 city2 fl1 fl2 fl3):
    success: 0.947
    effects: {(at plane1 city2): 0.994, (fuel-level plane1 fl1): 0.982, (fuel-level plane1 fl3): 0.982}
  (zoom plane1 city2 city2 fl1 fl2 fl4):
    success: 0.965
    effects: {(at plane1 city2): 0.964, (fuel-level plane1 fl1): 0.96, (fuel-level plane1 fl4): 0.96}
  (zoom plane1 city2 city2 fl1 fl2 fl5):
    success: 0.98
    effects: {(at plane1 city2): 0.956, (fuel-level plane1 fl1): 0.957, (fuel-level plane1 fl5): 0.957}
  (zoom plane1 city2 city2 fl1 fl2 fl6):
    success: 0.917
    effects: {(at plane1 city2): 0.965, (fuel-level plane1 fl1): 0.98, (fuel-level plane1 fl6): 0.98}
  (zoom plane1 city2 city2 fl1 fl3 fl0):
    success: 0.928
    effects: {(at plane1 city2): 0.985, (fuel-level plane1 fl1): 0.975, (fuel-level plane1 fl0): 0.975}
  (zoom plane1 city2 city2 fl1 fl3 fl1):
    success: 0.966
    effects: {(at plane1 city2): 0.98, (fuel-level plane1 fl1): 0.956}
  (zoom plane1 city2 city2 fl1 fl3 fl2):
    success: 0.943
    effects: {(at plane1 city2): 0.959, (fuel-level plane1 fl1): 0.993, (fuel-level plane1 fl2): 0.993}
  (zoom plane1 city2 city2 fl1 fl3 fl3):
    success: 0.967
    effects: {(at plane1 city2): 0.956, (fuel-level plane1 fl1): 0.96, (fuel-level plane1 fl3): 0.96}
  (zoom plane1 city2 city2 fl1 fl3 fl4):
    success: 0.976
    effects: {(at plane1 city2): 0.996, (fuel-level plane1 fl1): 0.96, (fuel-level plane1 fl4): 0.96}
  (zoom plane1 city2 city2 fl1 fl3 fl5):
    success: 0.933
    effects: {(at plane1 city2): 0.994, (fuel-level plane1 fl1): 0.976, (fuel-level plane1 fl5): 0.976}
  (zoom plane1 city2 city2 fl1 fl3 fl6):
    success: 0.935
    effects: {(at plane1 city2): 0.985, (fuel-level plane1 fl1): 0.982, (fuel-level plane1 fl6): 0.982}
  (zoom plane1 city2 city2 fl1 fl4 fl0):
    success: 0.945
    effects: {(at plane1 city2): 0.971, (fuel-level plane1 fl1): 0.997, (fuel-level plane1 fl0): 0.997}
  (zoom plane1 city2 city2 fl1 fl4 fl1):
    success: 0.983
    effects: {(at plane1 city2): 0.98, (fuel-level plane1 fl1): 0.97}
  (zoom plane1 city2 city2 fl1 fl4 fl2):
    success: 0.955
    effects: {(at plane1 city2): 0.985, (fuel-level plane1 fl1): 0.988, (fuel-level plane1 fl2): 0.988}
  (zoom plane1 city2 city2 fl1 fl4 fl3):
    success: 0.96
    effects: {(at plane1 city2): 0.959, (fuel-level plane1 fl1): 0.97, (fuel-level plane1 fl3): 0.97}
  (zoom plane1 city2 city2 fl1 fl4 fl4):
    success: 0.984
    effects: {(at plane1 city2): 0.992, (fuel-level plane1 fl1): 0.961, (fuel-level plane1 fl4): 0.961}
  (zoom plane1 city2 city2 fl1 fl4 fl5):
    success: 0.966
    effects: {(at plane1 city2): 0.978, (fuel-level plane1 fl1): 0.99, (fuel-level plane1 fl5): 0.99}
  (zoom plane1 city2 city2 fl1 fl4 fl6):
    success: 0.9
    effects: {(at plane1 city2): 0.954, (fuel-level plane1 fl1): 0.959, (fuel-level plane1 fl6): 0.959}
  (zoom plane1 city2 city2 fl1 fl5 fl0):
    success: 0.901
    effects: {(at plane1 city2): 0.951, (fuel-level plane1 fl1): 0.951, (fuel-level plane1 fl0): 0.951}
  (zoom plane1 city2 city2 fl1 fl5 fl1):
    success: 0.91
    effects: {(at plane1 city2): 0.953, (fuel-level plane1 fl1): 0.999}
  (zoom plane1 city2 city2 fl1 fl5 fl2):
    success: 0.962
    effects: {(at plane1 city2): 0.999, (fuel-level plane1 fl1): 0.997, (fuel-level plane1 fl2): 0.997}
  (zoom plane1 city2 city2 fl1 fl5 fl3):
    success: 0.934
    effects: {(at plane1 city2): 0.957, (fuel-level plane1 fl1): 0.968, (fuel-level plane1 fl3): 0.968}
  (zoom plane1 city2 city2 fl1 fl5 fl4):
    success: 0.986
    effects: {(at plane1 city2): 0.961, (fuel-level plane1 fl1): 0.973, (fuel-level plane1 fl4): 0.973}
  (zoom plane1 city2 city2 fl1 fl5 fl5):
    success: 0.935
    effects: {(at plane1 city2): 0.973, (fuel-level plane1 fl1): 0.965, (fuel-level plane1 fl5): 0.965}
  (zoom plane1 city2 city2 fl1 fl5 fl6):
    success: 0.915
    effects: {(at plane1 city2): 0.987, (fuel-level plane1 fl1): 0.984, (fuel-level plane1 fl6): 0.984}
  (zoom plane1 city2 city2 fl1 fl6 fl0):
    success: 0.901
    effects: {(fuel-level plane1 fl1): 0.957, (fuel-level plane1 fl0): 0.957}
  (zoom plane1 city2 city2 fl1 fl6 fl1):
    success: 0.946
    effects: {(at plane1 city2): 0.966, (fuel-level plane1 fl1): 0.956}
  (zoom plane1 city2 city2 fl1 fl6 fl2):
    success: 0.954
    effects: {(at plane1 city2): 0.965, (fuel-level plane1 fl1): 0.984, (fuel-level plane1 fl2): 0.984}
  (zoom plane1 city2 city2 fl1 fl6 fl3):
    success: 0.982
    effects: {(at plane1 city2): 0.964, (fuel-level plane1 fl1): 0.976, (fuel-level plane1 fl3): 0.976}
  (zoom plane1 city2 city2 fl1 fl6 fl4):
    success: 0.965
    effects: {(at plane1 city2): 0.978, (fuel-level plane1 fl1): 0.955, (fuel-level plane1 fl4): 0.955}
  (zoom plane1 city2 city2 fl1 fl6 fl5):
    success: 0.911
    effects: {(at plane1 city2): 0.986, (fuel-level plane1 fl1): 0.984, (fuel-level plane1 fl5): 0.984}
  (zoom plane1 city2 city2 fl1 fl6 fl6):
    success: 0.935
    effects: {(at plane1 city2): 0.968, (fuel-level plane1 fl1): 0.985, (fuel-level plane1 fl6): 0.985}
  (zoom plane1 city2 city2 fl2 fl0 fl0):
    success: 0.922
    effects: {(at plane1 city2): 0.96, (fuel-level plane1 fl2): 0.973, (fuel-level plane1 fl0): 0.973}
  (zoom plane1 city2 city2 fl2 fl0 fl1):
    success: 0.976
    effects: {(at plane1 city2): 0.983, (fuel-level plane1 fl2): 0.963, (fuel-level plane1 fl1): 0.963}
  (zoom plane1 city2 city2 fl2 fl0 fl2):
    success: 0.945
    effects: {(at plane1 city2): 0.981, (fuel-level plane1 fl2): 0.952}
  (zoom plane1 city2 city2 fl2 fl0 fl3):
    success: 0.91
    effects: {(at plane1 city2): 0.999, (fuel-level plane1 fl2): 0.977, (fuel-level plane1 fl3): 0.977}
  (zoom plane1 city2 city2 fl2 fl0 fl4):
    success: 0.977
    effects: {(at plane1 city2): 0.961, (fuel-level plane1 fl2): 0.989, (fuel-level plane1 fl4): 0.989}
  (zoom plane1 city2 city2 fl2 fl0 fl5):
    success: 0.928
    effects: {(at plane1 city2): 0.976, (fuel-level plane1 fl2): 0.978, (fuel-level plane1 fl5): 0.978}
  (zoom plane1 city2 city2 fl2 fl0 fl6):
    success: 0.984
    effects: {(at plane1 city2): 0.986, (fuel-level plane1 fl2): 0.97, (fuel-level plane1 fl6): 0.97}
  (zoom plane1 city2 city2 fl2 fl1 fl0):
    success: 0.953
    effects: {(at plane1 city2): 0.984, (fuel-level plane1 fl2): 0.989, (fuel-level plane1 fl0): 0.989}
  (zoom plane1 city2 city2 fl2 fl1 fl1):
    success: 0.957
    effects: {(at plane1 city2): 0.982, (fuel-level plane1 fl2): 0.964, (fuel-level plane1 fl1): 0.964}
  (zoom plane1 city2 city2 fl2 fl1 fl2):
    success: 0.934
    effects: {(at plane1 city2): 0.986, (fuel-level plane1 fl2): 0.965}
  (zoom plane1 city2 city2 fl2 fl1 fl3):
    success: 0.933
    effects: {(at plane1 city2): 0.998, (fuel-level plane1 fl2): 0.97, (fuel-level plane1 fl3): 0.97}
  (zoom plane1 city2 city2 fl2 fl1 fl4):
    success: 0.903
    effects: {(at plane1 city2): 0.992, (fuel-level plane1 fl2): 0.988, (fuel-level plane1 fl4): 0.988}
  (zoom plane1 city2 city2 fl2 fl1 fl5):
    success: 0.943
    effects: {(at plane1 city2): 0.957, (fuel-level plane1 fl2): 0.976, (fuel-level plane1 fl5): 0.976}
  (zoom plane1 city2 city2 fl2 fl1 fl6):
    success: 0.951
    effects: {(at plane1 city2): 0.96, (fuel-level plane1 fl2): 0.959, (fuel-level plane1 fl6): 0.959}
  (zoom plane1 city2 city2 fl2 fl2 fl0):
    success: 0.932
    effects: {(at plane1 city2): 0.954, (fuel-level plane1 fl2): 0.998, (fuel-level plane1 fl0): 0.998}
  (zoom plane1 city2 city2 fl2 fl2 fl1):
    success: 0.976
    effects: {(at plane1 city2): 0.951, (fuel-level plane1 fl2): 0.964, (fuel-level plane1 fl1): 0.964}
  (zoom plane1 city2 city2 fl2 fl2 fl2):
    success: 0.906
    effects: {(at plane1 city2): 0.962, (fuel-level plane1 fl2): 0.953}
  (zoom plane1 city2 city2 fl2 fl2 fl3):
    success: 0.941
    effects: {(at plane1 city2): 0.964, (fuel-level plane1 fl2): 0.951, (fuel-level plane1 fl3): 0.951}
  (zoom plane1 city2 city2 fl2 fl2 fl4):
    success: 0.901
    effects: {(at plane1 city2): 0.956, (fuel-level plane1 fl2): 0.972, (fuel-level plane1 fl4): 0.972}
  (zoom plane1 city2 city2 fl2 fl2 fl5):
    success: 0.937
    effects: {(at plane1 city2): 0.985, (fuel-level plane1 fl2): 0.978, (fuel-level plane1 fl5): 0.978}
  (zoom plane1 city2 city2 fl2 fl2 fl6):
    success: 0.962
    effects: {(at plane1 city2): 0.968, (fuel-level plane1 fl2): 0.961, (fuel-level plane1 fl6): 0.961}
  (zoom plane1 city2 city2 fl2 fl3 fl0):
    success: 0.977
    effects: {(at plane1 city2): 0.992, (fuel-level plane1 fl2): 0.977, (fuel-level plane1 fl0): 0.977}
  (zoom plane1 city2 city2 fl2 fl3 fl1):
    success: 0.958
    effects: {(at plane1 city2): 0.99, (fuel-level plane1 fl2): 0.974, (fuel-level plane1 fl1): 0.974}
  (zoom plane1 city2 city2 fl2 fl3 fl2):
    success: 0.979
    effects: {(at plane1 city2): 0.957, (fuel-level plane1 fl2): 0.989}
  (zoom plane1 city2 city2 fl2 fl3 fl3):
    success: 0.981
    effects: {(at plane1 city2): 0.958, (fuel-level plane1 fl2): 0.957, (fuel-level plane1 fl3): 0.957}
  (zoom plane1 city2 city2 fl2 fl3 fl4):
    success: 0.919
    effects: {(at plane1 city2): 0.987, (fuel-level plane1 fl2): 0.964, (fuel-level plane1 fl4): 0.964}
  (zoom plane1 city2 city2 fl2 fl3 fl5):
    success: 0.901
    effects: {(at plane1 city2): 0.969, (fuel-level plane1 fl2): 0.975, (fuel-level plane1 fl5): 0.975}
  (zoom plane1 city2 city2 fl2 fl3 fl6):
    success: 0.959
    effects: {(at plane1 city2): 0.978, (fuel-level plane1 fl2): 0.95, (fuel-level plane1 fl6): 0.95}
  (zoom plane1 city2 city2 fl2 fl4 fl0):
    success: 0.927
    effects: {(at plane1 city2): 0.976, (fuel-level plane1 fl2): 0.99, (fuel-level plane1 fl0): 0.99}
  (zoom plane1 city2 city2 fl2 fl4 fl1):
    success: 0.91
    effects: {(at plane1 city2): 0.967, (fuel-level plane1 fl2): 0.983, (fuel-level plane1 fl1): 0.983}
  (zoom plane1 city2 city2 fl2 fl4 fl2):
    success: 0.952
    effects: {(at plane1 city2): 0.992, (fuel-level plane1 fl2): 0.963}
  (zoom plane1 city2 city2 fl2 fl4 fl3):
    success: 0.907
    effects: {(at plane1 city2): 0.969, (fuel-level plane1 fl2): 0.992, (fuel-level plane1 fl3): 0.992}
  (zoom plane1 city2 city2 fl2 fl4 fl4):
    success: 0.928
    effects: {(at plane1 city2): 0.991, (fuel-level plane1 fl2): 0.956, (fuel-level plane1 fl4): 0.956}
  (zoom plane1 city2 city2 fl2 fl4 fl5):
    success: 0.902
    effects: {(at plane1 city2): 0.994, (fuel-level plane1 fl2): 0.97, (fuel-level plane1 fl5): 0.97}
  (zoom plane1 city2 city2 fl2 fl4 fl6):
    success: 0.977
    effects: {(at plane1 city2): 0.987, (fuel-level plane1 fl2): 0.971, (fuel-level plane1 fl6): 0.971}
  (zoom plane1 city2 city2 fl2 fl5 fl0):
    success: 0.933
    effects: {(at plane1 city2): 0.953, (fuel-level plane1 fl2): 0.992, (fuel-level plane1 fl0): 0.992}
  (zoom plane1 city2 city2 fl2 fl5 fl1):
    success: 0.936
    effects: {(at plane1 city2): 0.954, (fuel-level plane1 fl2): 0.955, (fuel-level plane1 fl1): 0.955}
  (zoom plane1 city2 city2 fl2 fl5 fl2):
    success: 0.936
    effects: {(at plane1 city2): 0.967, (fuel-level plane1 fl2): 0.975}
  (zoom plane1 city2 city2 fl2 fl5 fl3):
    success: 0.977
    effects: {(at plane1 city2): 0.988, (fuel-level plane1 fl2): 0.986, (fuel-level plane1 fl3): 0.986}
  (zoom plane1 city2 city2 fl2 fl5 fl4):
    success: 0.937
    effects: {(at plane1 city2): 0.999, (fuel-level plane1 fl2): 0.994, (fuel-level plane1 fl4): 0.994}
  (zoom plane1 city2 city2 fl2 fl5 fl5):
    success: 0.959
    effects: {(at plane1 city2): 0.959, (fuel-level plane1 fl2): 0.984, (fuel-level plane1 fl5): 0.984}
  (zoom plane1 city2 city2 fl2 fl5 fl6):
    success: 0.955
    effects: {(at plane1 city2): 0.954, (fuel-level plane1 fl2): 0.971, (fuel-level plane1 fl6): 0.971}
  (zoom plane1 city2 city2 fl2 fl6 fl0):
    success: 0.912
    effects: {(at plane1 city2): 0.951, (fuel-level plane1 fl2): 0.959, (fuel-level plane1 fl0): 0.959}
  (zoom plane1 city2 city2 fl2 fl6 fl1):
    success: 0.948
    effects: {(at plane1 city2): 0.976, (fuel-level plane1 fl2): 0.988, (fuel-level plane1 fl1): 0.988}
  (zoom plane1 city2 city2 fl2 fl6 fl2):
    success: 0.988
    effects: {(at plane1 city2): 0.971, (fuel-level plane1 fl2): 0.994}
  (zoom plane1 city2 city2 fl2 fl6 fl3):
    success: 0.912
    effects: {(at plane1 city2): 0.971, (fuel-level plane1 fl2): 0.962, (fuel-level plane1 fl3): 0.962}
  (zoom plane1 city2 city2 fl2 fl6 fl4):
    success: 0.946
    effects: {(at plane1 city2): 0.993, (fuel-level plane1 fl2): 0.959, (fuel-level plane1 fl4): 0.959}
  (zoom plane1 city2 city2 fl2 fl6 fl5):
    success: 0.911
    effects: {(at plane1 city2): 0.958, (fuel-level plane1 fl2): 0.973, (fuel-level plane1 fl5): 0.973}
  (zoom plane1 city2 city2 fl2 fl6 fl6):
    success: 0.93
    effects: {(at plane1 city2): 0.978, (fuel-level plane1 fl2): 0.985, (fuel-level plane1 fl6): 0.985}
  (zoom plane1 city2 city2 fl3 fl0 fl0):
    success: 0.931
    effects: {(at plane1 city2): 0.966, (fuel-level plane1 fl3): 0.988, (fuel-level plane1 fl0): 0.988}
  (zoom plane1 city2 city2 fl3 fl0 fl1):
    success: 0.961
    effects: {(at plane1 city2): 0.994, (fuel-level plane1 fl3): 0.984, (fuel-level plane1 fl1): 0.984}
  (zoom plane1 city2 city2 fl3 fl0 fl2):
    success: 0.919
    effects: {(at plane1 city2): 0.96, (fuel-level plane1 fl3): 0.978, (fuel-level plane1 fl2): 0.978}
  (zoom plane1 city2 city2 fl3 fl0 fl3):
    success: 0.925
    effects: {(at plane1 city2): 0.999, (fuel-level plane1 fl3): 0.996}
  (zoom plane1 city2 city2 fl3 fl0 fl4):
    success: 0.928
    effects: {(at plane1 city2): 0.96, (fuel-level plane1 fl3): 0.954, (fuel-level plane1 fl4): 0.954}
  (zoom plane1 city2 city2 fl3 fl0 fl5):
    success: 0.959
    effects: {(at plane1 city2): 0.983, (fuel-level plane1 fl3): 0.959, (fuel-level plane1 fl5): 0.959}
  (zoom plane1 city2 city2 fl3 fl0 fl6):
    success: 0.948
    effects: {(at plane1 city2): 0.967, (fuel-level plane1 fl3): 0.967, (fuel-level plane1 fl6): 0.967}
  (zoom plane1 city2 city2 fl3 fl1 fl0):
    success: 0.937
    effects: {(at plane1 city2): 0.999, (fuel-level plane1 fl3): 0.99, (fuel-level plane1 fl0): 0.99}
  (zoom plane1 city2 city2 fl3 fl1 fl1):
    success: 0.972
    effects: {(at plane1 city2): 0.993, (fuel-level plane1 fl3): 0.964, (fuel-level plane1 fl1): 0.964}
  (zoom plane1 city2 city2 fl3 fl1 fl2):
    success: 0.91
    effects: {(at plane1 city2): 0.998, (fuel-level plane1 fl3): 0.976, (fuel-level plane1 fl2): 0.976}
  (zoom plane1 city2 city2 fl3 fl1 fl3):
    success: 0.971
    effects: {(at plane1 city2): 0.983, (fuel-level plane1 fl3): 0.956}
  (zoom plane1 city2 city2 fl3 fl1 fl4):
    success: 0.986
    effects: {(at plane1 city2): 0.975, (fuel-level plane1 fl3): 0.964, (fuel-level plane1 fl4): 0.964}
  (zoom plane1 city2 city2 fl3 fl1 fl5):
    success: 0.979
    effects: {(at plane1 city2): 0.991, (fuel-level plane1 fl3): 0.994, (fuel-level plane1 fl5): 0.994}
  (zoom plane1 city2 city2 fl3 fl1 fl6):
    success: 0.982
    effects: {(at plane1 city2): 0.988, (fuel-level plane1 fl3): 0.962, (fuel-level plane1 fl6): 0.962}
  (zoom plane1 city2 city2 fl3 fl2 fl0):
    success: 0.984
    effects: {(at plane1 city2): 0.975, (fuel-level plane1 fl3): 0.979, (fuel-level plane1 fl0): 0.979}
  (zoom plane1 city2 city2 fl3 fl2 fl1):
    success: 0.924
    effects: {(at plane1 city2): 0.987, (fuel-level plane1 fl3): 0.969, (fuel-level plane1 fl1): 0.969}
  (zoom plane1 city2 city2 fl3 fl2 fl2):
    success: 0.905
    effects: {(at plane1 city2): 0.964, (fuel-level plane1 fl3): 0.968, (fuel-level plane1 fl2): 0.968}
  (zoom plane1 city2 city2 fl3 fl2 fl3):
    success: 0.967
    effects: {(at plane1 city2): 0.961, (fuel-level plane1 fl3): 0.995}
  (zoom plane1 city2 city2 fl3 fl2 fl4):
    success: 0.965
    effects: {(at plane1 city2): 0.958, (fuel-level plane1 fl3): 0.972, (fuel-level plane1 fl4): 0.972}
  (zoom plane1 city2 city2 fl3 fl2 fl5):
    success: 0.971
    effects: {(at plane1 city2): 0.979, (fuel-level plane1 fl3): 0.967, (fuel-level plane1 fl5): 0.967}
  (zoom plane1 city2 city2 fl3 fl2 fl6):
    success: 0.939
    effects: {(at plane1 city2): 0.995, (fuel-level plane1 fl3): 0.968, (fuel-level plane1 fl6): 0.968}
  (zoom plane1 city2 city2 fl3 fl3 fl0):
    success: 0.985
    effects: {(at plane1 city2): 0.978, (fuel-level plane1 fl3): 0.956, (fuel-level plane1 fl0): 0.956}
  (zoom plane1 city2 city2 fl3 fl3 fl1):
    success: 0.961
    effects: {(at plane1 city2): 0.999, (fuel-level plane1 fl3): 0.973, (fuel-level plane1 fl1): 0.973}
  (zoom plane1 city2 city2 fl3 fl3 fl2):
    success: 0.945
    effects: {(at plane1 city2): 0.954, (fuel-level plane1 fl3): 0.994, (fuel-level plane1 fl2): 0.994}
  (zoom plane1 city2 city2 fl3 fl3 fl3):
    success: 0.93
    effects: {(at plane1 city2): 0.97, (fuel-level plane1 fl3): 0.99}
  (zoom plane1 city2 city2 fl3 fl3 fl4):
    success: 0.97
    effects: {(at plane1 city2): 0.984, (fuel-level plane1 fl3): 0.995, (fuel-level plane1 fl4): 0.995}
  (zoom plane1 city2 city2 fl3 fl3 fl5):
    success: 0.983
    effects: {(at plane1 city2): 0.999, (fuel-level plane1 fl3): 0.992, (fuel-level plane1 fl5): 0.992}
  (zoom plane1 city2 city2 fl3 fl3 fl6):
    success: 0.93
    effects: {(at plane1 city2): 0.973, (fuel-level plane1 fl3): 0.978, (fuel-level plane1 fl6): 0.978}
  (zoom plane1 city2 city2 fl3 fl4 fl0):
    success: 0.911
    effects: {(at plane1 city2): 0.997, (fuel-level plane1 fl3): 0.997, (fuel-level plane1 fl0): 0.997}
  (zoom plane1 city2 city2 fl3 fl4 fl1):
    success: 0.905
    effects: {(at plane1 city2): 0.975, (fuel-level plane1 fl3): 0.953, (fuel-level plane1 fl1): 0.953}
  (zoom plane1 city2 city2 fl3 fl4 fl2):
    success: 0.976
    effects: {(at plane1 city2): 0.979, (fuel-level plane1 fl3): 0.96, (fuel-level plane1 fl2): 0.96}
  (zoom plane1 city2 city2 fl3 fl4 fl3):
    success: 0.941
    effects: {(at plane1 city2): 0.988, (fuel-level plane1 fl3): 0.981}
  (zoom plane1 city2 city2 fl3 fl4 fl4):
    success: 0.974
    effects: {(at plane1 city2): 0.958, (fuel-level plane1 fl3): 0.99, (fuel-level plane1 fl4): 0.99}
  (zoom plane1 city2 city2 fl3 fl4 fl5):
    success: 0.957
    effects: {(at plane1 city2): 0.962, (fuel-level plane1 fl3): 0.982, (fuel-level plane1 fl5): 0.982}
  (zoom plane1 city2 city2 fl3 fl4 fl6):
    success: 0.99
    effects: {(at plane1 city2): 0.976, (fuel-level plane1 fl3): 0.968, (fuel-level plane1 fl6): 0.968}
  (zoom plane1 city2 city2 fl3 fl5 fl0):
    success: 0.941
    effects: {(at plane1 city2): 0.957, (fuel-level plane1 fl3): 0.966, (fuel-level plane1 fl0): 0.966}
  (zoom plane1 city2 city2 fl3 fl5 fl1):
    success: 0.981
    effects: {(at plane1 city2): 0.983, (fuel-level plane1 fl3): 0.953, (fuel-level plane1 fl1): 0.953}
  (zoom plane1 city2 city2 fl3 fl5 fl2):
    success: 0.951
    effects: {(at plane1 city2): 0.972, (fuel-level plane1 fl3): 0.989, (fuel-level plane1 fl2): 0.989}
  (zoom plane1 city2 city2 fl3 fl5 fl3):
    success: 0.949
    effects: {(at plane1 city2): 0.971, (fuel-level plane1 fl3): 0.977}
  (zoom plane1 city2 city2 fl3 fl5 fl4):
    success: 0.917
    effects: {(at plane1 city2): 0.974, (fuel-level plane1 fl3): 0.973, (fuel-level plane1 fl4): 0.973}
  (zoom plane1 city2 city2 fl3 fl5 fl5):
    success: 0.919
    effects: {(at plane1 city2): 0.959, (fuel-level plane1 fl3): 0.979, (fuel-level plane1 fl5): 0.979}
  (zoom plane1 city2 city2 fl3 fl5 fl6):
    success: 0.905
    effects: {(at plane1 city2): 0.956, (fuel-level plane1 fl3): 0.985, (fuel-level plane1 fl6): 0.985}
  (zoom plane1 city2 city2 fl3 fl6 fl0):
    success: 0.926
    effects: {(at plane1 city2): 0.994, (fuel-level plane1 fl3): 0.967, (fuel-level plane1 fl0): 0.967}
  (zoom plane1 city2 city2 fl3 fl6 fl1):
    success: 0.955
    effects: {(at plane1 city2): 0.954, (fuel-level plane1 fl3): 0.951, (fuel-level plane1 fl1): 0.951}
  (zoom plane1 city2 city2 fl3 fl6 fl2):
    success: 0.943
    effects: {(at plane1 city2): 0.979, (fuel-level plane1 fl3): 0.951, (fuel-level plane1 fl2): 0.951}
  (zoom plane1 city2 city2 fl3 fl6 fl3):
    success: 0.911
    effects: {(at plane1 city2): 0.983, (fuel-level plane1 fl3): 0.997}
  (zoom plane1 city2 city2 fl3 fl6 fl4):
    success: 0.979
    effects: {(at plane1 city2): 0.971, (fuel-level plane1 fl3): 0.967, (fuel-level plane1 fl4): 0.967}
  (zoom plane1 city2 city2 fl3 fl6 fl5):
    success: 0.918
    effects: {(at plane1 city2): 0.965, (fuel-level plane1 fl3): 0.983, (fuel-level plane1 fl5): 0.983}
  (zoom plane1 city2 city2 fl3 fl6 fl6):
    success: 0.906
    effects: {(at plane1 city2): 0.981, (fuel-level plane1 fl3): 0.985, (fuel-level plane1 fl6): 0.985}
  (zoom plane1 city2 city2 fl4 fl0 fl0):
    success: 0.901
    effects: {(at plane1 city2): 0.956, (fuel-level plane1 fl4): 0.987, (fuel-level plane1 fl0): 0.987}
  (zoom plane1 city2 city2 fl4 fl0 fl1):
    success: 0.959
    effects: {(at plane1 city2): 0.967, (fuel-level plane1 fl4): 0.957, (fuel-level plane1 fl1): 0.957}
  (zoom plane1 city2 city2 fl4 fl0 fl2):
    success: 0.92
    effects: {(at plane1 city2): 0.958, (fuel-level plane1 fl4): 0.963, (fuel-level plane1 fl2): 0.963}
  (zoom plane1 city2 city2 fl4 fl0 fl3):
    success: 0.943
    effects: {(at plane1 city2): 0.986, (fuel-level plane1 fl4): 0.963, (fuel-level plane1 fl3): 0.963}
  (zoom plane1 city2 city2 fl4 fl0 fl4):
    success: 0.985
    effects: {(at plane1 city2): 0.974, (fuel-level plane1 fl4): 0.999}
  (zoom plane1 city2 city2 fl4 fl0 fl5):
    success: 0.903
    effects: {(at plane1 city2): 0.985, (fuel-level plane1 fl4): 0.981, (fuel-level plane1 fl5): 0.981}
  (zoom plane1 city2 city2 fl4 fl0 fl6):
    success: 0.985
    effects: {(at plane1 city2): 0.96, (fuel-level plane1 fl4): 0.981, (fuel-level plane1 fl6): 0.981}
  (zoom plane1 city2 city2 fl4 fl1 fl0):
    success: 0.95
    effects: {(at plane1 city2): 0.996, (fuel-level plane1 fl4): 0.971, (fuel-level plane1 fl0): 0.971}
  (zoom plane1 city2 city2 fl4 fl1 fl1):
    success: 0.974
    effects: {(at plane1 city2): 0.958, (fuel-level plane1 fl4): 0.959, (fuel-level plane1 fl1): 0.959}
  (zoom plane1 city2 city2 fl4 fl1 fl2):
    success: 0.974
    effects: {(at plane1 city2): 0.987, (fuel-level plane1 fl4): 0.998, (fuel-level plane1 fl2): 0.998}
  (zoom plane1 city2 city2 fl4 fl1 fl3):
    success: 0.916
    effects: {(at plane1 city2): 0.974, (fuel-level plane1 fl4): 0.992, (fuel-level plane1 fl3): 0.992}
  (zoom plane1 city2 city2 fl4 fl1 fl4):
    success: 0.972
    effects: {(at plane1 city2): 0.96, (fuel-level plane1 fl4): 0.965}
  (zoom plane1 city2 city2 fl4 fl1 fl5):
    success: 0.959
    effects: {(at plane1 city2): 0.972, (fuel-level plane1 fl4): 0.96, (fuel-level plane1 fl5): 0.96}
  (zoom plane1 city2 city2 fl4 fl1 fl6):
    success: 0.961
    effects: {(at plane1 city2): 0.987, (fuel-level plane1 fl4): 0.987, (fuel-level plane1 fl6): 0.987}
  (zoom plane1 city2 city2 fl4 fl2 fl0):
    success: 0.909
    effects: {(at plane1 city2): 0.981, (fuel-level plane1 fl4): 0.964, (fuel-level plane1 fl0): 0.964}
  (zoom plane1 city2 city2 fl4 fl2 fl1):
    success: 0.925
    effects: {(at plane1 city2): 0.959, (fuel-level plane1 fl4): 0.98, (fuel-level plane1 fl1): 0.98}
  (zoom plane1 city2 city2 fl4 fl2 fl2):
    success: 0.967
    effects: {(at plane1 city2): 0.976, (fuel-level plane1 fl4): 0.99, (fuel-level plane1 fl2): 0.99}
  (zoom plane1 city2 city2 fl4 fl2 fl3):
    success: 0.932
    effects: {(at plane1 city2): 0.99, (fuel-level plane1 fl4): 0.997, (fuel-level plane1 fl3): 0.997}
  (zoom plane1 city2 city2 fl4 fl2 fl4):
    success: 0.99
    effects: {(at plane1 city2): 0.968, (fuel-level plane1 fl4): 0.999}
  (zoom plane1 city2 city2 fl4 fl2 fl5):
    success: 0.982
    effects: {(at plane1 city2): 0.963, (fuel-level plane1 fl4): 0.995, (fuel-level plane1 fl5): 0.995}
  (zoom plane1 city2 city2 fl4 fl2 fl6):
    success: 0.971
    effects: {(at plane1 city2): 0.963, (fuel-level plane1 fl4): 0.952, (fuel-level plane1 fl6): 0.952}
  (zoom plane1 city2 city2 fl4 fl3 fl0):
    success: 0.964
    effects: {(at plane1 city2): 0.95, (fuel-level plane1 fl4): 0.99, (fuel-level plane1 fl0): 0.99}
  (zoom plane1 city2 city2 fl4 fl3 fl1):
    success: 0.969
    effects: {(at plane1 city2): 0.979, (fuel-level plane1 fl4): 0.995, (fuel-level plane1 fl1): 0.995}
  (zoom plane1 city2 city2 fl4 fl3 fl2):
    success: 0.962
    effects: {(at plane1 city2): 0.978, (fuel-level plane1 fl4): 0.974, (fuel-level plane1 fl2): 0.974}
  (zoom plane1 city2 city2 fl4 fl3 fl3):
    success: 0.903
    effects: {(at plane1 city2): 0.983, (fuel-level plane1 fl4): 0.958, (fuel-level plane1 fl3): 0.958}
  (zoom plane1 city2 city2 fl4 fl3 fl4):
    success: 0.983
    effects: {(at plane1 city2): 0.962, (fuel-level plane1 fl4): 0.965}
  (zoom plane1 city2 city2 fl4 fl3 fl5):
    success: 0.936
    effects: {(at plane1 city2): 0.999, (fuel-level plane1 fl4): 0.985, (fuel-level plane1 fl5): 0.985}
  (zoom plane1 city2 city2 fl4 fl3 fl6):
    success: 0.957
    effects: {(at plane1 city2): 0.964, (fuel-level plane1 fl4): 0.975, (fuel-level plane1 fl6): 0.975}
  (zoom plane1 city2 city2 fl4 fl4 fl0):
    success: 0.95
    effects: {(at plane1 city2): 0.975, (fuel-level plane1 fl4): 0.984, (fuel-level plane1 fl0): 0.984}
  (zoom plane1 city2 city2 fl4 fl4 fl1):
    success: 0.92
    effects: {(at plane1 city2): 0.983, (fuel-level plane1 fl4): 0.982, (fuel-level plane1 fl1): 0.982}
  (zoom plane1 city2 city2 fl4 fl4 fl2):
    success: 0.94
    effects: {(at plane1 city2): 0.98, (fuel-level plane1 fl4): 0.994, (fuel-level plane1 fl2): 0.994}
  (zoom plane1 city2 city2 fl4 fl4 fl3):
    success: 0.972
    effects: {(at plane1 city2): 0.989, (fuel-level plane1 fl4): 0.951, (fuel-level plane1 fl3): 0.951}
  (zoom plane1 city2 city2 fl4 fl4 fl4):
    success: 0.917
    effects: {(at plane1 city2): 0.972, (fuel-level plane1 fl4): 0.981}
  (zoom plane1 city2 city2 fl4 fl4 fl5):
    success: 0.975
    effects: {(at plane1 city2): 0.985, (fuel-level plane1 fl4): 0.951, (fuel-level plane1 fl5): 0.951}
  (zoom plane1 city2 city2 fl4 fl4 fl6):
    success: 0.958
    effects: {(at plane1 city2): 0.995, (fuel-level plane1 fl4): 0.956, (fuel-level plane1 fl6): 0.956}
  (zoom plane1 city2 city2 fl4 fl5 fl0):
    success: 0.922
    effects: {(at plane1 city2): 0.983, (fuel-level plane1 fl4): 0.979, (fuel-level plane1 fl0): 0.979}
  (zoom plane1 city2 city2 fl4 fl5 fl1):
    success: 0.972
    effects: {(at plane1 city2): 0.96, (fuel-level plane1 fl4): 0.978, (fuel-level plane1 fl1): 0.978}
  (zoom plane1 city2 city2 fl4 fl5 fl2):
    success: 0.905
    effects: {(fuel-level plane1 fl4): 0.955, (fuel-level plane1 fl2): 0.955}
  (zoom plane1 city2 city2 fl4 fl5 fl3):
    success: 0.931
    effects: {(at plane1 city2): 0.973, (fuel-level plane1 fl4): 0.968, (fuel-level plane1 fl3): 0.968}
  (zoom plane1 city2 city2 fl4 fl5 fl4):
    success: 0.936
    effects: {(at plane1 city2): 0.996, (fuel-level plane1 fl4): 0.971}
  (zoom plane1 city2 city2 fl4 fl5 fl5):
    success: 0.933
    effects: {(at plane1 city2): 0.996, (fuel-level plane1 fl4): 0.967, (fuel-level plane1 fl5): 0.967}
  (zoom plane1 city2 city2 fl4 fl5 fl6):
    success: 0.932
    effects: {(at plane1 city2): 0.998, (fuel-level plane1 fl4): 0.957, (fuel-level plane1 fl6): 0.957}
  (zoom plane1 city2 city2 fl4 fl6 fl0):
    success: 0.952
    effects: {(fuel-level plane1 fl4): 0.979, (fuel-level plane1 fl0): 0.979}
  (zoom plane1 city2 city2 fl4 fl6 fl1):
    success: 0.92
    effects: {(at plane1 city2): 0.976, (fuel-level plane1 fl4): 0.98, (fuel-level plane1 fl1): 0.98}
  (zoom plane1 city2 city2 fl4 fl6 fl2):
    success: 0.915
    effects: {(at plane1 city2): 0.952, (fuel-level plane1 fl4): 0.99, (fuel-level plane1 fl2): 0.99}
  (zoom plane1 city2 city2 fl4 fl6 fl3):
    success: 0.969
    effects: {(at plane1 city2): 0.986, (fuel-level plane1 fl4): 0.973, (fuel-level plane1 fl3): 0.973}
  (zoom plane1 city2 city2 fl4 fl6 fl4):
    success: 0.954
    effects: {(at plane1 city2): 0.989, (fuel-level plane1 fl4): 0.984}
  (zoom plane1 city2 city2 fl4 fl6 fl5):
    success: 0.97
    effects: {(at plane1 city2): 0.981, (fuel-level plane1 fl4): 0.965, (fuel-level plane1 fl5): 0.965}
  (zoom plane1 city2 city2 fl4 fl6 fl6):
    success: 0.975
    effects: {(at plane1 city2): 0.98, (fuel-level plane1 fl4): 0.952, (fuel-level plane1 fl6): 0.952}
  (zoom plane1 city2 city2 fl5 fl0 fl0):
    success: 0.924
    effects: {(at plane1 city2): 0.97, (fuel-level plane1 fl5): 0.97, (fuel-level plane1 fl0): 0.97}
  (zoom plane1 city2 city2 fl5 fl0 fl1):
    success: 0.983
    effects: {(at plane1 city2): 0.955, (fuel-level plane1 fl5): 0.995, (fuel-level plane1 fl1): 0.995}
  (zoom plane1 city2 city2 fl5 fl0 fl2):
    success: 0.945
    effects: {(at plane1 city2): 0.97, (fuel-level plane1 fl5): 0.986, (fuel-level plane1 fl2): 0.986}
  (zoom plane1 city2 city2 fl5 fl0 fl3):
    success: 0.966
    effects: {(at plane1 city2): 0.991, (fuel-level plane1 fl5): 0.989, (fuel-level plane1 fl3): 0.989}
  (zoom plane1 city2 city2 fl5 fl0 fl4):
    success: 0.976
    effects: {(at plane1 city2): 0.972, (fuel-level plane1 fl5): 0.975, (fuel-level plane1 fl4): 0.975}
  (zoom plane1 city2 city2 fl5 fl0 fl5):
    success: 0.962
    effects: {(at plane1 city2): 0.979, (fuel-level plane1 fl5): 0.987}
  (zoom plane1 city2 city2 fl5 fl0 fl6):
    success: 0.989
    effects: {(at plane1 city2): 0.977, (fuel-level plane1 fl5): 0.995, (fuel-level plane1 fl6): 0.995}
  (zoom plane1 city2 city2 fl5 fl1 fl0):
    success: 0.923
    effects: {(at plane1 city2): 0.991, (fuel-level plane1 fl5): 0.967, (fuel-level plane1 fl0): 0.967}
  (zoom plane1 city2 city2 fl5 fl1 fl1):
    success: 0.916
    effects: {(at plane1 city2): 0.982, (fuel-level plane1 fl5): 0.967, (fuel-level plane1 fl1): 0.967}
  (zoom plane1 city2 city2 fl5 fl1 fl2):
    success: 0.961
    effects: {(at plane1 city2): 0.95, (fuel-level plane1 fl5): 0.979, (fuel-level plane1 fl2): 0.979}
  (zoom plane1 city2 city2 fl5 fl1 fl3):
    success: 0.941
    effects: {(at plane1 city2): 0.986, (fuel-level plane1 fl5): 0.995, (fuel-level plane1 fl3): 0.995}
  (zoom plane1 city2 city2 fl5 fl1 fl4):
    success: 0.938
    effects: {(at plane1 city2): 0.998, (fuel-level plane1 fl5): 0.973, (fuel-level plane1 fl4): 0.973}
  (zoom plane1 city2 city2 fl5 fl1 fl5):
    success: 0.922
    effects: {(at plane1 city2): 0.974, (fuel-level plane1 fl5): 0.953}
  (zoom plane1 city2 city2 fl5 fl1 fl6):
    success: 0.923
    effects: {(at plane1 city2): 0.984, (fuel-level plane1 fl5): 0.974, (fuel-level plane1 fl6): 0.974}
  (zoom plane1 city2 city2 fl5 fl2 fl0):
    success: 0.964
    effects: {(at plane1 city2): 0.99, (fuel-level plane1 fl5): 0.97, (fuel-level plane1 fl0): 0.97}
  (zoom plane1 city2 city2 fl5 fl2 fl1):
    success: 0.988
    effects: {(at plane1 city2): 0.984, (fuel-level plane1 fl5): 0.961, (fuel-level plane1 fl1): 0.961}
  (zoom plane1 city2 city2 fl5 fl2 fl2):
    success: 0.973
    effects: {(at plane1 city2): 0.961, (fuel-level plane1 fl5): 0.953, (fuel-level plane1 fl2): 0.953}
  (zoom plane1 city2 city2 fl5 fl2 fl3):
    success: 0.916
    effects: {(at plane1 city2): 0.953, (fuel-level plane1 fl5): 0.952, (fuel-level plane1 fl3): 0.952}
  (zoom plane1 city2 city2 fl5 fl2 fl4):
    success: 0.911
    effects: {(at plane1 city2): 0.969, (fuel-level plane1 fl5): 0.979, (fuel-level plane1 fl4): 0.979}
  (zoom plane1 city2 city2 fl5 fl2 fl5):
    success: 0.93
    effects: {(at plane1 city2): 0.996, (fuel-level plane1 fl5): 0.969}
  (zoom plane1 city2 city2 fl5 fl2 fl6):
    success: 0.966
    effects: {(at plane1 city2): 0.983, (fuel-level plane1 fl5): 0.985, (fuel-level plane1 fl6): 0.985}
  (zoom plane1 city2 city2 fl5 fl3 fl0):
    success: 0.903
    effects: {(at plane1 city2): 0.96, (fuel-level plane1 fl5): 0.988, (fuel-level plane1 fl0): 0.988}
  (zoom plane1 city2 city2 fl5 fl3 fl1):
    success: 0.906
    effects: {(at plane1 city2): 0.954, (fuel-level plane1 fl5): 0.991, (fuel-level plane1 fl1): 0.991}
  (zoom plane1 city2 city2 fl5 fl3 fl2):
    success: 0.908
    effects: {(at plane1 city2): 0.967, (fuel-level plane1 fl5): 0.983, (fuel-level plane1 fl2): 0.983}
  (zoom plane1 city2 city2 fl5 fl3 fl3):
    success: 0.9
    effects: {(at plane1 city2): 0.959, (fuel-level plane1 fl5): 0.994, (fuel-level plane1 fl3): 0.994}
  (zoom plane1 city2 city2 fl5 fl3 fl4):
    success: 0.914
    effects: {(at plane1 city2): 0.994, (fuel-level plane1 fl5): 0.983, (fuel-level plane1 fl4): 0.983}
  (zoom plane1 city2 city2 fl5 fl3 fl5):
    success: 0.954
    effects: {(at plane1 city2): 0.992, (fuel-level plane1 fl5): 0.968}
  (zoom plane1 city2 city2 fl5 fl3 fl6):
    success: 0.985
    effects: {(at plane1 city2): 0.957, (fuel-level plane1 fl5): 0.978, (fuel-level plane1 fl6): 0.978}
  (zoom plane1 city2 city2 fl5 fl4 fl0):
    success: 0.955
    effects: {(at plane1 city2): 0.998, (fuel-level plane1 fl5): 0.975, (fuel-level plane1 fl0): 0.975}
  (zoom plane1 city2 city2 fl5 fl4 fl1):
    success: 0.917
    effects: {(at plane1 city2): 0.975, (fuel-level plane1 fl5): 0.994, (fuel-level plane1 fl1): 0.994}
  (zoom plane1 city2 city2 fl5 fl4 fl2):
    success: 0.915
    effects: {(at plane1 city2): 0.961, (fuel-level plane1 fl5): 0.966, (fuel-level plane1 fl2): 0.966}
  (zoom plane1 city2 city2 fl5 fl4 fl3):
    success: 0.907
    effects: {(at plane1 city2): 0.958, (fuel-level plane1 fl5): 0.979, (fuel-level plane1 fl3): 0.979}
  (zoom plane1 city2 city2 fl5 fl4 fl4):
    success: 0.966
    effects: {(at plane1 city2): 0.971, (fuel-level plane1 fl5): 0.977, (fuel-level plane1 fl4): 0.977}
  (zoom plane1 city2 city2 fl5 fl4 fl5):
    success: 0.963
    effects: {(at plane1 city2): 0.978, (fuel-level plane1 fl5): 0.959}
  (zoom plane1 city2 city2 fl5 fl4 fl6):
    success: 0.983
    effects: {(at plane1 city2): 0.989, (fuel-level plane1 fl5): 0.962, (fuel-level plane1 fl6): 0.962}
  (zoom plane1 city2 city2 fl5 fl5 fl0):
    success: 0.985
    effects: {(at plane1 city2): 0.989, (fuel-level plane1 fl5): 0.994, (fuel-level plane1 fl0): 0.994}
  (zoom plane1 city2 city2 fl5 fl5 fl1):
    success: 0.973
    effects: {(at plane1 city2): 0.966, (fuel-level plane1 fl5): 0.996, (fuel-level plane1 fl1): 0.996}
  (zoom plane1 city2 city2 fl5 fl5 fl2):
    success: 0.977
    effects: {(at plane1 city2): 0.983, (fuel-level plane1 fl5): 0.97, (fuel-level plane1 fl2): 0.97}
  (zoom plane1 city2 city2 fl5 fl5 fl3):
    success: 0.913
    effects: {(at plane1 city2): 0.961, (fuel-level plane1 fl5): 0.998, (fuel-level plane1 fl3): 0.998}
  (zoom plane1 city2 city2 fl5 fl5 fl4):
    success: 0.933
    effects: {(at plane1 city2): 0.974, (fuel-level plane1 fl5): 0.99, (fuel-level plane1 fl4): 0.99}
  (zoom plane1 city2 city2 fl5 fl5 fl5):
    success: 0.938
    effects: {(at plane1 city2): 0.982, (fuel-level plane1 fl5): 0.991}
  (zoom plane1 city2 city2 fl5 fl5 fl6):
    success: 0.944
    effects: {(at plane1 city2): 0.959, (fuel-level plane1 fl5): 0.959, (fuel-level plane1 fl6): 0.959}
  (zoom plane1 city2 city2 fl5 fl6 fl0):
    success: 0.931
    effects: {(at plane1 city2): 0.959, (fuel-level plane1 fl5): 0.95, (fuel-level plane1 fl0): 0.95}
  (zoom plane1 city2 city2 fl5 fl6 fl1):
    success: 0.908
    effects: {(at plane1 city2): 0.981, (fuel-level plane1 fl5): 0.992, (fuel-level plane1 fl1): 0.992}
  (zoom plane1 city2 city2 fl5 fl6 fl2):
    success: 0.98
    effects: {(at plane1 city2): 0.974, (fuel-level plane1 fl5): 0.971, (fuel-level plane1 fl2): 0.971}
  (zoom plane1 city2 city2 fl5 fl6 fl3):
    success: 0.947
    effects: {(at plane1 city2): 0.999, (fuel-level plane1 fl5): 0.958, (fuel-level plane1 fl3): 0.958}
  (zoom plane1 city2 city2 fl5 fl6 fl4):
    success: 0.918
    effects: {(at plane1 city2): 0.968, (fuel-level plane1 fl5): 0.957, (fuel-level plane1 fl4): 0.957}
  (zoom plane1 city2 city2 fl5 fl6 fl5):
    success: 0.936
    effects: {(at plane1 city2): 0.969, (fuel-level plane1 fl5): 0.971}
  (zoom plane1 city2 city2 fl5 fl6 fl6):
    success: 0.906
    effects: {(at plane1 city2): 0.98, (fuel-level plane1 fl5): 0.972, (fuel-level plane1 fl6): 0.972}
  (zoom plane1 city2 city2 fl6 fl0 fl0):
    success: 0.9
    effects: {(at plane1 city2): 0.958, (fuel-level plane1 fl6): 0.996, (fuel-level plane1 fl0): 0.996}
  (zoom plane1 city2 city2 fl6 fl0 fl1):
    success: 0.938
    effects: {(at plane1 city2): 0.992, (fuel-level plane1 fl6): 0.958, (fuel-level plane1 fl1): 0.958}
  (zoom plane1 city2 city2 fl6 fl0 fl2):
    success: 0.977
    effects: {(at plane1 city2): 0.986, (fuel-level plane1 fl6): 0.968, (fuel-level plane1 fl2): 0.968}
  (zoom plane1 city2 city2 fl6 fl0 fl3):
    success: 0.955
    effects: {(at plane1 city2): 0.966, (fuel-level plane1 fl6): 0.998, (fuel-level plane1 fl3): 0.998}
  (zoom plane1 city2 city2 fl6 fl0 fl4):
    success: 0.929
    effects: {(at plane1 city2): 0.959, (fuel-level plane1 fl6): 0.974, (fuel-level plane1 fl4): 0.974}
  (zoom plane1 city2 city2 fl6 fl0 fl5):
    success: 0.942
    effects: {(at plane1 city2): 0.981, (fuel-level plane1 fl6): 0.952, (fuel-level plane1 fl5): 0.952}
  (zoom plane1 city2 city2 fl6 fl0 fl6):
    success: 0.917
    effects: {(at plane1 city2): 0.988, (fuel-level plane1 fl6): 0.98}
  (zoom plane1 city2 city2 fl6 fl1 fl0):
    success: 0.94
    effects: {(at plane1 city2): 0.979, (fuel-level plane1 fl6): 0.98, (fuel-level plane1 fl0): 0.98}
  (zoom plane1 city2 city2 fl6 fl1 fl1):
    success: 0.912
    effects: {(at plane1 city2): 0.985, (fuel-level plane1 fl6): 0.965, (fuel-level plane1 fl1): 0.965}
  (zoom plane1 city2 city2 fl6 fl1 fl2):
    success: 0.973
    effects: {(at plane1 city2): 0.982, (fuel-level plane1 fl6): 0.995, (fuel-level plane1 fl2): 0.995}
  (zoom plane1 city2 city2 fl6 fl1 fl3):
    success: 0.911
    effects: {(at plane1 city2): 0.952, (fuel-level plane1 fl6): 0.974, (fuel-level plane1 fl3): 0.974}
  (zoom plane1 city2 city2 fl6 fl1 fl4):
    success: 0.969
    effects: {(at plane1 city2): 0.993, (fuel-level plane1 fl6): 0.979, (fuel-level plane1 fl4): 0.979}
  (zoom plane1 city2 city2 fl6 fl1 fl5):
    success: 0.951
    effects: {(at plane1 city2): 0.975, (fuel-level plane1 fl6): 0.956, (fuel-level plane1 fl5): 0.956}
  (zoom plane1 city2 city2 fl6 fl1 fl6):
    success: 0.924
    effects: {(at plane1 city2): 0.972, (fuel-level plane1 fl6): 0.965}
  (zoom plane1 city2 city2 fl6 fl2 fl0):
    success: 0.918
    effects: {(at plane1 city2): 0.984, (fuel-level plane1 fl6): 0.981, (fuel-level plane1 fl0): 0.981}
  (zoom plane1 city2 city2 fl6 fl2 fl1):
    success: 0.926
    effects: {(at plane1 city2): 0.968, (fuel-level plane1 fl6): 0.954, (fuel-level plane1 fl1): 0.954}
  (zoom plane1 city2 city2 fl6 fl2 fl2):
    success: 0.948
    effects: {(at plane1 city2): 0.982, (fuel-level plane1 fl6): 0.994, (fuel-level plane1 fl2): 0.994}
  (zoom plane1 city2 city2 fl6 fl2 fl3):
    success: 0.905
    effects: {(at plane1 city2): 0.998, (fuel-level plane1 fl6): 0.955, (fuel-level plane1 fl3): 0.955}
  (zoom plane1 city2 city2 fl6 fl2 fl4):
    success: 0.989
    effects: {(at plane1 city2): 0.985, (fuel-level plane1 fl6): 0.964, (fuel-level plane1 fl4): 0.964}
  (zoom plane1 city2 city2 fl6 fl2 fl5):
    success: 0.952
    effects: {(at plane1 city2): 0.959, (fuel-level plane1 fl6): 0.954, (fuel-level plane1 fl5): 0.954}
  (zoom plane1 city2 city2 fl6 fl2 fl6):
    success: 0.974
    effects: {(at plane1 city2): 0.968, (fuel-level plane1 fl6): 0.951}
  (zoom plane1 city2 city2 fl6 fl3 fl0):
    success: 0.96
    effects: {(at plane1 city2): 0.969, (fuel-level plane1 fl6): 0.998, (fuel-level plane1 fl0): 0.998}
  (zoom plane1 city2 city2 fl6 fl3 fl1):
    success: 0.961
    effects: {(at plane1 city2): 0.959, (fuel-level plane1 fl6): 0.999, (fuel-level plane1 fl1): 0.999}
  (zoom plane1 city2 city2 fl6 fl3 fl2):
    success: 0.944
    effects: {(at plane1 city2): 0.992, (fuel-level plane1 fl6): 0.967, (fuel-level plane1 fl2): 0.967}
  (zoom plane1 city2 city2 fl6 fl3 fl3):
    success: 0.937
    effects: {(at plane1 city2): 0.998, (fuel-level plane1 fl6): 0.975, (fuel-level plane1 fl3): 0.975}
  (zoom plane1 city2 city2 fl6 fl3 fl4):
    success: 0.918
    effects: {(at plane1 city2): 0.962, (fuel-level plane1 fl6): 0.956, (fuel-level plane1 fl4): 0.956}
  (zoom plane1 city2 city2 fl6 fl3 fl5):
    success: 0.972
    effects: {(at plane1 city2): 0.986, (fuel-level plane1 fl6): 0.963, (fuel-level plane1 fl5): 0.963}
  (zoom plane1 city2 city2 fl6 fl3 fl6):
    success: 0.909
    effects: {(at plane1 city2): 0.952, (fuel-level plane1 fl6): 0.994}
  (zoom plane1 city2 city2 fl6 fl4 fl0):
    success: 0.988
    effects: {(at plane1 city2): 0.996, (fuel-level plane1 fl6): 0.952, (fuel-level plane1 fl0): 0.952}
  (zoom plane1 city2 city2 fl6 fl4 fl1):
    success: 0.906
    effects: {(at plane1 city2): 0.975, (fuel-level plane1 fl6): 0.983, (fuel-level plane1 fl1): 0.983}
  (zoom plane1 city2 city2 fl6 fl4 fl2):
    success: 0.943
    effects: {(at plane1 city2): 0.97, (fuel-level plane1 fl6): 0.966, (fuel-level plane1 fl2): 0.966}
  (zoom plane1 city2 city2 fl6 fl4 fl3):
    success: 0.966
    effects: {(at plane1 city2): 0.973, (fuel-level plane1 fl6): 0.998, (fuel-level plane1 fl3): 0.998}
  (zoom plane1 city2 city2 fl6 fl4 fl4):
    success: 0.953
    effects: {(at plane1 city2): 0.971, (fuel-level plane1 fl6): 0.987, (fuel-level plane1 fl4): 0.987}
  (zoom plane1 city2 city2 fl6 fl4 fl5):
    success: 0.922
    effects: {(at plane1 city2): 0.976, (fuel-level plane1 fl6): 0.967, (fuel-level plane1 fl5): 0.967}
  (zoom plane1 city2 city2 fl6 fl4 fl6):
    success: 0.934
    effects: {(at plane1 city2): 0.985, (fuel-level plane1 fl6): 0.976}
  (zoom plane1 city2 city2 fl6 fl5 fl0):
    success: 0.911
    effects: {(at plane1 city2): 0.992, (fuel-level plane1 fl6): 0.98, (fuel-level plane1 fl0): 0.98}
  (zoom plane1 city2 city2 fl6 fl5 fl1):
    success: 0.986
    effects: {(at plane1 city2): 0.987, (fuel-level plane1 fl6): 0.976, (fuel-level plane1 fl1): 0.976}
  (zoom plane1 city2 city2 fl6 fl5 fl2):
    success: 0.93
    effects: {(at plane1 city2): 0.976, (fuel-level plane1 fl6): 0.978, (fuel-level plane1 fl2): 0.978}
  (zoom plane1 city2 city2 fl6 fl5 fl3):
    success: 0.976
    effects: {(at plane1 city2): 0.969, (fuel-level plane1 fl6): 0.981, (fuel-level plane1 fl3): 0.981}
  (zoom plane1 city2 city2 fl6 fl5 fl4):
    success: 0.985
    effects: {(at plane1 city2): 0.989, (fuel-level plane1 fl6): 0.988, (fuel-level plane1 fl4): 0.988}
  (zoom plane1 city2 city2 fl6 fl5 fl5):
    success: 0.953
    effects: {(at plane1 city2): 0.978, (fuel-level plane1 fl6): 0.974, (fuel-level plane1 fl5): 0.974}
  (zoom plane1 city2 city2 fl6 fl5 fl6):
    success: 0.959
    effects: {(at plane1 city2): 0.963, (fuel-level plane1 fl6): 0.965}
  (zoom plane1 city2 city2 fl6 fl6 fl0):
    success: 0.954
    effects: {(at plane1 city2): 0.958, (fuel-level plane1 fl6): 0.953, (fuel-level plane1 fl0): 0.953}
  (zoom plane1 city2 city2 fl6 fl6 fl1):
    success: 0.964
    effects: {(at plane1 city2): 0.969, (fuel-level plane1 fl6): 0.967, (fuel-level plane1 fl1): 0.967}
  (zoom plane1 city2 city2 fl6 fl6 fl2):
    success: 0.922
    effects: {(at plane1 city2): 0.969, (fuel-level plane1 fl6): 0.95, (fuel-level plane1 fl2): 0.95}
  (zoom plane1 city2 city2 fl6 fl6 fl3):
    success: 0.966
    effects: {(at plane1 city2): 0.976, (fuel-level plane1 fl6): 0.985, (fuel-level plane1 fl3): 0.985}
  (zoom plane1 city2 city2 fl6 fl6 fl4):
    success: 0.917
    effects: {(at plane1 city2): 0.995, (fuel-level plane1 fl6): 0.999, (fuel-level plane1 fl4): 0.999}
  (zoom plane1 city2 city2 fl6 fl6 fl5):
    success: 0.957
    effects: {(at plane1 city2): 0.969, (fuel-level plane1 fl6): 0.973, (fuel-level plane1 fl5): 0.973}
  (zoom plane1 city2 city2 fl6 fl6 fl6):
    success: 0.926
    effects: {(at plane1 city2): 0.974, (fuel-level plane1 fl6): 0.973}
