facts:
  (at driver1 p0-1): {appear: 0.002, disappear: 0.013}
  (at driver1 p0-2): {appear: 0.002, disappear: 0.019}
  (at driver1 p1-0): {appear: 0.008, disappear: 0.019}
  (at driver1 p2-1): {appear: 0.004, disappear: 0.012}
  (at driver1 s0): {appear: 0.009, disappear: 0.002}
  (at driver1 s1): {appear: 0.001, disappear: 0.014}
  (at driver1 s2): {appear: 0.002, disappear: 0.001}
  (at driver2 p0-1): {appear: 0.004, disappear: 0.005}
  (at driver2 p0-2): {disappear: 0.004}
  (at driver2 p1-0): {appear: 0.009, disappear: 0.019}
  (at driver2 p2-1): {appear: 0.001, disappear: 0.006}
  (at driver2 s0): {disappear: 0.01}
  (at driver2 s1): {appear: 0.006, disappear: 0.004}
  (at driver2 s2): {appear: 0.003}
  (at package1 p0-2): {appear: 0.003, disappear: 0.003}
  (at package1 p1-0): {appear: 0.005, disappear: 0.014}
  (at package1 p2-1): {appear: 0.002, disappear: 0.01}
  (at package1 s0): {appear: 0.008, disappear: 0.017}
  (at package1 s1): {appear: 0.005, disappear: 0.003}
  (at package1 s2): {appear: 0.003, disappear: 0.018}
  (at package2 p0-1): {appear: 0.004, disappear: 0.006}
  (at package2 p0-2): {appear: 0.01, disappear: 0.002}
  (at package2 p1-0): {appear: 0.004, disappear: 0.016}
  (at package2 p2-1): {appear: 0.004, disappear: 0.003}
  (at package2 s0): {appear: 0.005, disappear: 0.008}
  (at package2 s1): {appear: 0.002, disappear: 0.02}
  (at package2 s2): {appear: 0.006, disappear: 0.012}
  (at package3 p0-1): {appear: 0.001, disappear: 0.005}
  (at package3 p0-2): {appear: 0.004, disappear: 0.011}
  (at package3 p1-0): {disappear: 0.004}
  (at package3 p2-1): {appear: 0.007, disappear: 0.016}
  (at package3 s0): {appear: 0.008, disappear: 0.01}
  (at package3 s1): {appear: 0.006, disappear: 0.009}
  (at package3 s2): {appear: 0.002, disappear: 0.019}
  (at truck1 p0-1): {appear: 0.001, disappear: 0.003}
  (at truck1 p0-2): {appear: 0.002, disappear: 0.012}
  (at truck1 p1-0): {appear: 0.001, disappear: 0.01}
  (at truck1 p2-1): {appear: 0.001, disappear: 0.002}
  (at truck1 s0): {appear: 0.004, disappear: 0.003}
  (at truck1 s1): {appear: 0.007, disappear: 0.009}
  (at truck1 s2): {appear: 0.005, disappear: 0.01}
  (at truck2 p0-1): {appear: 0.008}
  (at truck2 p0-2): {appear: 0.003, disappear: 0.014}
  (at truck2 p1-0): {appear: 0.009, disappear: 0.011}
  (at truck2 p2-1): {appear: 0.005, disappear: 0.001}
  (at truck2 s0): {appear: 0.01, disappear: 0.003}
  (at truck2 s1): {appear: 0.006, disappear: 0.017}
  (at truck2 s2): {appear: 0.01, disappear: 0.019}
  (driving driver1 truck1): {appear: 0.001, disappear: 0.013}
  (driving driver1 truck2): {appear: 0.008, disappear: 0.009}
  (driving driver2 truck1): {appear: 0.003, disappear: 0.007}
  (driving driver2 truck2): {appear: 0.003, disappear: 0.003}
  (empty truck1): {appear: 0.004, disappear: 0.002}
  (empty truck2): {appear: 0.01, disappear: 0.016}
  (in package1 truck1): {appear: 0.002, disappear: 0.002}
  (in package1 truck2): {appear: 0.007, disappear: 0.006}
  (in package2 truck1): {appear: 0.007, disappear: 0.01}
  (in package2 truck2): {appear: 0.001, disappear: 0.018}
  (in package3 truck1): {appear: 0.008, disappear: 0.001}
  (in package3 truck2): {appear: 0.008, disappear: 0.008}
