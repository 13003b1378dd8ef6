# expect: 5:35: error: path.through[2]: point 2 is too close to point 1 for the path's breakpoints: u_2 = u_1 + |p_2 - p_1|^alpha rounds to u_1 = 1 in double precision; move the points apart or use parameterization: uniform
# Chord breakpoints: u2 = u1 + 1e-17 rounds to u1 = 1, and the cubic would divide by zero.
scriptmotion: 1
path:
  through: [[0, 0, 0], [1, 0, 0], [1, 1e-17, 0], [2, 0, 1]]
  parameterization: chord
timing:
  constant_speed: {duration: 1}
