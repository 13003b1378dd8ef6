# expect: 8:5: error: timing.bspline: time must increase strictly along the velocity spline, but dt/dv = -3 at v = 0.5 (t = 0.5): make the t values of the control points strictly increasing
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  bspline:
    points: [[0, 0], [3, 1], [-2, 2], [1, 3]]
