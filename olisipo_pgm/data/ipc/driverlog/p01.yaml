facts:
  (at driver1 p1-0): {appear: 0.002, disappear: 0.013}
  (at driver1 p1-2): {appear: 0.002, disappear: 0.019}
  (at driver1 s0): {appear: 0.008, disappear: 0.019}
  (at driver1 s1): {appear: 0.004, disappear: 0.012}
  (at driver1 s2): {appear: 0.009, disappear: 0.002}
  (at driver2 p1-0): {appear: 0.001, disappear: 0.014}
  (at driver2 p1-2): {appear: 0.002, disappear: 0.001}
  (at driver2 s0): {appear: 0.004, disappear: 0.005}
  (at driver2 s1): {disappear: 0.004}
  (at driver2 s2): {appear: 0.009, disappear: 0.019}
  (at package1 p1-0): {appear: 0.001, disappear: 0.006}
  (at package1 p1-2): {disappear: 0.01}
  (at package1 s0): {appear: 0.006, disappear: 0.004}
  (at package1 s1): {appear: 0.003}
  (at package2 p1-0): {appear: 0.003, disappear: 0.003}
  (at package2 p1-2): {appear: 0.005, disappear: 0.014}
  (at package2 s0): {appear: 0.002, disappear: 0.01}
  (at package2 s1): {appear: 0.008, disappear: 0.017}
  (at package2 s2): {appear: 0.005, disappear: 0.003}
  (at truck1 p1-0): {appear: 0.003, disappear: 0.018}
  (at truck1 p1-2): {appear: 0.004, disappear: 0.006}
  (at truck1 s0): {appear: 0.01, disappear: 0.002}
  (at truck1 s1): {appear: 0.004, disappear: 0.016}
  (at truck1 s2): {appear: 0.004, disappear: 0.003}
  (at truck2 p1-0): {appear: 0.005, disappear: 0.008}
  (at truck2 p1-2): {appear: 0.002, disappear: 0.02}
  (at truck2 s0): {appear: 0.006, disappear: 0.012}
  (at truck2 s1): {appear: 0.001, disappear: 0.005}
  (at truck2 s2): {appear: 0.004, disappear: 0.011}
  (driving driver1 truck1): {disappear: 0.004}
  (driving driver1 truck2): {appear: 0.007, disappear: 0.016}
  (driving driver2 truck1): {appear: 0.008, disappear: 0.01}
  (driving driver2 truck2): {appear: 0.006, disappear: 0.009}
  (empty truck1): {appear: 0.002, disappear: 0.019}
  (empty truck2): {appear: 0.001, disappear: 0.003}
  (in package1 truck1): {appear: 0.002, disappear: 0.012}
  (in package1 truck2): {appear: 0.001, disappear: 0.01}
  (in package2 truck1): {appear: 0.001, disappear: 0.002}
  (in package2 truck2): {appear: 0.004, disappear: 0.003}
