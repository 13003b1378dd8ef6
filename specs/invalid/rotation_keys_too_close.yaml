# expect: 12:11: error: rotation.through[1].t: this key is only about 1e-100 time units after the one before, below the 1e-60 that the rotation's computations hold in a double (they take 1/h^3 of the spacing h); choose smaller time units
# Rotation keys 1e-100 apart: the spline's basis derivatives go as 1/h^3.
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 1}
rotation:
  through:
    - {t: 0, q: [1, 0, 0, 0]}
    - {t: 1e-100, axis: [1, 0, 0], angle_deg: 90}
    - {t: 1, axis: [0, 1, 0], angle_deg: 90}
