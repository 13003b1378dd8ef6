# expect: 3:8: error: the spec is not valid UTF-8: \xed\xa0\x80 encodes U+D800, a UTF-16 surrogate, not allowed in UTF-8 (save the file as UTF-8)
scriptmotion: 1
name: "í €"
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 4}