actions:
  (board-truck driver1 truck1 p1-0):
    success: 0.959
    effects: {(at driver1 p1-0): 0.973, (driving driver1 truck1): 0.975, (empty truck1): 0.975}
  (board-truck driver1 truck1 p1-2):
    success: 0.972
    effects: {(at driver1 p1-2): 0.951, (driving driver1 truck1): 0.966, (empty truck1): 0.986}
  (board-truck driver1 truck1 s0):
    success: 0.98
    effects: {(at driver1 s0): 0.978, (driving driver1 truck1): 0.974, (empty truck1): 0.952}
  (board-truck driver1 truck1 s1):
    success: 0.99
    effects: {(at driver1 s1): 0.958, (driving driver1 truck1): 0.978, (empty truck1): 0.991}
  (board-truck driver1 truck1 s2):
    success: 0.989
    effects: {(at driver1 s2): 0.997, (driving driver1 truck1): 0.954, (empty truck1): 0.984}
  (board-truck driver1 truck2 p1-0):
    success: 0.975
    effects: {(at driver1 p1-0): 0.972, (driving driver1 truck2): 0.967, (empty truck2): 0.968}
  (board-truck driver1 truck2 p1-2):
    success: 0.929
    effects: {(at driver1 p1-2): 0.957, (driving driver1 truck2): 0.97, (empty truck2): 0.954}
  (board-truck driver1 truck2 s0):
    success: 0.986
    effects: {(at driver1 s0): 0.991, (driving driver1 truck2): 0.962, (empty truck2): 0.955}
  (board-truck driver1 truck2 s1):
    success: 0.962
    effects: {(at driver1 s1): 0.964, (driving driver1 truck2): 0.987, (empty truck2): 0.974}
  (board-truck driver1 truck2 s2):
    success: 0.91
    effects: {(at driver1 s2): 0.994, (driving driver1 truck2): 0.992, (empty truck2): 0.954}
  (board-truck driver2 truck1 p1-0):
    success: 0.97
    effects: {(at driver2 p1-0): 0.97, (driving driver2 truck1): 0.998, (empty truck1): 0.977}
  (board-truck driver2 truck1 p1-2):
    success: 0.987
    effects: {(at driver2 p1-2): 0.968, (driving driver2 truck1): 0.96, (empty truck1): 0.971}
  (board-truck driver2 truck1 s0):
    success: 0.939
    effects: {(at driver2 s0): 0.951, (driving driver2 truck1): 0.994, (empty truck1): 0.952}
  (board-truck driver2 truck1 s1):
    success: 0.903
    effects: {(at driver2 s1): 0.971, (driving driver2 truck1): 0.991, (empty truck1): 0.994}
  (board-truck driver2 truck1 s2):
    success: 0.918
    effects: {(at driver2 s2): 0.978, (driving driver2 truck1): 0.996, (empty truck1): 0.972}
  (board-truck driver2 truck2 p1-0):
    success: 0.904
    effects: {(at driver2 p1-0): 0.989, (driving driver2 truck2): 0.996, (empty truck2): 0.999}
  (board-truck driver2 truck2 p1-2):
    success: 0.943
    effects: {(at driver2 p1-2): 0.966, (driving driver2 truck2): 0.989, (empty truck2): 0.987}
  (board-truck driver2 truck2 s0):
    success: 0.988
    effects: {(at driver2 s0): 0.996, (driving driver2 truck2): 0.996, (empty truck2): 0.953}
  (board-truck driver2 truck2 s1):
    success: 0.934
    effects: {(at driver2 s1): 0.985, (driving driver2 truck2): 0.953, (empty truck2): 0.974}
  (board-truck driver2 truck2 s2):
    success: 0.949
    effects: {(at driver2 s2): 0.987, (driving driver2 truck2): 0.955, (empty truck2): 0.987}
  (disembark-truck driver1 truck1 p1-0):
    success: 0.976
    effects: {(at driver1 p1-0): 0.983, (driving driver1 truck1): 0.974, (empty truck1): 0.99}
  (disembark-truck driver1 truck1 p1-2):
    success: 0.924
    effects: {(at driver1 p1-2): 0.976, (driving driver1 truck1): 0.968, (empty truck1): 0.971}
  (disembark-truck driver1 truck1 s0):
    success: 0.945
    effects: {(at driver1 s0): 0.989, (driving driver1 truck1): 0.955, (empty truck1): 0.989}
  (disembark-truck driver1 truck1 s1):
    success: 0.944
    effects: {(at driver1 s1): 0.998, (driving driver1 truck1): 0.951, (empty truck1): 0.998}
  (disembark-truck driver1 truck1 s2):
    success: 0.949
    effects: {(at driver1 s2): 0.958, (driving driver1 truck1): 0.982, (empty truck1): 0.988}
  (disembark-truck driver1 truck2 p1-0):
    success: 0.961
    effects: {(at driver1 p1-0): 0.953, (driving driver1 truck2): 0.988, (empty truck2): 0.976}
  (disembark-truck driver1 truck2 p1-2):
    success: 0.939
    effects: {(at driver1 p1-2): 0.959, (driving driver1 truck2): 0.984, (empty truck2): 0.997}
  (disembark-truck driver1 truck2 s0):
    success: 0.908
    effects: {(at driver1 s0): 0.997, (driving driver1 truck2): 0.978, (empty truck2): 0.97}
  (disembark-truck driver1 truck2 s1):
    success: 0.963
    effects: {(at driver1 s1): 0.992, (driving driver1 truck2): 0.977, (empty truck2): 0.965}
  (disembark-truck driver1 truck2 s2):
    success: 0.902
    effects: {(at driver1 s2): 0.991, (driving driver1 truck2): 0.95, (empty truck2): 0.979}
  (disembark-truck driver2 truck1 p1-0):
    success: 0.933
    effects: {(at driver2 p1-0): 0.953, (driving driver2 truck1): 0.954, (empty truck1): 0.958}
  (disembark-truck driver2 truck1 p1-2):
    success: 0.984
    effects: {(at driver2 p1-2): 0.984, (driving driver2 truck1): 0.973, (empty truck1): 0.965}
  (disembark-truck driver2 truck1 s0):
    success: 0.96
    effects: {(at driver2 s0): 0.956, (driving driver2 truck1): 0.978, (empty truck1): 0.995}
  (disembark-truck driver2 truck1 s1):
    success: 0.959
    effects: {(at driver2 s1): 0.97, (driving driver2 truck1): 0.956, (empty truck1): 0.953}
  (disembark-truck driver2 truck1 s2):
    success: 0.958
    effects: {(at driver2 s2): 0.993, (driving driver2 truck1): 0.988, (empty truck1): 0.95}
  (disembark-truck driver2 truck2 p1-0):
    success: 0.965
    effects: {(at driver2 p1-0): 0.965, (driving driver2 truck2): 0.988, (empty truck2): 0.985}
  (disembark-truck driver2 truck2 p1-2):
    success: 0.972
    effects: {(at driver2 p1-2): 0.97, (driving driver2 truck2): 0.99, (empty truck2): 0.989}
  (disembark-truck driver2 truck2 s0):
    success: 0.979
    effects: {(at driver2 s0): 0.961, (driving driver2 truck2): 0.982, (empty truck2): 0.99}
  (disembark-truck driver2 truck2 s1):
    success: 0.988
    effects: {(at driver2 s1): 0.96, (driving driver2 truck2): 0.965, (empty truck2): 0.974}
  (disembark-truck driver2 truck2 s2):
    success: 0.922
    effects: {(at driver2 s2): 0.985, (driving driver2 truck2): 0.97, (empty truck2): 0.976}
  (drive-truck truck1 p1-0 p1-0 driver1):
    success: 0.975
    effects: {(at truck1 p1-0): 0.961}
  (drive-truck truck1 p1-0 p1-0 driver2):
    success: 0.924
    effects: {(at truck1 p1-0): 0.952}
  (drive-truck truck1 p1-0 p1-2 driver1):
    success: 0.973
    effects: {(at truck1 p1-0): 0.975, (at truck1 p1-2): 0.975}
  (drive-truck truck1 p1-0 p1-2 driver2):
    success: 0.926
    effects: {(at truck1 p1-0): 0.963, (at truck1 p1-2): 0.963}
  (drive-truck truck1 p1-0 s0 driver1):
    success: 0.946
    effects: {(at truck1 p1-0): 0.988, (at truck1 s0): 0.988}
  (drive-truck truck1 p1-0 s0 driver2):
    success: 0.989
    effects: {(at truck1 p1-0): 0.959, (at truck1 s0): 0.959}
  (drive-truck truck1 p1-0 s1 driver1):
    success: 0.949
    effects: {(at truck1 p1-0): 0.951, (at truck1 s1): 0.951}
  (drive-truck truck1 p1-0 s1 driver2):
    success: 0.966
    effects: {(at truck1 p1-0): 0.986, (at truck1 s1): 0.986}
  (drive-truck truck1 p1-0 s2 driver1):
    success: 0.968
    effects: {(at truck1 p1-0): 0.974, (at truck1 s2): 0.974}
  (drive-truck truck1 p1-0 s2 driver2):
    success: 0.939
    effects: {(at truck1 p1-0): 0.958, (at truck1 s2): 0.958}
  (drive-truck truck1 p1-2 p1-0 driver1):
    success: 0.924
    effects: {(at truck1 p1-2): 0.959, (at truck1 p1-0): 0.959}
  (drive-truck truck1 p1-2 p1-0 driver2):
    success: 0.973
    effects: {(at truck1 p1-2): 0.969, (at truck1 p1-0): 0.969}
  (drive-truck truck1 p1-2 p1-2 driver1):
    success: 0.915
    effects: {(at truck1 p1-2): 0.961}
  (drive-truck truck1 p1-2 p1-2 driver2):
    success: 0.967
    effects: {(at truck1 p1-2): 0.988}
  (drive-truck truck1 p1-2 s0 driver1):
    success: 0.907
    effects: {(at truck1 p1-2): 0.989, (at truck1 s0): 0.989}
  (drive-truck truck1 p1-2 s0 driver2):
    success: 0.94
    effects: {(at truck1 p1-2): 0.969, (at truck1 s0): 0.969}
  (drive-truck truck1 p1-2 s1 driver1):
    success: 0.915
    effects: {(at truck1 p1-2): 0.989, (at truck1 s1): 0.989}
  (drive-truck truck1 p1-2 s1 driver2):
    success: 0.969
    effects: {(at truck1 p1-2): 0.998, (at truck1 s1): 0.998}
  (drive-truck truck1 p1-2 s2 driver1):
    success: 0.931
    effects: {(at truck1 p1-2): 0.975, (at truck1 s2): 0.975}
  (drive-truck truck1 p1-2 s2 driver2):
    success: 0.935
    effects: {(at truck1 p1-2): 0.983, (at truck1 s2): 0.983}
  (drive-truck truck1 s0 p1-0 driver1):
    success: 0.935
    effects: {(at truck1 s0): 0.977, (at truck1 p1-0): 0.977}
  (drive-truck truck1 s0 p1-0 driver2):
    success: 0.918
    effects: {(at truck1 s0): 0.981, (at truck1 p1-0): 0.981}
  (drive-truck truck1 s0 p1-2 driver1):
    success: 0.914
    effects: {(at truck1 s0): 0.952, (at truck1 p1-2): 0.952}
  (drive-truck truck1 s0 p1-2 driver2):
    success: 0.981
    effects: {(at truck1 s0): 0.971, (at truck1 p1-2): 0.971}
  (drive-truck truck1 s0 s0 driver1):
    success: 0.91
    effects: {(at truck1 s0): 0.978}
  (drive-truck truck1 s0 s0 driver2):
    success: 0.919
    effects: {(at truck1 s0): 0.975}
  (drive-truck truck1 s0 s1 driver1):
    success: 0.939
    effects: {(at truck1 s0): 0.982, (at truck1 s1): 0.982}
  (drive-truck truck1 s0 s1 driver2):
    success: 0.926
    effects: {(at truck1 s0): 0.967, (at truck1 s1): 0.967}
  (drive-truck truck1 s0 s2 driver1):
    success: 0.902
    effects: {(at truck1 s0): 0.99, (at truck1 s2): 0.99}
  (drive-truck truck1 s0 s2 driver2):
    success: 0.931
    effects: {(at truck1 s0): 0.96, (at truck1 s2): 0.96}
  (drive-truck truck1 s1 p1-0 driver1):
    success: 0.96
    effects: {(at truck1 s1): 0.98, (at truck1 p1-0): 0.98}
  (drive-truck truck1 s1 p1-0 driver2):
    success: 0.933
    effects: {(at truck1 s1): 0.975, (at truck1 p1-0): 0.975}
  (drive-truck truck1 s1 p1-2 driver1):
    success: 0.959
    effects: {(at truck1 s1): 0.988, (at truck1 p1-2): 0.988}
  (drive-truck truck1 s1 p1-2 driver2):
    success: 0.946
    effects: {(at truck1 s1): 0.953, (at truck1 p1-2): 0.953}
  (drive-truck truck1 s1 s0 driver1):
    success: 0.974
    effects: {(at truck1 s1): 0.984, (at truck1 s0): 0.984}
  (drive-truck truck1 s1 s0 driver2):
    success: 0.937
    effects: {(at truck1 s1): 0.997, (at truck1 s0): 0.997}
  (drive-truck truck1 s1 s1 driver1):
    success: 0.928
    effects: {(at truck1 s1): 0.981}
  (drive-truck truck1 s1 s1 driver2):
    success: 0.936
    effects: {(at truck1 s1): 0.952}
  (drive-truck truck1 s1 s2 driver1):
    success: 0.936
    effects: {(at truck1 s1): 0.996, (at truck1 s2): 0.996}
  (drive-truck truck1 s1 s2 driver2):
    success: 0.974
    effects: {(at truck1 s1): 0.973, (at truck1 s2): 0.973}
  (drive-truck truck1 s2 p1-0 driver1):
    success: 0.951
    effects: {(at truck1 s2): 0.998, (at truck1 p1-0): 0.998}
  (drive-truck truck1 s2 p1-0 driver2):
    success: 0.92
    effects: {(at truck1 s2): 0.982, (at truck1 p1-0): 0.982}
  (drive-truck truck1 s2 p1-2 driver1):
    success: 0.954
    effects: {(at truck1 s2): 0.991, (at truck1 p1-2): 0.991}
  (drive-truck truck1 s2 p1-2 driver2):
    success: 0.952
    effects: {(at truck1 s2): 0.999, (at truck1 p1-2): 0.999}
  (drive-truck truck1 s2 s0 driver1):
    success: 0.96
    effects: {(at truck1 s2): 0.974, (at truck1 s0): 0.974}
  (drive-truck truck1 s2 s0 driver2):
    success: 0.988
    effects: {(at truck1 s2): 0.953, (at truck1 s0): 0.953}
  (drive-truck truck1 s2 s1 driver1):
    success: 0.918
    effects: {(at truck1 s2): 0.98, (at truck1 s1): 0.98}
  (drive-truck truck1 s2 s1 driver2):
    success: 0.93
    effects: {(at truck1 s2): 0.967, (at truck1 s1): 0.967}
  (drive-truck truck1 s2 s2 driver1):
    success: 0.955
    effects: {(at truck1 s2): 0.981}
  (drive-truck truck1 s2 s2 driver2):
    success: 0.929
    effects: {(at truck1 s2): 0.993}
  (drive-truck truck2 p1-0 p1-0 driver1):
    success: 0.974
    effects: {(at truck2 p1-0): 0.983}
  (drive-truck truck2 p1-0 p1-0 driver2):
    success: 0.921
    effects: {(at truck2 p1-0): 0.984}
  (drive-truck truck2 p1-0 p1-2 driver1):
    success: 0.97
    effects: {(at truck2 p1-0): 0.995, (at truck2 p1-2): 0.995}
  (drive-truck truck2 p1-0 p1-2 driver2):
    success: 0.937
    effects: {(at truck2 p1-0): 0.957, (at truck2 p1-2): 0.957}
  (drive-truck truck2 p1-0 s0 driver1):
    success: 0.921
    effects: {(at truck2 p1-0): 0.988, (at truck2 s0): 0.988}
  (drive-truck truck2 p1-0 s0 driver2):
    success: 0.936
    effects: {(at truck2 p1-0): 0.964, (at truck2 s0): 0.964}
  (drive-truck truck2 p1-0 s1 driver1):
    success: 0.91
    effects: {(at truck2 p1-0): 0.995, (at truck2 s1): 0.995}
  (drive-truck truck2 p1-0 s1 driver2):
    success: 0.967
    effects: {(at truck2 p1-0): 0.968, (at truck2 s1): 0.968}
  (drive-truck truck2 p1-0 s2 driver1):
    success: 0.904
    effects: {(at truck2 p1-0): 0.964, (at truck2 s2): 0.964}
  (drive-truck truck2 p1-0 s2 driver2):
    success: 0.932
    effects: {(at truck2 p1-0): 0.963, (at truck2 s2): 0.963}
  (drive-truck truck2 p1-2 p1-0 driver1):
    success: 0.902
    effects: {(at truck2 p1-2): 0.991, (at truck2 p1-0): 0.991}
  (drive-truck truck2 p1-2 p1-0 driver2):
    success: 0.936
    effects: {(at truck2 p1-2): 0.956, (at truck2 p1-0): 0.956}
  (drive-truck truck2 p1-2 p1-2 driver1):
    success: 0.989
    effects: {(at truck2 p1-2): 0.977}
  (drive-truck truck2 p1-2 p1-2 driver2):
    success: 0.97
    effects: {(at truck2 p1-2): 0.951}
  (drive-truck truck2 p1-2 s0 driver1):
    success: 0.941
    effects: {(at truck2 p1-2): 0.98, (at truck2 s0): 0.98}
  (drive-truck truck2 p1-2 s0 driver2):
    success: 0.907
    effects: {(at truck2 p1-2): 0.958, (at truck2 s0): 0.958}
  (drive-truck truck2 p1-2 s1 driver1):
    success: 0.962
    effects: {(at truck2 p1-2): 0.97, (at truck2 s1): 0.97}
  (drive-truck truck2 p1-2 s1 driver2):
    success: 0.922
    effects: {(at truck2 p1-2): 0.971, (at truck2 s1): 0.971}
  (drive-truck truck2 p1-2 s2 driver1):
    success: 0.938
    effects: {(at truck2 p1-2): 0.979, (at truck2 s2): 0.979}
  (drive-truck truck2 p1-2 s2 driver2):
    success: 0.938
    effects: {(at truck2 p1-2): 0.975, (at truck2 s2): 0.975}
  (drive-truck truck2 s0 p1-0 driver1):
    success: 0.922
    effects: {(at truck2 s0): 0.994, (at truck2 p1-0): 0.994}
  (drive-truck truck2 s0 p1-0 driver2):
    success: 0.923
    effects: {(at truck2 s0): 0.983, (at truck2 p1-0): 0.983}
  (drive-truck truck2 s0 p1-2 driver1):
    success: 0.916
    effects: {(at truck2 s0): 0.963, (at truck2 p1-2): 0.963}
  (drive-truck truck2 s0 p1-2 driver2):
    success: 0.928
    effects: {(at truck2 s0): 0.954, (at truck2 p1-2): 0.954}
  (drive-truck truck2 s0 s0 driver1):
    success: 0.984
    effects: {(at truck2 s0): 0.987}
  (drive-truck truck2 s0 s0 driver2):
    success: 0.907
    effects: {(at truck2 s0): 0.992}
  (drive-truck truck2 s0 s1 driver1):
    success: 0.943
    effects: {(at truck2 s0): 0.952, (at truck2 s1): 0.952}
  (drive-truck truck2 s0 s1 driver2):
    success: 0.909
    effects: {(at truck2 s0): 0.981, (at truck2 s1): 0.981}
  (drive-truck truck2 s0 s2 driver1):
    success: 0.939
    effects: {(at truck2 s0): 0.975, (at truck2 s2): 0.975}
  (drive-truck truck2 s0 s2 driver2):
    success: 0.96
    effects: {(at truck2 s0): 0.998, (at truck2 s2): 0.998}
  (drive-truck truck2 s1 p1-0 driver1):
    success: 0.921
    effects: {(at truck2 s1): 0.996, (at truck2 p1-0): 0.996}
  (drive-truck truck2 s1 p1-0 driver2):
    success: 0.959
    effects: {(at truck2 s1): 0.975, (at truck2 p1-0): 0.975}
  (drive-truck truck2 s1 p1-2 driver1):
    success: 0.93
    effects: {(at truck2 s1): 0.991, (at truck2 p1-2): 0.991}
  (drive-truck truck2 s1 p1-2 driver2):
    success: 0.985
    effects: {(at truck2 s1): 0.959, (at truck2 p1-2): 0.959}
  (drive-truck truck2 s1 s0 driver1):
    success: 0.919
    effects: {(at truck2 s1): 0.994, (at truck2 s0): 0.994}
  (drive-truck truck2 s1 s0 driver2):
    success: 0.92
    effects: {(at truck2 s1): 0.998, (at truck2 s0): 0.998}
  (drive-truck truck2 s1 s1 driver1):
    success: 0.904
    effects: {(at truck2 s1): 0.974}
  (drive-truck truck2 s1 s1 driver2):
    success: 0.963
    effects: {(at truck2 s1): 0.956}
  (drive-truck truck2 s1 s2 driver1):
    success: 0.973
    effects: {(at truck2 s1): 0.996, (at truck2 s2): 0.996}
  (drive-truck truck2 s1 s2 driver2):
    success: 0.902
    effects: {(at truck2 s1): 0.973, (at truck2 s2): 0.973}
  (drive-truck truck2 s2 p1-0 driver1):
    success: 0.93
    effects: {(at truck2 s2): 0.977, (at truck2 p1-0): 0.977}
  (drive-truck truck2 s2 p1-0 driver2):
    success: 0.971
    effects: {(at truck2 s2): 0.978, (at truck2 p1-0): 0.978}
  (drive-truck truck2 s2 p1-2 driver1):
    success: 0.977
    effects: {(at truck2 s2): 0.989, (at truck2 p1-2): 0.989}
  (drive-truck truck2 s2 p1-2 driver2):
    success: 0.907
    effects: {(at truck2 s2): 0.996, (at truck2 p1-2): 0.996}
  (drive-truck truck2 s2 s0 driver1):
    success: 0.901
    effects: {(at truck2 s2): 0.987, (at truck2 s0): 0.987}
  (drive-truck truck2 s2 s0 driver2):
    success: 0.901
    effects: {(at truck2 s2): 0.958, (at truck2 s0): 0.958}
  (drive-truck truck2 s2 s1 driver1):
    success: 0.918
    effects: {(at truck2 s2): 0.95, (at truck2 s1): 0.95}
  (drive-truck truck2 s2 s1 driver2):
    success: 0.987
    effects: {(at truck2 s2): 0.995, (at truck2 s1): 0.995}
  (drive-truck truck2 s2 s2 driver1):
    success: 0.976
    effects: {(at truck2 s2): 0.971}
  (drive-truck truck2 s2 s2 driver2):
    success: 0.953
    effects: {(at truck2 s2): 0.987}
  (load-truck package1 truck1 p1-0):
    success: 0.917
    effects: {(at package1 p1-0): 0.978, (in package1 truck1): 0.968}
  (load-truck package1 truck1 p1-2):
    success: 0.908
    effects: {(at package1 p1-2): 0.979, (in package1 truck1): 0.975}
  (load-truck package1 truck1 s0):
    success: 0.962
    effects: {(at package1 s0): 0.955, (in package1 truck1): 0.964}
  (load-truck package1 truck1 s1):
    success: 0.944
    effects: {(at package1 s1): 0.951, (in package1 truck1): 0.964}
  (load-truck package1 truck1 s2):
    success: 0.911
    effects: {(at package1 s2): 0.985, (in package1 truck1): 0.958}
  (load-truck package1 truck2 p1-0):
    success: 0.921
    effects: {(at package1 p1-0): 0.972, (in package1 truck2): 0.963}
  (load-truck package1 truck2 p1-2):
    success: 0.919
    effects: {(at package1 p1-2): 0.959, (in package1 truck2): 0.992}
  (load-truck package1 truck2 s0):
    success: 0.968
    effects: {(at package1 s0): 0.994, (in package1 truck2): 0.979}
  (load-truck package1 truck2 s1):
    success: 0.911
    effects: {(at package1 s1): 0.971, (in package1 truck2): 0.966}
  (load-truck package1 truck2 s2):
    success: 0.966
    effects: {(at package1 s2): 0.99, (in package1 truck2): 0.979}
  (load-truck package2 truck1 p1-0):
    success: 0.917
    effects: {(at package2 p1-0): 0.963, (in package2 truck1): 0.999}
  (load-truck package2 truck1 p1-2):
    success: 0.95
    effects: {(at package2 p1-2): 0.967, (in package2 truck1): 0.956}
  (load-truck package2 truck1 s0):
    success: 0.901
    effects: {(at package2 s0): 0.966, (in package2 truck1): 0.97}
  (load-truck package2 truck1 s1):
    success: 0.921
    effects: {(at package2 s1): 0.964, (in package2 truck1): 0.994}
  (load-truck package2 truck1 s2):
    success: 0.989
    effects: {(at package2 s2): 0.978, (in package2 truck1): 0.984}
  (load-truck package2 truck2 p1-0):
    success: 0.988
    effects: {(at package2 p1-0): 0.989, (in package2 truck2): 0.952}
  (load-truck package2 truck2 p1-2):
    success: 0.951
    effects: {(at package2 p1-2): 0.988, (in package2 truck2): 0.953}
  (load-truck package2 truck2 s0):
    success: 0.97
    effects: {(at package2 s0): 0.96, (in package2 truck2): 0.986}
  (load-truck package2 truck2 s1):
    success: 0.936
    effects: {(at package2 s1): 0.986, (in package2 truck2): 0.998}
  (load-truck package2 truck2 s2):
    success: 0.922
    effects: {(at package2 s2): 0.988, (in package2 truck2): 0.973}
  (unload-truck package1 truck1 p1-0):
    success: 0.967
    effects: {(at package1 p1-0): 0.976, (in package1 truck1): 0.976}
  (unload-truck package1 truck1 p1-2):
    success: 0.969
    effects: {(at package1 p1-2): 0.956, (in package1 truck1): 0.965}
  (unload-truck package1 truck1 s0):
    success: 0.92
    effects: {(at package1 s0): 0.966, (in package1 truck1): 0.956}
  (unload-truck package1 truck1 s1):
    success: 0.92
    effects: {(at package1 s1): 0.978, (in package1 truck1): 0.966}
  (unload-truck package1 truck1 s2):
    success: 0.979
    effects: {(at package1 s2): 0.982, (in package1 truck1): 0.994}
  (unload-truck package1 truck2 p1-0):
    success: 0.968
    effects: {(at package1 p1-0): 0.991, (in package1 truck2): 0.956}
  (unload-truck package1 truck2 p1-2):
    success: 0.978
    effects: {(at package1 p1-2): 0.968, (in package1 truck2): 0.985}
  (unload-truck package1 truck2 s0):
    success: 0.971
    effects: {(at package1 s0): 0.951, (in package1 truck2): 0.966}
  (unload-truck package1 truck2 s1):
    success: 0.949
    effects: {(at package1 s1): 0.967, (in package1 truck2): 0.971}
  (unload-truck package1 truck2 s2):
    success: 0.971
    effects: {(at package1 s2): 0.958, (in package1 truck2): 0.996}
  (unload-truck package2 truck1 p1-0):
    success: 0.988
    effects: {(at package2 p1-0): 0.962, (in package2 truck1): 0.989}
  (unload-truck package2 truck1 p1-2):
    success: 0.971
    effects: {(at package2 p1-2): 0.968, (in package2 truck1): 0.991}
  (unload-truck package2 truck1 s0):
    success: 0.913
    effects: {(at package2 s0): 0.988, (in package2 truck1): 0.975}
  (unload-truck package2 truck1 s1):
    success: 0.91
    effects: {(at package2 s1): 0.975, (in package2 truck1): 0.968}
  (unload-truck package2 truck1 s2):
    success: 0.961
    effects: {(at package2 s2): 0.975, (in package2 truck1): 0.996}
  (unload-truck package2 truck2 p1-0):
    success: 0.93
    effects: {(in package2 truck2): 0.955}
  (unload-truck package2 truck2 p1-2):
    success: 0.96
    effects: {(at package2 p1-2): 0.967, (in package2 truck2): 0.992}
  (unload-truck package2 truck2 s0):
    success: 0.9
    effects: {(at package2 s0): 0.958, (in package2 truck2): 0.966}
  (unload-truck package2 truck2 s1):
    success: 0.912
    effects: {(at package2 s1): 0.964, (in package2 truck2): 0.97}
  (unload-truck package2 truck2 s2):
    success: 0.968
    effects: {(at package2 s2): 0.968, (in package2 truck2): 0.968}
  (walk driver1 p1-0 p1-0):
    success: 0.94
    effects: {(at driver1 p1-0): 0.962}
  (walk driver1 p1-0 p1-2):
    success: 0.976
    effects: {(at driver1 p1-0): 0.968, (at driver1 p1-2): 0.968}
  (walk driver1 p1-0 s0):
    success: 0.938
    effects: {(at driver1 p1-0): 0.967, (at driver1 s0): 0.967}
  (walk driver1 p1-0 s1):
    success: 0.959
    effects: {(at driver1 p1-0): 0.965, (at driver1 s1): 0.965}
  (walk driver1 p1-0 s2):
    success: 0.933
    effects: {(at driver1 p1-0): 0.997, (at driver1 s2): 0.997}
  (walk driver1 p1-2 p1-0):
    success: 0.923
    effects: {(at driver1 p1-2): 0.969, (at driver1 p1-0): 0.969}
  (walk driver1 p1-2 p1-2):
    success: 0.916
    effects: {(at driver1 p1-2): 0.965}
  (walk driver1 p1-2 s0):
    success: 0.962
    effects: {(at driver1 p1-2): 0.992, (at driver1 s0): 0.992}
  (walk driver1 p1-2 s1):
    success: 0.967
    effects: {(at driver1 p1-2): 0.986, (at driver1 s1): 0.986}
  (walk driver1 p1-2 s2):
    success: 0.988
    effects: {(at driver1 p1-2): 0.985, (at driver1 s2): 0.985}
  (walk driver1 s0 p1-0):
    success: 0.924
    effects: {(at driver1 s0): 0.951, (at driver1 p1-0): 0.951}
  (walk driver1 s0 p1-2):
    success: 0.979
    effects: {(at driver1 s0): 0.99, (at driver1 p1-2): 0.99}
  (walk driver1 s0 s0):
    success: 0.9
    effects: {(at driver1 s0): 0.977}
  (walk driver1 s0 s1):
    success: 0.903
    effects: {(at driver1 s0): 0.971, (at driver1 s1): 0.971}
  (walk driver1 s0 s2):
    success: 0.946
    effects: {(at driver1 s0): 0.955, (at driver1 s2): 0.955}
  (walk driver1 s1 p1-0):
    success: 0.958
    effects: {(at driver1 s1): 0.995, (at driver1 p1-0): 0.995}
  (walk driver1 s1 p1-2):
    success: 0.935
    effects: {(at driver1 s1): 0.959, (at driver1 p1-2): 0.959}
  (walk driver1 s1 s0):
    success: 0.986
    effects: {(at driver1 s1): 0.963, (at driver1 s0): 0.963}
  (walk driver1 s1 s1):
    success: 0.907
    effects: {(at driver1 s1): 0.953}
  (walk driver1 s1 s2):
    success: 0.939
    effects: {(at driver1 s1): 0.97, (at driver1 s2): 0.97}
  (walk driver1 s2 p1-0):
    success: 0.936
    effects: {(at driver1 s2): 0.95, (at driver1 p1-0): 0.95}
  (walk driver1 s2 p1-2):
    success: 0.938
    effects: {(at driver1 s2): 0.989, (at driver1 p1-2): 0.989}
  (walk driver1 s2 s0):
    success: 0.981
    effects: {(at driver1 s2): 0.987, (at driver1 s0): 0.987}
  (walk driver1 s2 s1):
    success: 0.902
    effects: {(at driver1 s2): 0.995, (at driver1 s1): 0.995}
  (walk driver1 s2 s2):
    success: 0.961
    effects: {(at driver1 s2): 0.985}
  (walk driver2 p1-0 p1-0):
    success: 0.964
    effects: {(at driver2 p1-0): 0.951}
  (walk driver2 p1-0 p1-2):
    success: 0.977
    effects: {(at driver2 p1-0): 0.989, (at driver2 p1-2): 0.989}
  (walk driver2 p1-0 s0):
    success: 0.972
    effects: {(at driver2 p1-0): 0.974, (at driver2 s0): 0.974}
  (walk driver2 p1-0 s1):
    success: 0.981
    effects: {(at driver2 p1-0): 0.964, (at driver2 s1): 0.964}
  (walk driver2 p1-0 s2):
    success: 0.972
    effects: {(at driver2 p1-0): 0.998, (at driver2 s2): 0.998}
  (walk driver2 p1-2 p1-0):
    success: 0.974
    effects: {(at driver2 p1-2): 0.981, (at driver2 p1-0): 0.981}
  (walk driver2 p1-2 p1-2):
    success: 0.971
    effects: {(at driver2 p1-2): 0.963}
  (walk driver2 p1-2 s0):
    success: 0.938
    effects: {(at driver2 p1-2): 0.956, (at driver2 s0): 0.956}
  (walk driver2 p1-2 s1):
    success: 0.931
    effects: {(at driver2 p1-2): 0.991, (at driver2 s1): 0.991}
  (walk driver2 p1-2 s2):
    success: 0.95
    effects: {(at driver2 p1-2): 0.997, (at driver2 s2): 0.997}
  (walk driver2 s0 p1-0):
    success: 0.981
    effects: {(at driver2 s0): 0.98, (at driver2 p1-0): 0.98}
  (walk driver2 s0 p1-2):
    success: 0.968
    effects: {(at driver2 s0): 0.95, (at driver2 p1-2): 0.95}
  (walk driver2 s0 s0):
    success: 0.963
    effects: {(at driver2 s0): 0.974}
  (walk driver2 s0 s1):
    success: 0.957
    effects: {(at driver2 s0): 0.954, (at driver2 s1): 0.954}
  (walk driver2 s0 s2):
    success: 0.913
    effects: {(at driver2 s0): 0.962, (at driver2 s2): 0.962}
  (walk driver2 s1 p1-0):
    success: 0.945
    effects: {(at driver2 s1): 0.975, (at driver2 p1-0): 0.975}
  (walk driver2 s1 p1-2):
    success: 0.943
    effects: {(at driver2 s1): 0.966, (at driver2 p1-2): 0.966}
  (walk driver2 s1 s0):
    success: 0.978
    effects: {(at driver2 s1): 0.954, (at driver2 s0): 0.954}
  (walk driver2 s1 s1):
    success: 0.932
    effects: {(at driver2 s1): 0.979}
  (walk driver2 s1 s2):
    success: 0.955
    effects: {(at driver2 s1): 0.998, (at driver2 s2): 0.998}
  (walk driver2 s2 p1-0):
    success: 0.963
    effects: {(at driver2 s2): 0.971, (at driver2 p1-0): 0.971}
  (walk driver2 s2 p1-2):
    success: 0.985
    effects: {(at driver2 s2): 0.961, (at driver2 p1-2): 0.961}
  (walk driver2 s2 s0):
    success: 0.983
    effects: {(at driver2 s2): 0.989, (at driver2 s0): 0.989}
  (walk driver2 s2 s1):
    success: 0.917
    effects: {(at driver2 s2): 0.992, (at driver2 s1): 0.992}
  (walk driver2 s2 s2):
    success: 0.977
    effects: {(at driver2 s2): 0.982}
