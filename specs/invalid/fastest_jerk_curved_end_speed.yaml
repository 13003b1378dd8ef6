# expect: 5:73: error: timing.fastest.end_speed: max_jerk on a curved path is solved rest to rest only so far (a time scaling of the whole motion would change the end speeds; scriptmotion-spec(5) TIMING): remove the end speed or max_jerk
scriptmotion: 1
path: {bspline: {points: [[0,0,0], [1,2,0], [3,3,1], [4,1,2]]}}
timing:
  fastest: {max_speed: 1, max_acceleration: 2, max_jerk: 10, end_speed: 0.5}
