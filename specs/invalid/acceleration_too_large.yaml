# expect: 8:30: error: timing.constant_speed.duration: the acceleration could reach about 4.6e+161 length units per time unit squared (S'' up to 0, |K| S'^2 on the path's bends up to about 4.6e+161), above the 1e150 whose square a double holds; choose larger length units or smaller time units
# A bend 1e100 across crossed in 1e-30: |K| S'^2 of about 1e160.
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1e100, 0, 0], [1e100, 1e100, 0], [0, 1e100, 1e100]]
timing:
  constant_speed: {duration: 1e-30}
