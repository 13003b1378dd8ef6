# expect: 5:61: error: timing.fastest.end_speed: the end speed 1.5 cannot be met at s = 5.819838974625091 of the path's 5.819838974625091: the acceleration limits allow at most about 0.6104 there (from the start speed, within the path)
scriptmotion: 1
path: {bspline: {points: [[0,0,0], [1,2,0], [3,3,1], [4,1,2]]}}
timing:
  fastest: {max_speed: 2, max_acceleration: 0.1, end_speed: 1.5}
