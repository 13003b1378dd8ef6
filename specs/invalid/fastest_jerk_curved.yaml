# expect: 5:58: error: timing.fastest.max_jerk: max_jerk is supported only on a straight path (zero curvature everywhere) so far (scriptmotion-spec(5) TIMING)
scriptmotion: 1
path: {bspline: {points: [[0,0,0], [1,2,0], [3,3,1], [4,1,2]]}}
timing:
  fastest: {max_speed: 1, max_acceleration: 2, max_jerk: 10}
