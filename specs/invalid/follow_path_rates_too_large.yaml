# expect: 9:27: error: timing.ease_in_out.duration: the follow_path frame's angular acceleration could reach about 6.7e+154 rad per time unit squared, above the 1e150 whose square a double holds; choose smaller time units or widen the path's bends
# A near cusp (|C'| down to 1e-10 of its largest) crossed in 1e-49: the follow_path frame
# turns fastest there, as |K|^2 S'^2.
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 1, 0], [0, 1, 0], [1, 0, 1e-10]]
timing:
  ease_in_out: {duration: 1e-49}
rotation:
  follow_path: {up: [0.6, 0, 0.8]}
