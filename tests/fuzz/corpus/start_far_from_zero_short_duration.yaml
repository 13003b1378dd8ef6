scriptmotion: 1
path: {bspline: {points: [[0, 0, 0], [1, 0, 0], [2, 1, 0], [3, 0, 0]]}}
timing: {ease_in_out: {start: 1000000, duration: 0.000001}}
