# expect: 5:13: error: path.bspline.degree: degree 7 is not supported: degrees 2, 3, 4 and 5 are
scriptmotion: 1
path:
  bspline:
    degree: 7
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2], [5, 0, 0], [6, 1, 0], [7, 2, 0], [8, 0, 0]]
timing:
  constant_speed: {duration: 4}
