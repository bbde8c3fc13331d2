facts:
  (handfree): {appear: 0.002, disappear: 0.013}
  (light match0): {appear: 0.002, disappear: 0.019}
  (light match1): {appear: 0.008, disappear: 0.019}
  (light match2): {appear: 0.004, disappear: 0.012}
  (mended fuse0): {appear: 0.009, disappear: 0.002}
  (mended fuse1): {appear: 0.001, disappear: 0.014}
  (mended fuse2): {appear: 0.002, disappear: 0.001}
  (mended fuse3): {appear: 0.004, disappear: 0.005}
  (mended fuse4): {disappear: 0.004}
  (mended fuse5): {appear: 0.009, disappear: 0.019}
  (unused match0): {appear: 0.001, disappear: 0.006}
  (unused match1): {disappear: 0.01}
  (unused match2): {appear: 0.006, disappear: 0.004}
actions:
  (light_match match0):
    success: 0.931
    effects: {(light match0): 0.951, (unused match0): 0.95}
  (light_match match1):
    success: 0.9
    effects: {(light match1): 0.964, (unused match1): 0.958}
  (light_match match2):
    success: 0.942
    effects: {(light match2): 0.986, (unused match2): 0.961}
  (mend_fuse fuse0 match0):
    success: 0.943
    effects: {(handfree): 0.991, (mended fuse0): 0.992}
  (mend_fuse fuse0 match1):
    success: 0.949
    effects: {(handfree): 0.957, (mended fuse0): 0.964}
  (mend_fuse fuse0 match2):
    success: 0.981
    effects: {(handfree): 0.972, (mended fuse0): 0.965}
  (mend_fuse fuse1 match0):
    success: 0.986
    effects: {(handfree): 0.956, (mended fuse1): 0.972}
  (mend_fuse fuse1 match1):
    success: 0.974
    effects: {(handfree): 0.97, (mended fuse1): 0.958}
  (mend_fuse fuse1 match2):
    success: 0.945
    effects: {(handfree): 0.97, (mended fuse1): 0.961}
  (mend_fuse fuse2 match0):
    success: 0.989
    effects: {(handfree): 0.979, (mended fuse2): 0.981}
  (mend_fuse fuse2 match1):
    success: 0.906
    effects: {(handfree): 0.963, (mended fuse2): 0.969}
  (mend_fuse fuse2 match2):
    success: 0.949
    effects: {(handfree): 0.951, (mended fuse2): 0.959}
  (mend_fuse fuse3 match0):
    success: 0.963
    effects: {(handfree): 0.989, (mended fuse3): 0.989}
  (mend_fuse fuse3 match1):
    success: 0.946
    effects: {(handfree): 0.982, (mended fuse3): 0.973}
  (mend_fuse fuse3 match2):
    success: 0.921
    effects: {(handfree): 0.997, (mended fuse3): 0.957}
  (mend_fuse fuse4 match0):
    success: 0.915
    effects: {(handfree): 0.961, (mended fuse4): 0.979}
  (mend_fuse fuse4 match1):
    success: 0.907
    effects: {(handfree): 0.975, (mended fuse4): 0.953}
  (mend_fuse fuse4 match2):
    success: 0.907
    effects: {(handfree): 0.968, (mended fuse4): 0.957}
  (mend_fuse fuse5 match0):
    success: 0.959
    effects: {(handfree): 0.973, (mended fuse5): 0.975}
  (mend_fuse fuse5 match1):
    success: 0.946
    effects: {(handfree): 0.99, (mended fuse5): 0.951}
  (mend_fuse fuse5 match2):
    success: 0.928
    effects: {(handfree): 0.986, (mended fuse5): 0.994}
