facts:
  (handfree): {appear: 0.002, disappear: 0.013}
  (light match0): {appear: 0.002, disappear: 0.019}
  (light match1): {appear: 0.008, disappear: 0.019}
  (light match2): {appear: 0.004, disappear: 0.012}
  (light match3): {appear: 0.009, disappear: 0.002}
  (mended fuse0): {appear: 0.001, disappear: 0.014}
  (mended fuse1): {appear: 0.002, disappear: 0.001}
  (mended fuse2): {appear: 0.004, disappear: 0.005}
  (mended fuse3): {disappear: 0.004}
  (mended fuse4): {appear: 0.009, disappear: 0.019}
  (mended fuse5): {appear: 0.001, disappear: 0.006}
  (mended fuse6): {disappear: 0.01}
  (mended fuse7): {appear: 0.006, disappear: 0.004}
  (unused match0): {appear: 0.003}
  (unused match2): {appear: 0.003, disappear: 0.003}
  (unused match3): {appear: 0.005, disappear: 0.014}
actions:
  (light_match match0):
    success: 0.92
    effects: {(light match0): 0.974, (unused match0): 0.991}
  (light_match match1):
    success: 0.976
    effects: {(light match1): 0.977, (unused match1): 0.957}
  (light_match match2):
    success: 0.925
    effects: {(light match2): 0.995, (unused match2): 0.972}
  (light_match match3):
    success: 0.927
    effects: {(light match3): 0.998, (unused match3): 0.956}
  (mend_fuse fuse0 match0):
    success: 0.94
    effects: {(handfree): 0.991, (mended fuse0): 0.97}
  (mend_fuse fuse0 match1):
    success: 0.915
    effects: {(handfree): 0.975, (mended fuse0): 0.97}
  (mend_fuse fuse0 match2):
    success: 0.92
    effects: {(handfree): 0.999, (mended fuse0): 0.979}
  (mend_fuse fuse0 match3):
    success: 0.955
    effects: {(handfree): 0.954, (mended fuse0): 0.963}
  (mend_fuse fuse1 match0):
    success: 0.935
    effects: {(handfree): 0.977, (mended fuse1): 0.951}
  (mend_fuse fuse1 match1):
    success: 0.916
    effects: {(handfree): 0.985, (mended fuse1): 0.989}
  (mend_fuse fuse1 match2):
    success: 0.97
    effects: {(handfree): 0.975, (mended fuse1): 0.982}
  (mend_fuse fuse1 match3):
    success: 0.941
    effects: {(handfree): 0.962, (mended fuse1): 0.997}
  (mend_fuse fuse2 match0):
    success: 0.913
    effects: {(handfree): 0.958, (mended fuse2): 0.961}
  (mend_fuse fuse2 match1):
    success: 0.952
    effects: {(handfree): 0.954, (mended fuse2): 0.975}
  (mend_fuse fuse2 match2):
    success: 0.906
    effects: {(handfree): 0.954, (mended fuse2): 0.968}
  (mend_fuse fuse2 match3):
    success: 0.912
    effects: {(handfree): 0.983, (mended fuse2): 0.973}
  (mend_fuse fuse3 match0):
    success: 0.945
    effects: {(handfree): 0.975, (mended fuse3): 0.99}
  (mend_fuse fuse3 match1):
    success: 0.901
    effects: {(handfree): 0.966, (mended fuse3): 0.986}
  (mend_fuse fuse3 match2):
    success: 0.98
    effects: {(handfree): 0.978, (mended fuse3): 0.974}
  (mend_fuse fuse3 match3):
    success: 0.904
    effects: {(mended fuse3): 0.958}
  (mend_fuse fuse4 match0):
    success: 0.951
    effects: {(handfree): 0.991}
  (mend_fuse fuse4 match1):
    success: 0.984
    effects: {(handfree): 0.954, (mended fuse4): 0.984}
  (mend_fuse fuse4 match2):
    success: 0.975
    effects: {(handfree): 0.972, (mended fuse4): 0.967}
  (mend_fuse fuse4 match3):
    success: 0.932
    effects: {(handfree): 0.966, (mended fuse4): 0.957}
  (mend_fuse fuse5 match0):
    success: 0.936
    effects: {(handfree): 0.954, (mended fuse5): 0.998}
  (mend_fuse fuse5 match1):
    success: 0.973
    effects: {(handfree): 0.962, (mended fuse5): 0.955}
  (mend_fuse fuse5 match2):
    success: 0.962
    effects: {(handfree): 0.964, (mended fuse5): 0.987}
  (mend_fuse fuse5 match3):
    success: 0.944
    effects: {(handfree): 0.956, (mended fuse5): 0.994}
  (mend_fuse fuse6 match0):
    success: 0.976
    effects: {(handfree): 0.954, (mended fuse6): 0.989}
  (mend_fuse fuse6 match1):
    success: 0.937
    effects: {(handfree): 0.998, (mended fuse6): 0.977}
  (mend_fuse fuse6 match2):
    success: 0.987
    effects: {(handfree): 0.968, (mended fuse6): 0.96}
  (mend_fuse fuse6 match3):
    success: 0.938
    effects: {(handfree): 0.972, (mended fuse6): 0.951}
  (mend_fuse fuse7 match0):
    success: 0.979
    effects: {(handfree): 0.952, (mended fuse7): 0.952}
  (mend_fuse fuse7 match1):
    success: 0.937
    effects: {(handfree): 0.991, (mended fuse7): 0.994}
  (mend_fuse fuse7 match2):
    success: 0.918
    effects: {(handfree): 0.978, (mended fuse7): 0.996}
  (mend_fuse fuse7 match3):
    success: 0.94
    effects: {(handfree): 0.952, (mended fuse7): 0.989}
