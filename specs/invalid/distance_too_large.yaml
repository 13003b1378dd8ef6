# expect: 9:12: error: timing.through: the distance s along the path would reach about 1e+301 length units, above the 1e300 that a double holds with room to spare; choose larger length units
# On a closed path s may be any number, but not above 1e300 (with room for its rates).
scriptmotion: 1
path:
  bspline:
    closed: true
    points: [[0, 0, 0], [4, 0, 0], [4, 4, 0], [0, 4, 1]]
timing:
  through: [[0, 1e301], [1, 1e301]]
