# expect: 7:25: error: path.bspline.points[1]: the point [1e+200, 0, 0] lies more than 1e150 length units from the origin, beyond what the path's computations hold in a double (they square its derivatives); choose larger units
# A point 1e200 from the origin: its derivatives' squares would overflow (and the basis sums
# around it lose every digit of a small shape). Not a zero-length path.
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1e200, 0, 0], [1e200, 1e200, 0], [0, 1e200, 1e200]]
timing:
  constant_speed: {duration: 1}