actions:
  (board-truck driver1 truck1 p0-1):
    success: 0.987
    effects: {(at driver1 p0-1): 0.977, (driving driver1 truck1): 0.999, (empty truck1): 0.968}
  (board-truck driver1 truck1 p0-2):
    success: 0.918
    effects: {(at driver1 p0-2): 0.971, (driving driver1 truck1): 0.972, (empty truck1): 0.951}
  (board-truck driver1 truck1 p1-0):
    success: 0.979
    effects: {(at driver1 p1-0): 0.952, (driving driver1 truck1): 0.952, (empty truck1): 0.971}
  (board-truck driver1 truck1 p2-1):
    success: 0.974
    effects: {(at driver1 p2-1): 0.994, (driving driver1 truck1): 0.96, (empty truck1): 0.978}
  (board-truck driver1 truck1 s0):
    success: 0.982
    effects: {(at driver1 s0): 0.972, (driving driver1 truck1): 0.952, (empty truck1): 0.989}
  (board-truck driver1 truck1 s1):
    success: 0.983
    effects: {(at driver1 s1): 0.999, (driving driver1 truck1): 0.974, (empty truck1): 0.966}
  (board-truck driver1 truck1 s2):
    success: 0.97
    effects: {(at driver1 s2): 0.987, (driving driver1 truck1): 0.999, (empty truck1): 0.996}
  (board-truck driver1 truck2 p0-1):
    success: 0.983
    effects: {(at driver1 p0-1): 0.953, (driving driver1 truck2): 0.969, (empty truck2): 0.985}
  (board-truck driver1 truck2 p0-2):
    success: 0.906
    effects: {(at driver1 p0-2): 0.974, (driving driver1 truck2): 0.977, (empty truck2): 0.987}
  (board-truck driver1 truck2 p1-0):
    success: 0.91
    effects: {(at driver1 p1-0): 0.987, (driving driver1 truck2): 0.992, (empty truck2): 0.983}
  (board-truck driver1 truck2 p2-1):
    success: 0.943
    effects: {(at driver1 p2-1): 0.99, (driving driver1 truck2): 0.963, (empty truck2): 0.976}
  (board-truck driver1 truck2 s0):
    success: 0.933
    effects: {(at driver1 s0): 0.971, (driving driver1 truck2): 0.975, (empty truck2): 0.989}
  (board-truck driver1 truck2 s1):
    success: 0.91
    effects: {(at driver1 s1): 0.989, (driving driver1 truck2): 0.974, (empty truck2): 0.998}
  (board-truck driver1 truck2 s2):
    success: 0.902
    effects: {(at driver1 s2): 0.998, (driving driver1 truck2): 0.977, (empty truck2): 0.958}
  (board-truck driver2 truck1 p0-1):
    success: 0.957
    effects: {(at driver2 p0-1): 0.988, (driving driver2 truck1): 0.984, (empty truck1): 0.953}
  (board-truck driver2 truck1 p0-2):
    success: 0.968
    effects: {(at driver2 p0-2): 0.976, (driving driver2 truck1): 0.971, (empty truck1): 0.959}
  (board-truck driver2 truck1 p1-0):
    success: 0.962
    effects: {(at driver2 p1-0): 0.997, (driving driver2 truck1): 0.954, (empty truck1): 0.997}
  (board-truck driver2 truck1 p2-1):
    success: 0.951
    effects: {(at driver2 p2-1): 0.97, (driving driver2 truck1): 0.985, (empty truck1): 0.992}
  (board-truck driver2 truck1 s0):
    success: 0.949
    effects: {(at driver2 s0): 0.965, (driving driver2 truck1): 0.951, (empty truck1): 0.991}
  (board-truck driver2 truck1 s1):
    success: 0.9
    effects: {(at driver2 s1): 0.979, (driving driver2 truck1): 0.968, (empty truck1): 0.953}
  (board-truck driver2 truck1 s2):
    success: 0.907
    effects: {(at driver2 s2): 0.958, (driving driver2 truck1): 0.997, (empty truck1): 0.984}
  (board-truck driver2 truck2 p0-1):
    success: 0.941
    effects: {(at driver2 p0-1): 0.965, (driving driver2 truck2): 0.983, (empty truck2): 0.956}
  (board-truck driver2 truck2 p0-2):
    success: 0.951
    effects: {(at driver2 p0-2): 0.995, (driving driver2 truck2): 0.983, (empty truck2): 0.97}
  (board-truck driver2 truck2 p1-0):
    success: 0.911
    effects: {(at driver2 p1-0): 0.953, (driving driver2 truck2): 0.982, (empty truck2): 0.993}
  (board-truck driver2 truck2 p2-1):
    success: 0.968
    effects: {(at driver2 p2-1): 0.95, (driving driver2 truck2): 0.986, (empty truck2): 0.965}
  (board-truck driver2 truck2 s0):
    success: 0.969
    effects: {(at driver2 s0): 0.985, (driving driver2 truck2): 0.99, (empty truck2): 0.97}
  (board-truck driver2 truck2 s1):
    success: 0.972
    effects: {(at driver2 s1): 0.989, (driving driver2 truck2): 0.994, (empty truck2): 0.961}
  (board-truck driver2 truck2 s2):
    success: 0.958
    effects: {(at driver2 s2): 0.99, (driving driver2 truck2): 0.999, (empty truck2): 0.96}
  (disembark-truck driver1 truck1 p0-1):
    success: 0.927
    effects: {(at driver1 p0-1): 0.974, (driving driver1 truck1): 0.962, (empty truck1): 0.985}
  (disembark-truck driver1 truck1 p0-2):
    success: 0.936
    effects: {(at driver1 p0-2): 0.976, (driving driver1 truck1): 0.992, (empty truck1): 0.961}
  (disembark-truck driver1 truck1 p1-0):
    success: 0.924
    effects: {(at driver1 p1-0): 0.952, (driving driver1 truck1): 0.991, (empty truck1): 0.975}
  (disembark-truck driver1 truck1 p2-1):
    success: 0.926
    effects: {(at driver1 p2-1): 0.963, (driving driver1 truck1): 0.975, (empty truck1): 0.988}
  (disembark-truck driver1 truck1 s0):
    success: 0.989
    effects: {(at driver1 s0): 0.959, (driving driver1 truck1): 0.977, (empty truck1): 0.951}
  (disembark-truck driver1 truck1 s1):
    success: 0.966
    effects: {(at driver1 s1): 0.986, (driving driver1 truck1): 0.988, (empty truck1): 0.974}
  (disembark-truck driver1 truck1 s2):
    success: 0.939
    effects: {(at driver1 s2): 0.958, (driving driver1 truck1): 0.963, (empty truck1): 0.959}
  (disembark-truck driver1 truck2 p0-1):
    success: 0.973
    effects: {(at driver1 p0-1): 0.969, (driving driver1 truck2): 0.958, (empty truck2): 0.961}
  (disembark-truck driver1 truck2 p0-2):
    success: 0.967
    effects: {(at driver1 p0-2): 0.988, (driving driver1 truck2): 0.954, (empty truck2): 0.989}
  (disembark-truck driver1 truck2 p1-0):
    success: 0.94
    effects: {(at driver1 p1-0): 0.969, (driving driver1 truck2): 0.958, (empty truck2): 0.989}
  (disembark-truck driver1 truck2 p2-1):
    success: 0.969
    effects: {(at driver1 p2-1): 0.998, (driving driver1 truck2): 0.967, (empty truck2): 0.975}
  (disembark-truck driver1 truck2 s0):
    success: 0.935
    effects: {(at driver1 s0): 0.983, (driving driver1 truck2): 0.97, (empty truck2): 0.977}
  (disembark-truck driver1 truck2 s1):
    success: 0.918
    effects: {(at driver1 s1): 0.981, (driving driver1 truck2): 0.958, (empty truck2): 0.952}
  (disembark-truck driver1 truck2 s2):
    success: 0.981
    effects: {(at driver1 s2): 0.971, (driving driver1 truck2): 0.956, (empty truck2): 0.978}
  (disembark-truck driver2 truck1 p0-1):
    success: 0.919
    effects: {(at driver2 p0-1): 0.975, (driving driver2 truck1): 0.971, (empty truck1): 0.982}
  (disembark-truck driver2 truck1 p0-2):
    success: 0.926
    effects: {(at driver2 p0-2): 0.967, (driving driver2 truck1): 0.951, (empty truck1): 0.99}
  (disembark-truck driver2 truck1 p1-0):
    success: 0.931
    effects: {(at driver2 p1-0): 0.96, (driving driver2 truck1): 0.983, (empty truck1): 0.98}
  (disembark-truck driver2 truck1 p2-1):
    success: 0.933
    effects: {(at driver2 p2-1): 0.975, (driving driver2 truck1): 0.983, (empty truck1): 0.988}
  (disembark-truck driver2 truck1 s0):
    success: 0.946
    effects: {(at driver2 s0): 0.953, (driving driver2 truck1): 0.991, (empty truck1): 0.984}
  (disembark-truck driver2 truck1 s1):
    success: 0.937
    effects: {(at driver2 s1): 0.997, (driving driver2 truck1): 0.966, (empty truck1): 0.981}
  (disembark-truck driver2 truck1 s2):
    success: 0.936
    effects: {(at driver2 s2): 0.952, (driving driver2 truck1): 0.97, (empty truck1): 0.996}
  (disembark-truck driver2 truck2 p0-1):
    success: 0.974
    effects: {(at driver2 p0-1): 0.973, (driving driver2 truck2): 0.978, (empty truck2): 0.998}
  (disembark-truck driver2 truck2 p0-2):
    success: 0.92
    effects: {(at driver2 p0-2): 0.982, (driving driver2 truck2): 0.98, (empty truck2): 0.991}
  (disembark-truck driver2 truck2 p1-0):
    success: 0.952
    effects: {(at driver2 p1-0): 0.999, (driving driver2 truck2): 0.983, (empty truck2): 0.974}
  (disembark-truck driver2 truck2 p2-1):
    success: 0.988
    effects: {(at driver2 p2-1): 0.953, (driving driver2 truck2): 0.96, (empty truck2): 0.98}
  (disembark-truck driver2 truck2 s0):
    success: 0.93
    effects: {(at driver2 s0): 0.967, (driving driver2 truck2): 0.981, (empty truck2): 0.981}
  (disembark-truck driver2 truck2 s1):
    success: 0.929
    effects: {(at driver2 s1): 0.993, (driving driver2 truck2): 0.991, (empty truck2): 0.983}
  (disembark-truck driver2 truck2 s2):
    success: 0.921
    effects: {(at driver2 s2): 0.984, (driving driver2 truck2): 0.989, (empty truck2): 0.995}
  (drive-truck truck1 p0-1 p0-1 driver1):
    success: 0.937
    effects: {(at truck1 p0-1): 0.957}
  (drive-truck truck1 p0-1 p0-1 driver2):
    success: 0.921
    effects: {(at truck1 p0-1): 0.988}
  (drive-truck truck1 p0-1 p0-2 driver1):
    success: 0.936
    effects: {(at truck1 p0-1): 0.964, (at truck1 p0-2): 0.964}
  (drive-truck truck1 p0-1 p0-2 driver2):
    success: 0.91
    effects: {(at truck1 p0-1): 0.995, (at truck1 p0-2): 0.995}
  (drive-truck truck1 p0-1 p1-0 driver1):
    success: 0.967
    effects: {(at truck1 p0-1): 0.968, (at truck1 p1-0): 0.968}
  (drive-truck truck1 p0-1 p1-0 driver2):
    success: 0.904
    effects: {(at truck1 p0-1): 0.964, (at truck1 p1-0): 0.964}
  (drive-truck truck1 p0-1 p2-1 driver1):
    success: 0.932
    effects: {(at truck1 p0-1): 0.963, (at truck1 p2-1): 0.963}
  (drive-truck truck1 p0-1 p2-1 driver2):
    success: 0.902
    effects: {(at truck1 p0-1): 0.991, (at truck1 p2-1): 0.991}
  (drive-truck truck1 p0-1 s0 driver1):
    success: 0.936
    effects: {(at truck1 p0-1): 0.956, (at truck1 s0): 0.956}
  (drive-truck truck1 p0-1 s0 driver2):
    success: 0.989
    effects: {(at truck1 p0-1): 0.977, (at truck1 s0): 0.977}
  (drive-truck truck1 p0-1 s1 driver1):
    success: 0.97
    effects: {(at truck1 p0-1): 0.951, (at truck1 s1): 0.951}
  (drive-truck truck1 p0-1 s1 driver2):
    success: 0.941
    effects: {(at truck1 p0-1): 0.98, (at truck1 s1): 0.98}
  (drive-truck truck1 p0-1 s2 driver1):
    success: 0.907
    effects: {(at truck1 p0-1): 0.958, (at truck1 s2): 0.958}
  (drive-truck truck1 p0-1 s2 driver2):
    success: 0.962
    effects: {(at truck1 p0-1): 0.97, (at truck1 s2): 0.97}
  (drive-truck truck1 p0-2 p0-1 driver1):
    success: 0.922
    effects: {(at truck1 p0-2): 0.971, (at truck1 p0-1): 0.971}
  (drive-truck truck1 p0-2 p0-1 driver2):
    success: 0.938
    effects: {(at truck1 p0-2): 0.979, (at truck1 p0-1): 0.979}
  (drive-truck truck1 p0-2 p0-2 driver1):
    success: 0.938
    effects: {(at truck1 p0-2): 0.975}
  (drive-truck truck1 p0-2 p0-2 driver2):
    success: 0.922
    effects: {(at truck1 p0-2): 0.994}
  (drive-truck truck1 p0-2 p1-0 driver1):
    success: 0.923
    effects: {(at truck1 p0-2): 0.983, (at truck1 p1-0): 0.983}
  (drive-truck truck1 p0-2 p1-0 driver2):
    success: 0.916
    effects: {(at truck1 p0-2): 0.963, (at truck1 p1-0): 0.963}
  (drive-truck truck1 p0-2 p2-1 driver1):
    success: 0.928
    effects: {(at truck1 p0-2): 0.954, (at truck1 p2-1): 0.954}
  (drive-truck truck1 p0-2 p2-1 driver2):
    success: 0.984
    effects: {(at truck1 p0-2): 0.987, (at truck1 p2-1): 0.987}
  (drive-truck truck1 p0-2 s0 driver1):
    success: 0.907
    effects: {(at truck1 p0-2): 0.992, (at truck1 s0): 0.992}
  (drive-truck truck1 p0-2 s0 driver2):
    success: 0.943
    effects: {(at truck1 p0-2): 0.952, (at truck1 s0): 0.952}
  (drive-truck truck1 p0-2 s1 driver1):
    success: 0.909
    effects: {(at truck1 p0-2): 0.981, (at truck1 s1): 0.981}
  (drive-truck truck1 p0-2 s1 driver2):
    success: 0.939
    effects: {(at truck1 p0-2): 0.975, (at truck1 s1): 0.975}
  (drive-truck truck1 p0-2 s2 driver1):
    success: 0.96
    effects: {(at truck1 p0-2): 0.998, (at truck1 s2): 0.998}
  (drive-truck truck1 p0-2 s2 driver2):
    success: 0.921
    effects: {(at truck1 p0-2): 0.996, (at truck1 s2): 0.996}
  (drive-truck truck1 p1-0 p0-1 driver1):
    success: 0.959
    effects: {(at truck1 p1-0): 0.975, (at truck1 p0-1): 0.975}
  (drive-truck truck1 p1-0 p0-1 driver2):
    success: 0.93
    effects: {(at truck1 p1-0): 0.991, (at truck1 p0-1): 0.991}
  (drive-truck truck1 p1-0 p0-2 driver1):
    success: 0.985
    effects: {(at truck1 p1-0): 0.959, (at truck1 p0-2): 0.959}
  (drive-truck truck1 p1-0 p0-2 driver2):
    success: 0.919
    effects: {(at truck1 p1-0): 0.994, (at truck1 p0-2): 0.994}
  (drive-truck truck1 p1-0 p1-0 driver1):
    success: 0.92
    effects: {(at truck1 p1-0): 0.998}
  (drive-truck truck1 p1-0 p1-0 driver2):
    success: 0.904
    effects: {(at truck1 p1-0): 0.974}
  (drive-truck truck1 p1-0 p2-1 driver1):
    success: 0.963
    effects: {(at truck1 p1-0): 0.956, (at truck1 p2-1): 0.956}
  (drive-truck truck1 p1-0 p2-1 driver2):
    success: 0.973
    effects: {(at truck1 p1-0): 0.996, (at truck1 p2-1): 0.996}
  (drive-truck truck1 p1-0 s0 driver1):
    success: 0.902
    effects: {(at truck1 p1-0): 0.973, (at truck1 s0): 0.973}
  (drive-truck truck1 p1-0 s0 driver2):
    success: 0.93
    effects: {(at truck1 p1-0): 0.977, (at truck1 s0): 0.977}
  (drive-truck truck1 p1-0 s1 driver1):
    success: 0.971
    effects: {(at truck1 p1-0): 0.978, (at truck1 s1): 0.978}
  (drive-truck truck1 p1-0 s1 driver2):
    success: 0.977
    effects: {(at truck1 p1-0): 0.989, (at truck1 s1): 0.989}
  (drive-truck truck1 p1-0 s2 driver1):
    success: 0.907
    effects: {(at truck1 p1-0): 0.996, (at truck1 s2): 0.996}
  (drive-truck truck1 p1-0 s2 driver2):
    success: 0.901
    effects: {(at truck1 p1-0): 0.987, (at truck1 s2): 0.987}
  (drive-truck truck1 p2-1 p0-1 driver1):
    success: 0.901
    effects: {(at truck1 p2-1): 0.958, (at truck1 p0-1): 0.958}
  (drive-truck truck1 p2-1 p0-1 driver2):
    success: 0.918
    effects: {(at truck1 p2-1): 0.95, (at truck1 p0-1): 0.95}
  (drive-truck truck1 p2-1 p0-2 driver1):
    success: 0.987
    effects: {(at truck1 p2-1): 0.995, (at truck1 p0-2): 0.995}
  (drive-truck truck1 p2-1 p0-2 driver2):
    success: 0.976
    effects: {(at truck1 p2-1): 0.971, (at truck1 p0-2): 0.971}
  (drive-truck truck1 p2-1 p1-0 driver1):
    success: 0.953
    effects: {(at truck1 p2-1): 0.987, (at truck1 p1-0): 0.987}
  (drive-truck truck1 p2-1 p1-0 driver2):
    success: 0.917
    effects: {(at truck1 p2-1): 0.978, (at truck1 p1-0): 0.978}
  (drive-truck truck1 p2-1 p2-1 driver1):
    success: 0.932
    effects: {(at truck1 p2-1): 0.954}
  (drive-truck truck1 p2-1 p2-1 driver2):
    success: 0.952
    effects: {(at truck1 p2-1): 0.975}
  (drive-truck truck1 p2-1 s0 driver1):
    success: 0.962
    effects: {(at truck1 p2-1): 0.955, (at truck1 s0): 0.955}
  (drive-truck truck1 p2-1 s0 driver2):
    success: 0.925
    effects: {(at truck1 p2-1): 0.975, (at truck1 s0): 0.975}
  (drive-truck truck1 p2-1 s1 driver1):
    success: 0.902
    effects: {(at truck1 p2-1): 0.964, (at truck1 s1): 0.964}
  (drive-truck truck1 p2-1 s1 driver2):
    success: 0.911
    effects: {(at truck1 p2-1): 0.985, (at truck1 s1): 0.985}
  (drive-truck truck1 p2-1 s2 driver1):
    success: 0.915
    effects: {(at truck1 p2-1): 0.962, (at truck1 s2): 0.962}
  (drive-truck truck1 p2-1 s2 driver2):
    success: 0.94
    effects: {(at truck1 p2-1): 0.963, (at truck1 s2): 0.963}
  (drive-truck truck1 s0 p0-1 driver1):
    success: 0.919
    effects: {(at truck1 s0): 0.959, (at truck1 p0-1): 0.959}
  (drive-truck truck1 s0 p0-1 driver2):
    success: 0.975
    effects: {(at truck1 s0): 0.988, (at truck1 p0-1): 0.988}
  (drive-truck truck1 s0 p0-2 driver1):
    success: 0.979
    effects: {(at truck1 s0): 0.979, (at truck1 p0-2): 0.979}
  (drive-truck truck1 s0 p0-2 driver2):
    success: 0.911
    effects: {(at truck1 s0): 0.971, (at truck1 p0-2): 0.971}
  (drive-truck truck1 s0 p1-0 driver1):
    success: 0.929
    effects: {(at truck1 s0): 0.987, (at truck1 p1-0): 0.987}
  (drive-truck truck1 s0 p1-0 driver2):
    success: 0.973
    effects: {(at truck1 s0): 0.979, (at truck1 p1-0): 0.979}
  (drive-truck truck1 s0 p2-1 driver1):
    success: 0.917
    effects: {(at truck1 s0): 0.963, (at truck1 p2-1): 0.963}
  (drive-truck truck1 s0 p2-1 driver2):
    success: 0.989
    effects: {(at truck1 s0): 0.978, (at truck1 p2-1): 0.978}
  (drive-truck truck1 s0 s0 driver1):
    success: 0.93
    effects: {(at truck1 s0): 0.956}
  (drive-truck truck1 s0 s0 driver2):
    success: 0.901
    effects: {(at truck1 s0): 0.966}
  (drive-truck truck1 s0 s1 driver1):
    success: 0.937
    effects: {(at truck1 s0): 0.962, (at truck1 s1): 0.962}
  (drive-truck truck1 s0 s1 driver2):
    success: 0.924
    effects: {(at truck1 s0): 0.994, (at truck1 s1): 0.994}
  (drive-truck truck1 s0 s2 driver1):
    success: 0.989
    effects: {(at truck1 s0): 0.978, (at truck1 s2): 0.978}
  (drive-truck truck1 s0 s2 driver2):
    success: 0.962
    effects: {(at truck1 s0): 0.999, (at truck1 s2): 0.999}
  (drive-truck truck1 s1 p0-1 driver1):
    success: 0.97
    effects: {(at truck1 s1): 0.952, (at truck1 p0-1): 0.952}
  (drive-truck truck1 s1 p0-1 driver2):
    success: 0.951
    effects: {(at truck1 s1): 0.988, (at truck1 p0-1): 0.988}
  (drive-truck truck1 s1 p0-2 driver1):
    success: 0.905
    effects: {(at truck1 s1): 0.989, (at truck1 p0-2): 0.989}
  (drive-truck truck1 s1 p0-2 driver2):
    success: 0.917
    effects: {(at truck1 s1): 0.986, (at truck1 p0-2): 0.986}
  (drive-truck truck1 s1 p1-0 driver1):
    success: 0.936
    effects: {(at truck1 s1): 0.986, (at truck1 p1-0): 0.986}
  (drive-truck truck1 s1 p1-0 driver2):
    success: 0.986
    effects: {(at truck1 s1): 0.962, (at truck1 p1-0): 0.962}
  (drive-truck truck1 s1 p2-1 driver1):
    success: 0.968
    effects: {(at truck1 s1): 0.973, (at truck1 p2-1): 0.973}
  (drive-truck truck1 s1 p2-1 driver2):
    success: 0.967
    effects: {(at truck1 s1): 0.976, (at truck1 p2-1): 0.976}
  (drive-truck truck1 s1 s0 driver1):
    success: 0.948
    effects: {(at truck1 s1): 0.988, (at truck1 s0): 0.988}
  (drive-truck truck1 s1 s0 driver2):
    success: 0.91
    effects: {(at truck1 s1): 0.965, (at truck1 s0): 0.965}
  (drive-truck truck1 s1 s1 driver1):
    success: 0.92
    effects: {(at truck1 s1): 0.966}
  (drive-truck truck1 s1 s1 driver2):
    success: 0.911
    effects: {(at truck1 s1): 0.961}
  (drive-truck truck1 s1 s2 driver1):
    success: 0.951
    effects: {(at truck1 s1): 0.966, (at truck1 s2): 0.966}
  (drive-truck truck1 s1 s2 driver2):
    success: 0.979
    effects: {(at truck1 s1): 0.982, (at truck1 s2): 0.982}
  (drive-truck truck1 s2 p0-1 driver1):
    success: 0.979
    effects: {(at truck1 s2): 0.988, (at truck1 p0-1): 0.988}
  (drive-truck truck1 s2 p0-1 driver2):
    success: 0.973
    effects: {(at truck1 s2): 0.956, (at truck1 p0-1): 0.956}
  (drive-truck truck1 s2 p0-2 driver1):
    success: 0.978
    effects: {(at truck1 s2): 0.968, (at truck1 p0-2): 0.968}
  (drive-truck truck1 s2 p0-2 driver2):
    success: 0.963
    effects: {(at truck1 s2): 0.989, (at truck1 p0-2): 0.989}
  (drive-truck truck1 s2 p1-0 driver1):
    success: 0.903
    effects: {(at truck1 s2): 0.966, (at truck1 p1-0): 0.966}
  (drive-truck truck1 s2 p1-0 driver2):
    success: 0.949
    effects: {(at truck1 s2): 0.967, (at truck1 p1-0): 0.967}
  (drive-truck truck1 s2 p2-1 driver1):
    success: 0.937
    effects: {(at truck1 s2): 0.989, (at truck1 p2-1): 0.989}
  (drive-truck truck1 s2 p2-1 driver2):
    success: 0.915
    effects: {(at truck1 s2): 0.996, (at truck1 p2-1): 0.996}
  (drive-truck truck1 s2 s0 driver1):
    success: 0.988
    effects: {(at truck1 s2): 0.962, (at truck1 s0): 0.962}
  (drive-truck truck1 s2 s0 driver2):
    success: 0.97
    effects: {(at truck1 s2): 0.99, (at truck1 s0): 0.99}
  (drive-truck truck1 s2 s1 driver1):
    success: 0.932
    effects: {(at truck1 s2): 0.991, (at truck1 s1): 0.991}
  (drive-truck truck1 s2 s1 driver2):
    success: 0.913
    effects: {(at truck1 s2): 0.988, (at truck1 s1): 0.988}
  (drive-truck truck1 s2 s2 driver1):
    success: 0.946
    effects: {(at truck1 s2): 0.956}
  (drive-truck truck1 s2 s2 driver2):
    success: 0.945
    effects: {(at truck1 s2): 0.968}
  (drive-truck truck2 p0-1 p0-1 driver1):
    success: 0.961
    effects: {(at truck2 p0-1): 0.975}
  (drive-truck truck2 p0-1 p0-1 driver2):
    success: 0.982
    effects: {(at truck2 p0-1): 0.967}
  (drive-truck truck2 p0-1 p0-2 driver1):
    success: 0.99
    effects: {(at truck2 p0-1): 0.955, (at truck2 p0-2): 0.955}
  (drive-truck truck2 p0-1 p0-2 driver2):
    success: 0.96
    effects: {(at truck2 p0-1): 0.967, (at truck2 p0-2): 0.967}
  (drive-truck truck2 p0-1 p1-0 driver1):
    success: 0.976
    effects: {(at truck2 p0-1): 0.95, (at truck2 p1-0): 0.95}
  (drive-truck truck2 p0-1 p1-0 driver2):
    success: 0.915
    effects: {(at truck2 p0-1): 0.966, (at truck2 p1-0): 0.966}
  (drive-truck truck2 p0-1 p2-1 driver1):
    success: 0.912
    effects: {(at truck2 p0-1): 0.964, (at truck2 p2-1): 0.964}
  (drive-truck truck2 p0-1 p2-1 driver2):
    success: 0.936
    effects: {(at truck2 p0-1): 0.988, (at truck2 p2-1): 0.988}
  (drive-truck truck2 p0-1 s0 driver1):
    success: 0.932
    effects: {(at truck2 p0-1): 0.968, (at truck2 s0): 0.968}
  (drive-truck truck2 p0-1 s0 driver2):
    success: 0.94
    effects: {(at truck2 p0-1): 0.962, (at truck2 s0): 0.962}
  (drive-truck truck2 p0-1 s1 driver1):
    success: 0.976
    effects: {(at truck2 p0-1): 0.968, (at truck2 s1): 0.968}
  (drive-truck truck2 p0-1 s1 driver2):
    success: 0.938
    effects: {(at truck2 p0-1): 0.967, (at truck2 s1): 0.967}
  (drive-truck truck2 p0-1 s2 driver1):
    success: 0.959
    effects: {(at truck2 p0-1): 0.965, (at truck2 s2): 0.965}
  (drive-truck truck2 p0-1 s2 driver2):
    success: 0.933
    effects: {(at truck2 p0-1): 0.997, (at truck2 s2): 0.997}
  (drive-truck truck2 p0-2 p0-1 driver1):
    success: 0.923
    effects: {(at truck2 p0-2): 0.969, (at truck2 p0-1): 0.969}
  (drive-truck truck2 p0-2 p0-1 driver2):
    success: 0.916
    effects: {(at truck2 p0-2): 0.965, (at truck2 p0-1): 0.965}
  (drive-truck truck2 p0-2 p0-2 driver1):
    success: 0.962
    effects: {(at truck2 p0-2): 0.992}
  (drive-truck truck2 p0-2 p0-2 driver2):
    success: 0.967
    effects: {(at truck2 p0-2): 0.986}
  (drive-truck truck2 p0-2 p1-0 driver1):
    success: 0.988
    effects: {(at truck2 p0-2): 0.985, (at truck2 p1-0): 0.985}
  (drive-truck truck2 p0-2 p1-0 driver2):
    success: 0.924
    effects: {(at truck2 p0-2): 0.951, (at truck2 p1-0): 0.951}
  (drive-truck truck2 p0-2 p2-1 driver1):
    success: 0.979
    effects: {(at truck2 p0-2): 0.99, (at truck2 p2-1): 0.99}
  (drive-truck truck2 p0-2 p2-1 driver2):
    success: 0.9
    effects: {(at truck2 p0-2): 0.977, (at truck2 p2-1): 0.977}
  (drive-truck truck2 p0-2 s0 driver1):
    success: 0.903
    effects: {(at truck2 p0-2): 0.971, (at truck2 s0): 0.971}
  (drive-truck truck2 p0-2 s0 driver2):
    success: 0.946
    effects: {(at truck2 p0-2): 0.955, (at truck2 s0): 0.955}
  (drive-truck truck2 p0-2 s1 driver1):
    success: 0.958
    effects: {(at truck2 p0-2): 0.995, (at truck2 s1): 0.995}
  (drive-truck truck2 p0-2 s1 driver2):
    success: 0.935
    effects: {(at truck2 p0-2): 0.959, (at truck2 s1): 0.959}
  (drive-truck truck2 p0-2 s2 driver1):
    success: 0.986
    effects: {(at truck2 p0-2): 0.963, (at truck2 s2): 0.963}
  (drive-truck truck2 p0-2 s2 driver2):
    success: 0.907
    effects: {(at truck2 p0-2): 0.953, (at truck2 s2): 0.953}
  (drive-truck truck2 p1-0 p0-1 driver1):
    success: 0.939
    effects: {(at truck2 p1-0): 0.97, (at truck2 p0-1): 0.97}
  (drive-truck truck2 p1-0 p0-1 driver2):
    success: 0.936
    effects: {(at truck2 p1-0): 0.95, (at truck2 p0-1): 0.95}
  (drive-truck truck2 p1-0 p0-2 driver1):
    success: 0.938
    effects: {(at truck2 p1-0): 0.989, (at truck2 p0-2): 0.989}
  (drive-truck truck2 p1-0 p0-2 driver2):
    success: 0.981
    effects: {(at truck2 p1-0): 0.987, (at truck2 p0-2): 0.987}
  (drive-truck truck2 p1-0 p1-0 driver1):
    success: 0.902
    effects: {(at truck2 p1-0): 0.995}
  (drive-truck truck2 p1-0 p1-0 driver2):
    success: 0.961
    effects: {(at truck2 p1-0): 0.985}
  (drive-truck truck2 p1-0 p2-1 driver1):
    success: 0.964
    effects: {(at truck2 p1-0): 0.951, (at truck2 p2-1): 0.951}
  (drive-truck truck2 p1-0 p2-1 driver2):
    success: 0.977
    effects: {(at truck2 p1-0): 0.989, (at truck2 p2-1): 0.989}
  (drive-truck truck2 p1-0 s0 driver1):
    success: 0.972
    effects: {(at truck2 p1-0): 0.974, (at truck2 s0): 0.974}
  (drive-truck truck2 p1-0 s0 driver2):
    success: 0.981
    effects: {(at truck2 p1-0): 0.964, (at truck2 s0): 0.964}
  (drive-truck truck2 p1-0 s1 driver1):
    success: 0.972
    effects: {(at truck2 p1-0): 0.998, (at truck2 s1): 0.998}
  (drive-truck truck2 p1-0 s1 driver2):
    success: 0.974
    effects: {(at truck2 p1-0): 0.981, (at truck2 s1): 0.981}
  (drive-truck truck2 p1-0 s2 driver1):
    success: 0.971
    effects: {(at truck2 p1-0): 0.963, (at truck2 s2): 0.963}
  (drive-truck truck2 p1-0 s2 driver2):
    success: 0.938
    effects: {(at truck2 p1-0): 0.956, (at truck2 s2): 0.956}
  (drive-truck truck2 p2-1 p0-1 driver1):
    success: 0.931
    effects: {(at truck2 p2-1): 0.991, (at truck2 p0-1): 0.991}
  (drive-truck truck2 p2-1 p0-1 driver2):
    success: 0.95
    effects: {(at truck2 p2-1): 0.997, (at truck2 p0-1): 0.997}
  (drive-truck truck2 p2-1 p0-2 driver1):
    success: 0.981
    effects: {(at truck2 p2-1): 0.98, (at truck2 p0-2): 0.98}
  (drive-truck truck2 p2-1 p0-2 driver2):
    success: 0.968
    effects: {(at truck2 p2-1): 0.95, (at truck2 p0-2): 0.95}
  (drive-truck truck2 p2-1 p1-0 driver1):
    success: 0.963
    effects: {(at truck2 p2-1): 0.974, (at truck2 p1-0): 0.974}
  (drive-truck truck2 p2-1 p1-0 driver2):
    success: 0.957
    effects: {(at truck2 p2-1): 0.954, (at truck2 p1-0): 0.954}
  (drive-truck truck2 p2-1 p2-1 driver1):
    success: 0.913
    effects: {(at truck2 p2-1): 0.962}
  (drive-truck truck2 p2-1 p2-1 driver2):
    success: 0.945
    effects: {(at truck2 p2-1): 0.975}
  (drive-truck truck2 p2-1 s0 driver1):
    success: 0.943
    effects: {(at truck2 p2-1): 0.966, (at truck2 s0): 0.966}
  (drive-truck truck2 p2-1 s0 driver2):
    success: 0.978
    effects: {(at truck2 p2-1): 0.954, (at truck2 s0): 0.954}
  (drive-truck truck2 p2-1 s1 driver1):
    success: 0.932
    effects: {(at truck2 p2-1): 0.979, (at truck2 s1): 0.979}
  (drive-truck truck2 p2-1 s1 driver2):
    success: 0.955
    effects: {(at truck2 p2-1): 0.998, (at truck2 s1): 0.998}
  (drive-truck truck2 p2-1 s2 driver1):
    success: 0.963
    effects: {(at truck2 p2-1): 0.971, (at truck2 s2): 0.971}
  (drive-truck truck2 p2-1 s2 driver2):
    success: 0.985
    effects: {(at truck2 p2-1): 0.961, (at truck2 s2): 0.961}
  (drive-truck truck2 s0 p0-1 driver1):
    success: 0.983
    effects: {(at truck2 s0): 0.989, (at truck2 p0-1): 0.989}
  (drive-truck truck2 s0 p0-1 driver2):
    success: 0.917
    effects: {(at truck2 s0): 0.992, (at truck2 p0-1): 0.992}
  (drive-truck truck2 s0 p0-2 driver1):
    success: 0.977
    effects: {(at truck2 s0): 0.982, (at truck2 p0-2): 0.982}
  (drive-truck truck2 s0 p0-2 driver2):
    success: 0.924
    effects: {(at truck2 s0): 0.973, (at truck2 p0-2): 0.973}
  (drive-truck truck2 s0 p1-0 driver1):
    success: 0.97
    effects: {(at truck2 s0): 0.974, (at truck2 p1-0): 0.974}
  (drive-truck truck2 s0 p1-0 driver2):
    success: 0.962
    effects: {(at truck2 s0): 0.971, (at truck2 p1-0): 0.971}
  (drive-truck truck2 s0 p2-1 driver1):
    success: 0.958
    effects: {(at truck2 s0): 0.954, (at truck2 p2-1): 0.954}
  (drive-truck truck2 s0 p2-1 driver2):
    success: 0.903
    effects: {(at truck2 s0): 0.982, (at truck2 p2-1): 0.982}
  (drive-truck truck2 s0 s0 driver1):
    success: 0.919
    effects: {(at truck2 s0): 0.951}
  (drive-truck truck2 s0 s0 driver2):
    success: 0.971
    effects: {(at truck2 s0): 0.978}
  (drive-truck truck2 s0 s1 driver1):
    success: 0.972
    effects: {(at truck2 s0): 0.99, (at truck2 s1): 0.99}
  (drive-truck truck2 s0 s1 driver2):
    success: 0.917
    effects: {(at truck2 s0): 0.981, (at truck2 s1): 0.981}
  (drive-truck truck2 s0 s2 driver1):
    success: 0.961
    effects: {(at truck2 s0): 0.992, (at truck2 s2): 0.992}
  (drive-truck truck2 s0 s2 driver2):
    success: 0.972
    effects: {(at truck2 s0): 0.988, (at truck2 s2): 0.988}
  (drive-truck truck2 s1 p0-1 driver1):
    success: 0.977
    effects: {(at truck2 s1): 0.991, (at truck2 p0-1): 0.991}
  (drive-truck truck2 s1 p0-1 driver2):
    success: 0.958
    effects: {(at truck2 s1): 0.971, (at truck2 p0-1): 0.971}
  (drive-truck truck2 s1 p0-2 driver1):
    success: 0.926
    effects: {(at truck2 s1): 0.956, (at truck2 p0-2): 0.956}
  (drive-truck truck2 s1 p0-2 driver2):
    success: 0.907
    effects: {(at truck2 s1): 0.951, (at truck2 p0-2): 0.951}
  (drive-truck truck2 s1 p1-0 driver1):
    success: 0.938
    effects: {(at truck2 s1): 0.99, (at truck2 p1-0): 0.99}
  (drive-truck truck2 s1 p1-0 driver2):
    success: 0.986
    effects: {(at truck2 s1): 0.955, (at truck2 p1-0): 0.955}
  (drive-truck truck2 s1 p2-1 driver1):
    success: 0.986
    effects: {(at truck2 s1): 0.965, (at truck2 p2-1): 0.965}
  (drive-truck truck2 s1 p2-1 driver2):
    success: 0.986
    effects: {(at truck2 s1): 0.975, (at truck2 p2-1): 0.975}
  (drive-truck truck2 s1 s0 driver1):
    success: 0.964
    effects: {(at truck2 s1): 0.959, (at truck2 s0): 0.959}
  (drive-truck truck2 s1 s0 driver2):
    success: 0.921
    effects: {(at truck2 s1): 0.952, (at truck2 s0): 0.952}
  (drive-truck truck2 s1 s1 driver1):
    success: 0.948
    effects: {(at truck2 s1): 0.998}
  (drive-truck truck2 s1 s1 driver2):
    success: 0.947
    effects: {(at truck2 s1): 0.996}
  (drive-truck truck2 s1 s2 driver1):
    success: 0.97
    effects: {(at truck2 s1): 0.992, (at truck2 s2): 0.992}
  (drive-truck truck2 s1 s2 driver2):
    success: 0.984
    effects: {(at truck2 s1): 0.99, (at truck2 s2): 0.99}
  (drive-truck truck2 s2 p0-1 driver1):
    success: 0.939
    effects: {(at truck2 s2): 0.955, (at truck2 p0-1): 0.955}
  (drive-truck truck2 s2 p0-1 driver2):
    success: 0.959
    effects: {(at truck2 s2): 0.974, (at truck2 p0-1): 0.974}
  (drive-truck truck2 s2 p0-2 driver1):
    success: 0.924
    effects: {(at truck2 s2): 0.995, (at truck2 p0-2): 0.995}
  (drive-truck truck2 s2 p0-2 driver2):
    success: 0.914
    effects: {(at truck2 s2): 0.975, (at truck2 p0-2): 0.975}
  (drive-truck truck2 s2 p1-0 driver1):
    success: 0.926
    effects: {(at truck2 s2): 0.969, (at truck2 p1-0): 0.969}
  (drive-truck truck2 s2 p1-0 driver2):
    success: 0.931
    effects: {(at truck2 s2): 0.993, (at truck2 p1-0): 0.993}
  (drive-truck truck2 s2 p2-1 driver1): {success: 0.901}
  (drive-truck truck2 s2 p2-1 driver2):
    success: 0.906
    effects: {(at truck2 s2): 0.994, (at truck2 p2-1): 0.994}
  (drive-truck truck2 s2 s0 driver1):
    success: 0.918
    effects: {(at truck2 s2): 0.966, (at truck2 s0): 0.966}
  (drive-truck truck2 s2 s0 driver2):
    success: 0.958
    effects: {(at truck2 s2): 0.984, (at truck2 s0): 0.984}
  (drive-truck truck2 s2 s1 driver1):
    success: 0.99
    effects: {(at truck2 s2): 0.97, (at truck2 s1): 0.97}
  (drive-truck truck2 s2 s1 driver2):
    success: 0.967
    effects: {(at truck2 s2): 0.953, (at truck2 s1): 0.953}
  (drive-truck truck2 s2 s2 driver1):
    success: 0.91
    effects: {(at truck2 s2): 0.951}
  (drive-truck truck2 s2 s2 driver2):
    success: 0.981
    effects: {(at truck2 s2): 0.995}
  (load-truck package1 truck1 p0-1):
    success: 0.963
    effects: {(at package1 p0-1): 0.996, (in package1 truck1): 0.986}
  (load-truck package1 truck1 p0-2):
    success: 0.963
    effects: {(at package1 p0-2): 0.976, (in package1 truck1): 0.992}
  (load-truck package1 truck1 p1-0):
    success: 0.95
    effects: {(at package1 p1-0): 0.958, (in package1 truck1): 0.965}
  (load-truck package1 truck1 p2-1):
    success: 0.951
    effects: {(at package1 p2-1): 0.976, (in package1 truck1): 0.99}
  (load-truck package1 truck1 s0):
    success: 0.979
    effects: {(at package1 s0): 0.959, (in package1 truck1): 0.975}
  (load-truck package1 truck1 s1):
    success: 0.945
    effects: {(at package1 s1): 0.952, (in package1 truck1): 0.998}
  (load-truck package1 truck1 s2):
    success: 0.928
    effects: {(at package1 s2): 0.998, (in package1 truck1): 0.984}
  (load-truck package1 truck2 p0-1):
    success: 0.981
    effects: {(at package1 p0-1): 0.976, (in package1 truck2): 0.993}
  (load-truck package1 truck2 p0-2):
    success: 0.911
    effects: {(at package1 p0-2): 0.984, (in package1 truck2): 0.978}
  (load-truck package1 truck2 p1-0):
    success: 0.929
    effects: {(at package1 p1-0): 0.976, (in package1 truck2): 0.964}
  (load-truck package1 truck2 p2-1):
    success: 0.968
    effects: {(at package1 p2-1): 0.991, (in package1 truck2): 0.956}
  (load-truck package1 truck2 s0):
    success: 0.966
    effects: {(at package1 s0): 0.976, (in package1 truck2): 0.963}
  (load-truck package1 truck2 s1):
    success: 0.947
    effects: {(at package1 s1): 0.958, (in package1 truck2): 0.981}
  (load-truck package1 truck2 s2):
    success: 0.941
    effects: {(at package1 s2): 0.99, (in package1 truck2): 0.984}
  (load-truck package2 truck1 p0-1):
    success: 0.944
    effects: {(at package2 p0-1): 0.992, (in package2 truck1): 0.993}
  (load-truck package2 truck1 p0-2):
    success: 0.945
    effects: {(at package2 p0-2): 0.967, (in package2 truck1): 0.974}
  (load-truck package2 truck1 p1-0):
    success: 0.944
    effects: {(at package2 p1-0): 0.953, (in package2 truck1): 0.978}
  (load-truck package2 truck1 p2-1):
    success: 0.947
    effects: {(at package2 p2-1): 0.951, (in package2 truck1): 0.96}
  (load-truck package2 truck1 s0):
    success: 0.95
    effects: {(at package2 s0): 0.996, (in package2 truck1): 0.958}
  (load-truck package2 truck1 s1):
    success: 0.918
    effects: {(at package2 s1): 0.985, (in package2 truck1): 0.972}
  (load-truck package2 truck1 s2):
    success: 0.935
    effects: {(at package2 s2): 0.982, (in package2 truck1): 0.99}
  (load-truck package2 truck2 p0-1):
    success: 0.946
    effects: {(at package2 p0-1): 0.986, (in package2 truck2): 0.992}
  (load-truck package2 truck2 p0-2):
    success: 0.988
    effects: {(at package2 p0-2): 0.979, (in package2 truck2): 0.965}
  (load-truck package2 truck2 p1-0):
    success: 0.959
    effects: {(at package2 p1-0): 0.978, (in package2 truck2): 0.983}
  (load-truck package2 truck2 p2-1):
    success: 0.988
    effects: {(at package2 p2-1): 0.954, (in package2 truck2): 0.995}
  (load-truck package2 truck2 s0):
    success: 0.961
    effects: {(at package2 s0): 0.952, (in package2 truck2): 0.985}
  (load-truck package2 truck2 s1):
    success: 0.911
    effects: {(at package2 s1): 0.951, (in package2 truck2): 0.976}
  (load-truck package2 truck2 s2):
    success: 0.963
    effects: {(at package2 s2): 0.95, (in package2 truck2): 0.962}
  (load-truck package3 truck1 p0-1):
    success: 0.935
    effects: {(at package3 p0-1): 0.979, (in package3 truck1): 0.966}
  (load-truck package3 truck1 p0-2):
    success: 0.944
    effects: {(at package3 p0-2): 0.973, (in package3 truck1): 0.973}
  (load-truck package3 truck1 p1-0):
    success: 0.963
    effects: {(at package3 p1-0): 0.992, (in package3 truck1): 0.994}
  (load-truck package3 truck1 p2-1):
    success: 0.961
    effects: {(at package3 p2-1): 0.988, (in package3 truck1): 0.995}
  (load-truck package3 truck1 s0):
    success: 0.938
    effects: {(at package3 s0): 0.977, (in package3 truck1): 0.972}
  (load-truck package3 truck1 s1):
    success: 0.982
    effects: {(at package3 s1): 0.958, (in package3 truck1): 0.989}
  (load-truck package3 truck1 s2):
    success: 0.924
    effects: {(at package3 s2): 0.97, (in package3 truck1): 0.961}
  (load-truck package3 truck2 p0-1):
    success: 0.909
    effects: {(at package3 p0-1): 0.953, (in package3 truck2): 0.987}
  (load-truck package3 truck2 p0-2):
    success: 0.962
    effects: {(at package3 p0-2): 0.975, (in package3 truck2): 0.973}
  (load-truck package3 truck2 p1-0):
    success: 0.952
    effects: {(at package3 p1-0): 0.998, (in package3 truck2): 0.972}
  (load-truck package3 truck2 p2-1):
    success: 0.924
    effects: {(at package3 p2-1): 0.984, (in package3 truck2): 0.999}
  (load-truck package3 truck2 s0):
    success: 0.974
    effects: {(at package3 s0): 0.976, (in package3 truck2): 0.964}
  (load-truck package3 truck2 s1):
    success: 0.933
    effects: {(at package3 s1): 0.992, (in package3 truck2): 0.971}
  (load-truck package3 truck2 s2):
    success: 0.943
    effects: {(at package3 s2): 0.977, (in package3 truck2): 0.958}
  (unload-truck package1 truck1 p0-1):
    success: 0.965
    effects: {(at package1 p0-1): 0.982, (in package1 truck1): 0.959}
  (unload-truck package1 truck1 p0-2):
    success: 0.989
    effects: {(at package1 p0-2): 0.983, (in package1 truck1): 0.967}
  (unload-truck package1 truck1 p1-0):
    success: 0.966
    effects: {(at package1 p1-0): 0.954, (in package1 truck1): 0.953}
  (unload-truck package1 truck1 p2-1):
    success: 0.939
    effects: {(at package1 p2-1): 0.991, (in package1 truck1): 0.996}
  (unload-truck package1 truck1 s0):
    success: 0.979
    effects: {(at package1 s0): 0.963, (in package1 truck1): 0.998}
  (unload-truck package1 truck1 s1):
    success: 0.965
    effects: {(at package1 s1): 0.979, (in package1 truck1): 0.954}
  (unload-truck package1 truck1 s2):
    success: 0.965
    effects: {(at package1 s2): 0.999, (in package1 truck1): 0.995}
  (unload-truck package1 truck2 p0-1):
    success: 0.985
    effects: {(at package1 p0-1): 0.982, (in package1 truck2): 0.951}
  (unload-truck package1 truck2 p0-2):
    success: 0.93
    effects: {(at package1 p0-2): 0.977, (in package1 truck2): 0.978}
  (unload-truck package1 truck2 p1-0):
    success: 0.956
    effects: {(at package1 p1-0): 0.962, (in package1 truck2): 0.971}
  (unload-truck package1 truck2 p2-1):
    success: 0.922
    effects: {(at package1 p2-1): 0.984, (in package1 truck2): 0.952}
  (unload-truck package1 truck2 s0):
    success: 0.959
    effects: {(at package1 s0): 0.972, (in package1 truck2): 0.977}
  (unload-truck package1 truck2 s1):
    success: 0.919
    effects: {(at package1 s1): 0.99, (in package1 truck2): 0.971}
  (unload-truck package1 truck2 s2):
    success: 0.909
    effects: {(at package1 s2): 0.959, (in package1 truck2): 0.969}
  (unload-truck package2 truck1 p0-1):
    success: 0.927
    effects: {(at package2 p0-1): 0.99, (in package2 truck1): 0.974}
  (unload-truck package2 truck1 p0-2):
    success: 0.932
    effects: {(at package2 p0-2): 0.965, (in package2 truck1): 0.991}
  (unload-truck package2 truck1 p1-0):
    success: 0.956
    effects: {(at package2 p1-0): 0.995, (in package2 truck1): 0.972}
  (unload-truck package2 truck1 p2-1):
    success: 0.977
    effects: {(at package2 p2-1): 0.989, (in package2 truck1): 0.987}
  (unload-truck package2 truck1 s0):
    success: 0.921
    effects: {(at package2 s0): 0.951, (in package2 truck1): 0.978}
  (unload-truck package2 truck1 s1):
    success: 0.937
    effects: {(at package2 s1): 0.999, (in package2 truck1): 0.966}
  (unload-truck package2 truck1 s2):
    success: 0.99
    effects: {(at package2 s2): 0.985, (in package2 truck1): 0.996}
  (unload-truck package2 truck2 p0-1):
    success: 0.928
    effects: {(at package2 p0-1): 0.999, (in package2 truck2): 0.976}
  (unload-truck package2 truck2 p0-2):
    success: 0.905
    effects: {(at package2 p0-2): 0.984, (in package2 truck2): 0.966}
  (unload-truck package2 truck2 p1-0):
    success: 0.979
    effects: {(at package2 p1-0): 0.975, (in package2 truck2): 0.971}
  (unload-truck package2 truck2 p2-1):
    success: 0.936
    effects: {(at package2 p2-1): 0.964, (in package2 truck2): 0.996}
  (unload-truck package2 truck2 s0):
    success: 0.954
    effects: {(at package2 s0): 0.98, (in package2 truck2): 0.989}
  (unload-truck package2 truck2 s1):
    success: 0.902
    effects: {(at package2 s1): 0.952, (in package2 truck2): 0.958}
  (unload-truck package2 truck2 s2):
    success: 0.912
    effects: {(at package2 s2): 0.957, (in package2 truck2): 0.969}
  (unload-truck package3 truck1 p0-1):
    success: 0.963
    effects: {(at package3 p0-1): 0.962, (in package3 truck1): 0.958}
  (unload-truck package3 truck1 p0-2):
    success: 0.953
    effects: {(at package3 p0-2): 0.992, (in package3 truck1): 0.976}
  (unload-truck package3 truck1 p1-0):
    success: 0.913
    effects: {(at package3 p1-0): 0.996, (in package3 truck1): 0.999}
  (unload-truck package3 truck1 p2-1):
    success: 0.924
    effects: {(at package3 p2-1): 0.972, (in package3 truck1): 0.959}
  (unload-truck package3 truck1 s0):
    success: 0.902
    effects: {(at package3 s0): 0.973}
  (unload-truck package3 truck1 s1):
    success: 0.947
    effects: {(at package3 s1): 0.954, (in package3 truck1): 0.97}
  (unload-truck package3 truck1 s2):
    success: 0.961
    effects: {(at package3 s2): 0.959, (in package3 truck1): 0.994}
  (unload-truck package3 truck2 p0-1):
    success: 0.969
    effects: {(at package3 p0-1): 0.984, (in package3 truck2): 0.989}
  (unload-truck package3 truck2 p0-2):
    success: 0.952
    effects: {(at package3 p0-2): 0.99, (in package3 truck2): 0.999}
  (unload-truck package3 truck2 p1-0):
    success: 0.98
    effects: {(at package3 p1-0): 0.962, (in package3 truck2): 0.977}
  (unload-truck package3 truck2 p2-1):
    success: 0.987
    effects: {(at package3 p2-1): 0.973, (in package3 truck2): 0.983}
  (unload-truck package3 truck2 s0):
    success: 0.917
    effects: {(at package3 s0): 0.971, (in package3 truck2): 0.964}
  (unload-truck package3 truck2 s1):
    success: 0.919
    effects: {(at package3 s1): 0.972, (in package3 truck2): 0.967}
  (unload-truck package3 truck2 s2):
    success: 0.945
    effects: {(at package3 s2): 0.974, (in package3 truck2): 0.995}
  (walk driver1 p0-1 p0-1):
    success: 0.935
    effects: {(at driver1 p0-1): 0.959}
  (walk driver1 p0-1 p0-2):
    success: 0.92
    effects: {(at driver1 p0-1): 0.955, (at driver1 p0-2): 0.955}
  (walk driver1 p0-1 p1-0):
    success: 0.934
    effects: {(at driver1 p0-1): 0.96, (at driver1 p1-0): 0.96}
  (walk driver1 p0-1 p2-1):
    success: 0.986
    effects: {(at driver1 p0-1): 0.964, (at driver1 p2-1): 0.964}
  (walk driver1 p0-1 s0):
    success: 0.932
    effects: {(at driver1 p0-1): 0.994, (at driver1 s0): 0.994}
  (walk driver1 p0-1 s1):
    success: 0.974
    effects: {(at driver1 p0-1): 0.969, (at driver1 s1): 0.969}
  (walk driver1 p0-1 s2):
    success: 0.91
    effects: {(at driver1 p0-1): 0.981, (at driver1 s2): 0.981}
  (walk driver1 p0-2 p0-1):
    success: 0.911
    effects: {(at driver1 p0-2): 0.982, (at driver1 p0-1): 0.982}
  (walk driver1 p0-2 p0-2):
    success: 0.987
    effects: {(at driver1 p0-2): 0.958}
  (walk driver1 p0-2 p1-0):
    success: 0.941
    effects: {(at driver1 p0-2): 0.955, (at driver1 p1-0): 0.955}
  (walk driver1 p0-2 p2-1):
    success: 0.938
    effects: {(at driver1 p0-2): 0.965, (at driver1 p2-1): 0.965}
  (walk driver1 p0-2 s0):
    success: 0.929
    effects: {(at driver1 p0-2): 0.968, (at driver1 s0): 0.968}
  (walk driver1 p0-2 s1):
    success: 0.974
    effects: {(at driver1 p0-2): 0.952, (at driver1 s1): 0.952}
  (walk driver1 p0-2 s2):
    success: 0.982
    effects: {(at driver1 p0-2): 0.983, (at driver1 s2): 0.983}
  (walk driver1 p1-0 p0-1):
    success: 0.906
    effects: {(at driver1 p1-0): 0.971, (at driver1 p0-1): 0.971}
  (walk driver1 p1-0 p0-2):
    success: 0.947
    effects: {(at driver1 p1-0): 0.983, (at driver1 p0-2): 0.983}
  (walk driver1 p1-0 p1-0):
    success: 0.955
    effects: {(at driver1 p1-0): 0.958}
  (walk driver1 p1-0 p2-1):
    success: 0.937
    effects: {(at driver1 p1-0): 0.999, (at driver1 p2-1): 0.999}
  (walk driver1 p1-0 s0):
    success: 0.92
    effects: {(at driver1 p1-0): 0.98, (at driver1 s0): 0.98}
  (walk driver1 p1-0 s1):
    success: 0.973
    effects: {(at driver1 p1-0): 0.996, (at driver1 s1): 0.996}
  (walk driver1 p1-0 s2):
    success: 0.94
    effects: {(at driver1 p1-0): 0.988, (at driver1 s2): 0.988}
  (walk driver1 p2-1 p0-1):
    success: 0.91
    effects: {(at driver1 p2-1): 0.963, (at driver1 p0-1): 0.963}
  (walk driver1 p2-1 p0-2):
    success: 0.903
    effects: {(at driver1 p2-1): 0.961, (at driver1 p0-2): 0.961}
  (walk driver1 p2-1 p1-0):
    success: 0.94
    effects: {(at driver1 p2-1): 0.984, (at driver1 p1-0): 0.984}
  (walk driver1 p2-1 p2-1):
    success: 0.977
    effects: {(at driver1 p2-1): 0.961}
  (walk driver1 p2-1 s0):
    success: 0.913
    effects: {(at driver1 p2-1): 0.973, (at driver1 s0): 0.973}
  (walk driver1 p2-1 s1):
    success: 0.925
    effects: {(at driver1 p2-1): 0.997, (at driver1 s1): 0.997}
  (walk driver1 p2-1 s2):
    success: 0.967
    effects: {(at driver1 p2-1): 0.97, (at driver1 s2): 0.97}
  (walk driver1 s0 p0-1):
    success: 0.937
    effects: {(at driver1 s0): 0.989, (at driver1 p0-1): 0.989}
  (walk driver1 s0 p0-2):
    success: 0.983
    effects: {(at driver1 s0): 0.977, (at driver1 p0-2): 0.977}
  (walk driver1 s0 p1-0):
    success: 0.921
    effects: {(at driver1 s0): 0.955, (at driver1 p1-0): 0.955}
  (walk driver1 s0 p2-1):
    success: 0.966
    effects: {(at driver1 s0): 0.994, (at driver1 p2-1): 0.994}
  (walk driver1 s0 s0):
    success: 0.921
    effects: {(at driver1 s0): 0.967}
  (walk driver1 s0 s1):
    success: 0.963
    effects: {(at driver1 s0): 0.989, (at driver1 s1): 0.989}
  (walk driver1 s0 s2):
    success: 0.949
    effects: {(at driver1 s0): 0.989, (at driver1 s2): 0.989}
  (walk driver1 s1 p0-1):
    success: 0.952
    effects: {(at driver1 s1): 0.955, (at driver1 p0-1): 0.955}
  (walk driver1 s1 p0-2):
    success: 0.929
    effects: {(at driver1 s1): 0.956, (at driver1 p0-2): 0.956}
  (walk driver1 s1 p1-0):
    success: 0.937
    effects: {(at driver1 s1): 0.999, (at driver1 p1-0): 0.999}
  (walk driver1 s1 p2-1):
    success: 0.916
    effects: {(at driver1 s1): 0.995, (at driver1 p2-1): 0.995}
  (walk driver1 s1 s0):
    success: 0.919
    effects: {(at driver1 s1): 0.976, (at driver1 s0): 0.976}
  (walk driver1 s1 s1):
    success: 0.922
    effects: {(at driver1 s1): 0.991}
  (walk driver1 s1 s2):
    success: 0.976
    effects: {(at driver1 s1): 0.956, (at driver1 s2): 0.956}
  (walk driver1 s2 p0-1):
    success: 0.982
    effects: {(at driver1 s2): 0.997, (at driver1 p0-1): 0.997}
  (walk driver1 s2 p0-2):
    success: 0.979
    effects: {(at driver1 s2): 0.958, (at driver1 p0-2): 0.958}
  (walk driver1 s2 p1-0):
    success: 0.979
    effects: {(at driver1 s2): 0.978, (at driver1 p1-0): 0.978}
  (walk driver1 s2 p2-1):
    success: 0.948
    effects: {(at driver1 s2): 0.954, (at driver1 p2-1): 0.954}
  (walk driver1 s2 s0):
    success: 0.921
    effects: {(at driver1 s2): 0.982, (at driver1 s0): 0.982}
  (walk driver1 s2 s1):
    success: 0.907
    effects: {(at driver1 s2): 0.968, (at driver1 s1): 0.968}
  (walk driver1 s2 s2):
    success: 0.971
    effects: {(at driver1 s2): 0.975}
  (walk driver2 p0-1 p0-1):
    success: 0.961
    effects: {(at driver2 p0-1): 0.993}
  (walk driver2 p0-1 p0-2):
    success: 0.939
    effects: {(at driver2 p0-1): 0.976, (at driver2 p0-2): 0.976}
  (walk driver2 p0-1 p1-0):
    success: 0.952
    effects: {(at driver2 p0-1): 0.966, (at driver2 p1-0): 0.966}
  (walk driver2 p0-1 p2-1):
    success: 0.957
    effects: {(at driver2 p0-1): 0.981, (at driver2 p2-1): 0.981}
  (walk driver2 p0-1 s0):
    success: 0.921
    effects: {(at driver2 p0-1): 0.973, (at driver2 s0): 0.973}
  (walk driver2 p0-1 s1):
    success: 0.909
    effects: {(at driver2 p0-1): 0.984, (at driver2 s1): 0.984}
  (walk driver2 p0-1 s2):
    success: 0.967
    effects: {(at driver2 p0-1): 0.952, (at driver2 s2): 0.952}
  (walk driver2 p0-2 p0-1):
    success: 0.958
    effects: {(at driver2 p0-2): 0.986, (at driver2 p0-1): 0.986}
  (walk driver2 p0-2 p0-2):
    success: 0.921
    effects: {(at driver2 p0-2): 0.968}
  (walk driver2 p0-2 p1-0):
    success: 0.97
    effects: {(at driver2 p0-2): 0.992, (at driver2 p1-0): 0.992}
  (walk driver2 p0-2 p2-1):
    success: 0.927
    effects: {(at driver2 p0-2): 0.998, (at driver2 p2-1): 0.998}
  (walk driver2 p0-2 s0):
    success: 0.942
    effects: {(at driver2 p0-2): 0.952, (at driver2 s0): 0.952}
  (walk driver2 p0-2 s1):
    success: 0.972
    effects: {(at driver2 p0-2): 0.956, (at driver2 s1): 0.956}
  (walk driver2 p0-2 s2):
    success: 0.904
    effects: {(at driver2 p0-2): 0.999, (at driver2 s2): 0.999}
  (walk driver2 p1-0 p0-1):
    success: 0.976
    effects: {(at driver2 p1-0): 0.974, (at driver2 p0-1): 0.974}
  (walk driver2 p1-0 p0-2):
    success: 0.974
    effects: {(at driver2 p1-0): 0.961, (at driver2 p0-2): 0.961}
  (walk driver2 p1-0 p1-0):
    success: 0.925
    effects: {(at driver2 p1-0): 0.969}
  (walk driver2 p1-0 p2-1):
    success: 0.921
    effects: {(at driver2 p1-0): 0.956, (at driver2 p2-1): 0.956}
  (walk driver2 p1-0 s0):
    success: 0.957
    effects: {(at driver2 p1-0): 0.999, (at driver2 s0): 0.999}
  (walk driver2 p1-0 s1):
    success: 0.905
    effects: {(at driver2 p1-0): 0.972, (at driver2 s1): 0.972}
  (walk driver2 p1-0 s2):
    success: 0.919
    effects: {(at driver2 p1-0): 0.978, (at driver2 s2): 0.978}
  (walk driver2 p2-1 p0-1):
    success: 0.932
    effects: {(at driver2 p2-1): 0.967, (at driver2 p0-1): 0.967}
  (walk driver2 p2-1 p0-2):
    success: 0.939
    effects: {(at driver2 p2-1): 0.963, (at driver2 p0-2): 0.963}
  (walk driver2 p2-1 p1-0):
    success: 0.947
    effects: {(at driver2 p2-1): 0.989, (at driver2 p1-0): 0.989}
  (walk driver2 p2-1 p2-1):
    success: 0.911
    effects: {(at driver2 p2-1): 0.95}
  (walk driver2 p2-1 s0):
    success: 0.953
    effects: {(at driver2 p2-1): 0.971, (at driver2 s0): 0.971}
  (walk driver2 p2-1 s1):
    success: 0.934
    effects: {(at driver2 p2-1): 0.99, (at driver2 s1): 0.99}
  (walk driver2 p2-1 s2):
    success: 0.929
    effects: {(at driver2 p2-1): 0.964, (at driver2 s2): 0.964}
  (walk driver2 s0 p0-1):
    success: 0.989
    effects: {(at driver2 s0): 0.999, (at driver2 p0-1): 0.999}
  (walk driver2 s0 p0-2):
    success: 0.914
    effects: {(at driver2 s0): 0.993, (at driver2 p0-2): 0.993}
  (walk driver2 s0 p1-0):
    success: 0.911
    effects: {(at driver2 s0): 0.981, (at driver2 p1-0): 0.981}
  (walk driver2 s0 p2-1):
    success: 0.906
    effects: {(at driver2 s0): 0.963, (at driver2 p2-1): 0.963}
  (walk driver2 s0 s0):
    success: 0.97
    effects: {(at driver2 s0): 0.951}
  (walk driver2 s0 s1):
    success: 0.957
    effects: {(at driver2 s0): 0.976, (at driver2 s1): 0.976}
  (walk driver2 s0 s2):
    success: 0.942
    effects: {(at driver2 s0): 0.957, (at driver2 s2): 0.957}
  (walk driver2 s1 p0-1):
    success: 0.933
    effects: {(at driver2 s1): 0.984, (at driver2 p0-1): 0.984}
  (walk driver2 s1 p0-2):
    success: 0.912
    effects: {(at driver2 s1): 0.956, (at driver2 p0-2): 0.956}
  (walk driver2 s1 p1-0):
    success: 0.908
    effects: {(at driver2 s1): 0.972, (at driver2 p1-0): 0.972}
  (walk driver2 s1 p2-1):
    success: 0.928
    effects: {(at driver2 s1): 0.972, (at driver2 p2-1): 0.972}
  (walk driver2 s1 s0):
    success: 0.966
    effects: {(at driver2 s1): 0.96, (at driver2 s0): 0.96}
  (walk driver2 s1 s1):
    success: 0.931
    effects: {(at driver2 s1): 0.992}
  (walk driver2 s1 s2):
    success: 0.967
    effects: {(at driver2 s1): 0.97, (at driver2 s2): 0.97}
  (walk driver2 s2 p0-1):
    success: 0.979
    effects: {(at driver2 s2): 0.982, (at driver2 p0-1): 0.982}
  (walk driver2 s2 p0-2):
    success: 0.95
    effects: {(at driver2 s2): 0.973, (at driver2 p0-2): 0.973}
  (walk driver2 s2 p1-0):
    success: 0.945
    effects: {(at driver2 s2): 0.996, (at driver2 p1-0): 0.996}
  (walk driver2 s2 p2-1): {success: 0.932}
  (walk driver2 s2 s0):
    success: 0.983
    effects: {(at driver2 s2): 0.961, (at driver2 s0): 0.961}
  (walk driver2 s2 s1):
    success: 0.973
    effects: {(at driver2 s2): 0.974, (at driver2 s1): 0.974}
  (walk driver2 s2 s2):
    success: 0.915
    effects: {(at driver2 s2): 0.966}
