# expect: 5:5: error: path.bspline: unknown key 'pionts', did you mean 'points'? (expected one of: degree, points, knots, closed)
scriptmotion: 1
path:
  bspline:
    pionts: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 4}
