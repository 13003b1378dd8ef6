# expect: 6:28: error: path.bspline.knots[5]: knots must not decrease: 1 is less than the previous 2
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2], [5, 0, 0]]
    knots: [0, 0, 0, 0, 2, 1, 1, 1, 1]
timing:
  constant_speed: {duration: 4}
