# expect: 2:1: error: missing key 'timing' (the path needs a timing: how far along it the body is at each time)
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
