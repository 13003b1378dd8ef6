# expect: 6:12: error: path.bspline.knots: expected 8 knots (control points + degree + 1), found 7
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
    knots: [0, 0, 0, 0, 1, 1, 1]
timing:
  constant_speed: {duration: 4}
