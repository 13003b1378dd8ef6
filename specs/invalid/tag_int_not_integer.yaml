# expect: 7:40: error: timing.constant_speed.duration: the tag !!int does not fit '4.5': !!int is for an integer (such as 4, -7, 0x1f or 0o17)
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {start: 0, duration: !!int 4.5}
