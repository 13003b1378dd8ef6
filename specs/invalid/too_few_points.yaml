# expect: 5:13: error: path.bspline.points: a degree-3 spline needs at least 4 control points, found 3
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1]]
timing:
  constant_speed: {duration: 4}
