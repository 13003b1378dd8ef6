# expect: 14:27: error: rotation.start_angular_velocity: the angular velocity [1e+200, 0, 0] is above the 1e70 rad per time unit that the rotation's computations hold in a double (its square enters the angular acceleration, which must stay below 1e150); choose smaller time units
# An end angular velocity of 1e200 rad per time unit: its square enters the angular
# acceleration (the solver's residual printed as nan before).
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 1}
rotation:
  through:
    - {t: 0, q: [1, 0, 0, 0]}
    - {t: 1, axis: [1, 0, 0], angle_deg: 90}
  start_angular_velocity: [1e200, 0, 0]
