# The turntable rig of issue 19, for the glTF tests and the glTF-Validator (tests/gltf/
# validate_specs.cmake): a slider carried by a turning table (a child node with its own
# motion), a camera aimed at the slider (a root node with its world motion).
scriptmotion: 1
name: turntable_rig
bodies:
  table:
    path: {bspline: {points: [[0,0,0], [1,0,0], [2,0,0], [3,0,0]]}}
    timing: {constant_speed: {start: 0, duration: 4}}
    rotation:
      through: [{t: 0, axis: [0,0,1], angle_deg: 0}, {t: 2, axis: [0,0,1], angle_deg: 120},
                {t: 4, axis: [0,0,1], angle_deg: 240}]
  slider:
    parent: table
    path: {through: [[0.5,0,0.1], [0.2,0.3,0.1], [-0.2,0.1,0.1]]}
    timing: {ease_in_out: {start: 0, duration: 4}}
  camera:
    keys: [{t: 0, p: [5,5,2]}, {t: 2, p: [0,6,3]}, {t: 4, p: [-5,5,2]}]
    rotation:
      look_at: {body: slider, forward: [0,0,-1], up: [0,0,1]}
