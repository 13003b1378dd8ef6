# expect: 3:9: error: the spec is not valid UTF-8: byte \x80 is a UTF-8 continuation byte with no lead byte before it (save the file as UTF-8)
scriptmotion: 1
name: ab€
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 4}
