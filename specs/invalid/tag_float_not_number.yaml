# expect: 7:40: error: timing.constant_speed.duration: the tag !!float does not fit 'abc': !!float is for a number (such as 4.5, 1e-3 or 4)
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {start: 0, duration: !!float abc}
