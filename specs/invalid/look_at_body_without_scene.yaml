# expect: 6:19: error: rotation.look_at.body: a body to look at needs a scene: this spec has no 'bodies' (give a 'point', or write the bodies under 'bodies')
# A single-body spec may look at a point; a body to look at needs a scene.
scriptmotion: 1
keys: [{t: 0, p: [0, 0, 0]}, {t: 2, p: [1, 0, 0]}]
rotation:
  look_at: {body: camera}
