# expect: 9:30: error: timing.constant_speed.duration: the duration 1e-101 is below the 1e-60 time units a double holds for a timing piece (the jerk takes 1/duration^5, which would overflow); choose smaller time units
# A duration of 1e-101: 1/duration^5 (the jerk) would overflow; the speed and acceleration
# printed inf and NaN before.
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 1e-101}
