# expect: 8:16: error: bodies.camera.rotation.look_at: the target comes within 1e-09 of the body (1e-9 of the largest distance from the origin in the range) at t = 1 (body at [0, 0, 0], target at [0, 0, 0]): there is no direction to aim at; keep the target away from the body
# The subject stands on the camera's track: at t = 1 the camera is on it and has no direction to aim.
scriptmotion: 1
bodies:
  camera:
    keys: [{t: 0, p: [-1, 0, 0]}, {t: 2, p: [1, 0, 0]}]
    rotation:
      look_at: {body: subject}
  subject:
    path: {through: [[0, 0, 0], [0, 0.5, 0]]}
    timing: {ease_in_out: {start: 1, duration: 1}}
