# A camera crane for the glTF tests and the glTF-Validator (tests/gltf/validate_specs.cmake):
# a dolly carrying a turning boom, a camera on the boom aimed at a point (look_at with a parent:
# a root node with its world motion) and a lens on the camera (a child of a look_at node).
scriptmotion: 1
name: camera_crane
bodies:
  dolly:
    path: {bspline: {points: [[0,0,0], [1,0.5,0], [2,-0.5,0], [3,0,0]]}}
    timing: {ease_in_out: {start: 0, duration: 3}}
  boom:
    parent: dolly
    keys: [{t: 0, p: [0,0,1]}, {t: 1.5, p: [0.2,0.1,1.2]}, {t: 3, p: [0.5,0,1.1]}]
    rotation:
      through: [{t: 0, axis: [0,0,1], angle_deg: 0}, {t: 1.5, axis: [0,0,1], angle_deg: 90},
                {t: 3, axis: [0,0,1], angle_deg: 200}]
  camera:
    parent: boom
    keys: [{t: 0, p: [1.5,0,0.3]}, {t: 3, p: [1.8,0,0.2]}]
    rotation:
      look_at: {point: [0,0,0], forward: [1,0,0], up: [0,0,1]}
  lens:
    parent: camera
    keys: [{t: 0, p: [0.2,0,0]}, {t: 3, p: [0.3,0,0.05]}]
