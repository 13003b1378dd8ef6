# expect: 8:13: error: timing.distance: 'distance' is not allowed with constant_speed or ease_in_out: they always cover the whole path
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 4}
  distance: fraction
