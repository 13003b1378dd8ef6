# expect: 9:30: error: timing.constant_speed.duration: the duration 1e+306 is above the 1e60 time units a double holds for a timing piece (the jerk takes 1/duration^5, which would underflow); choose larger time units
# 1000 laps of 1e306 would end at 1e309, beyond a double: the lap itself is out of range.
scriptmotion: 1
path:
  bspline:
    closed: true
    points: [[0, 0, 0], [4, 0, 0], [4, 4, 0], [0, 4, 1]]
timing:
  constant_speed: {duration: 1e306}
  repeat: 1000
