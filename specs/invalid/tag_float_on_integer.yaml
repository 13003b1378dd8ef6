# expect: 5:13: error: path.bspline.degree: expected an integer, found '3' (tagged !!float)
scriptmotion: 1
path:
  bspline:
    degree: !!float 3
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 4}
