# expect: 7:30: error: timing.constant_speed.duration: the number 1e999 does not fit in a double
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 1e999}
