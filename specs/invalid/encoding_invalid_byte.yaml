# expect: 3:11: error: the spec is not valid UTF-8: byte \xff never appears in UTF-8 (save the file as UTF-8)
scriptmotion: 1
name: trayÿ
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 4}
