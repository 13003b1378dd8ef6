# expect: 7:19: error: timing.constant_speed: missing key 'duration' (the time the motion takes, > 0)
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {start: 1}
