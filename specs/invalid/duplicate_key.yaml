# expect: 8:1: error: duplicate key 'timing' (first given at line 7)
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 4}
timing:
  ease_in_out: {duration: 4}
