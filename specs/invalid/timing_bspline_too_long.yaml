# expect: 9:5: error: timing.bspline: the velocity spline's piece on v in [0, 1] runs at dt/dx up to about 3e+100 time units (x the piece's own variable in [0, 1]), above the 1e60 a double holds for a timing piece (the jerk takes 1/(dt/dx)^5, which would underflow); choose larger time units
# Velocity-spline control points 1e100 apart in t: dt/dx far above 1e60.
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  bspline:
    points: [[0, 0], [1e100, 0.3], [2e100, 0.7], [3e100, 1]]
  distance: fraction
