# expect: 10:16: error: bodies.camera.rotation.look_at: the direction to the target comes within 1e-6 rad of the up direction [0, 0, 1] (or its opposite) at t = 0.9999967500008126 (body at [-3.2499991874379575e-06, 0, 0], target at [0, 0, 3.2499991875002032]): the look_at frame is undefined where the aim is parallel to up; choose another 'up' or keep the target off that direction
# The camera passes straight below the lamp at t = 1: the aim is parallel to up, so its roll is undefined.
scriptmotion: 1
bodies:
  lamp:
    keys: [{t: 0, p: [0, 0, 3]}, {t: 2, p: [0, 0, 3.5]}]
  camera:
    keys: [{t: 0, p: [-1, 0, 0]}, {t: 2, p: [1, 0, 0]}]
    rotation:
      look_at: {body: lamp, forward: [0, 0, -1], up: [0, 0, 1]}
