# expect: 8:40: error: timing.ease_in_out.duration: the duration 1e-13 is lost against the start time 3600: start + duration rounds to start in double precision, which resolves only 4.547473508864641e-13 there; make the duration longer or the start nearer 0
# 3600 + 1e-13 rounds to 3600: the motion would last no time at all.
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  ease_in_out: {start: 3600, duration: 1e-13}
