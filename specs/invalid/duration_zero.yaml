# expect: 7:37: error: timing.ease_in_out.duration: duration must be > 0, found 0
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  ease_in_out: {start: 1, duration: 0}
