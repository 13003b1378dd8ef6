# expect: 8:23: error: bodies.camera.rotation.look_at.body: a body cannot look at itself
# A body cannot aim at its own position.
scriptmotion: 1
bodies:
  camera:
    keys: [{t: 0, p: [0, 0, 0]}, {t: 2, p: [1, 0, 0]}]
    rotation:
      look_at: {body: camera}
