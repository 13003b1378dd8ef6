# expect: 8:11: error: timing.repeat: expected an integer from 1 to 1000000000, found 0
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 4}
  repeat: 0
