# expect: 5:12: error: timing.fastest: the path is too short to slow from the start speed to the end speed within the acceleration and jerk limits
scriptmotion: 1
path: {bspline: {points: [[0,0,0], [0.05,0,0], [0.1,0,0], [0.15,0,0]]}}
timing:
  fastest: {max_speed: 1, max_acceleration: 2, max_jerk: 10, start_speed: 1}
