# expect: 7:25: error: path.bspline.knots[4]: knots 3 and 4 are about 1e-40 apart, outside the [1e-30, 1e30] that a double holds for a knot span (turning the spline into polynomial pieces takes 1/span^degree); scale all the knots up, or space them more evenly
# A knot span of 1e-40: turning the spline into polynomial pieces takes 1/span^degree.
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2], [5, 0, 0]]
    knots: [0, 0, 0, 0, 1e-40, 1, 1, 1, 1]
timing:
  constant_speed: {duration: 1}
