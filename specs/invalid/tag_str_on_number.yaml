# expect: 7:40: error: timing.constant_speed.duration: expected a number, found the string "4" (tagged !!str)
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {start: 0, duration: !!str 4}
