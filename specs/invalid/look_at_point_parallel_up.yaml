# expect: 6:12: error: rotation.look_at: the direction to the target comes within 1e-6 rad of the up direction [0, 0, 1] (or its opposite) at t = 0.999998 (body at [-1.999999999946489e-06, 0, 0], target at [0, 0, 2]): the look_at frame is undefined where the aim is parallel to up; choose another 'up' or keep the target off that direction
# A single body looking at a point straight above its path at t = 1 (forward along x, up z).
scriptmotion: 1
keys: [{t: 0, p: [-1, 0, 0]}, {t: 2, p: [1, 0, 0]}]
rotation:
  look_at: {point: [0, 0, 2]}
