# expect: 10:16: error: rotation.follow_path: the path's tangent comes within 1e-6 rad of the up direction [0, 0, 1] (or its opposite) at t = 1.4994533867947042 (s = 1.9393612111792853, position [0.9999999996464467, 0, 1.4989393398282251]): the follow_path frame is undefined where the tangent is parallel to up; choose another 'up' or keep the path off that direction
# The path's tangent points straight up (along z) halfway, where follow_path's roll is undefined.
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [2, 0, 1], [0, 0, 2], [2, 0, 3]]
timing:
  ease_in_out: {duration: 3}
rotation:
  follow_path: {forward: [1, 0, 0], up: [0, 0, 1]}
