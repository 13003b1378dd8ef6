# expect: 3:9: error: a control character (\x1b), which YAML does not allow in a file; to put it in a string, write it as the escape "\x1b" in double quotes
scriptmotion: 1
name: ab[31m
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 4}
