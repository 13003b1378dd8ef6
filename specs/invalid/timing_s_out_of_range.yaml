# expect: 8:5: error: timing.bspline: s = 6.9838067695501085 at t = 3 leaves the path, whose length is 5.819838974625091 (s must stay within [0, length])
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  bspline:
    points: [[0, 0], [1, 0.5], [2, 1], [3, 1.2]]
  distance: fraction
