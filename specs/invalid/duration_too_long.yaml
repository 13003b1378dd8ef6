# expect: 8:27: error: timing.ease_in_out.duration: the duration 1e+300 is above the 1e60 time units a double holds for a timing piece (the jerk takes 1/duration^5, which would underflow); choose larger time units
# A duration of 1e300: 1/duration^5 would underflow, and 1/duration^3 (the acceleration) too.
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  ease_in_out: {duration: 1e300}
