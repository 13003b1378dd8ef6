# expect: 6:13: error: path.bspline.points: with rotation.follow_path the path's derivative |dC/dx| (x a piece's own variable in [0, 1]) must stay within [1e-100, 1e100] length units, since dK/ds takes 1/|C'|^3, but it reaches about 4.2e+120; choose larger length units
# follow_path takes 1/|C'|^3 for dK/ds: with it the path's |dC/dx| must stay within 1e100.
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1e120, 0, 0], [1e120, 1e120, 0], [0, 1e120, 1e120]]
timing:
  ease_in_out: {duration: 1e50}
rotation:
  follow_path: {up: [0.6, 0, 0.8]}
