# expect: 8:16: error: timing.ease_in_out: 'constant_speed' and 'ease_in_out' are alternatives: give only one
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 4}
  ease_in_out: {duration: 4}
