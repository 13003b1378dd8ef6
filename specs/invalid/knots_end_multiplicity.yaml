# expect: 6:13: error: path.bspline.knots[0]: end knot 0 has multiplicity 5, at most degree + 1 = 4 is allowed
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2], [5, 0, 0]]
    knots: [0, 0, 0, 0, 0, 1, 1, 1, 1]
timing:
  constant_speed: {duration: 4}
