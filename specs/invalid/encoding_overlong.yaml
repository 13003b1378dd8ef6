# expect: 3:7: error: the spec is not valid UTF-8: \xc0\xaf is an overlong encoding of U+002F, not allowed in UTF-8 (save the file as UTF-8)
scriptmotion: 1
name: À¯
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 4}
