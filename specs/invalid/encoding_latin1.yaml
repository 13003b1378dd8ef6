# expect: 3:10: error: the spec is not valid UTF-8: \xe9 is the start of a UTF-8 sequence cut short (save the file as UTF-8)
scriptmotion: 1
name: René
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 4}
