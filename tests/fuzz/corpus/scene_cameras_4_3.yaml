scriptmotion: 1
name: bench_cameras
bodies:
  link_0:
    path: {through: [[0.5, 0, 0], [0.6, 0.1, 0.05], [0.7, 0, 0.1]]}
    timing: {ease_in_out: {start: 0, duration: 4}}
    rotation: {through: [{t: 0, axis: [0, 0, 1], angle_deg: 0}, {t: 2, axis: [0, 0, 1], angle_deg: 60}, {t: 4, axis: [0, 0, 1], angle_deg: 120}]}
  link_1:
    parent: link_0
    path: {through: [[0.5, 0, 0], [0.6, 0.1, 0.05], [0.7, 0, 0.1]]}
    timing: {ease_in_out: {start: 0, duration: 4}}
    rotation: {through: [{t: 0, axis: [0, 0, 1], angle_deg: 0}, {t: 2, axis: [0, 0, 1], angle_deg: 60}, {t: 4, axis: [0, 0, 1], angle_deg: 120}]}
  link_2:
    parent: link_1
    path: {through: [[0.5, 0, 0], [0.6, 0.1, 0.05], [0.7, 0, 0.1]]}
    timing: {ease_in_out: {start: 0, duration: 4}}
    rotation: {through: [{t: 0, axis: [0, 0, 1], angle_deg: 0}, {t: 2, axis: [0, 0, 1], angle_deg: 60}, {t: 4, axis: [0, 0, 1], angle_deg: 120}]}
  link_3:
    parent: link_2
    path: {through: [[0.5, 0, 0], [0.6, 0.1, 0.05], [0.7, 0, 0.1]]}
    timing: {ease_in_out: {start: 0, duration: 4}}
    rotation: {through: [{t: 0, axis: [0, 0, 1], angle_deg: 0}, {t: 2, axis: [0, 0, 1], angle_deg: 60}, {t: 4, axis: [0, 0, 1], angle_deg: 120}]}
  camera_0:
    keys: [{t: 0, p: [40.0, 0.0, 5]}, {t: 4, p: [40.0, 1.0, 6]}]
    rotation: {look_at: {body: link_3, forward: [0, 0, -1], up: [0, 0, 1]}}
  camera_1:
    keys: [{t: 0, p: [39.900361, 2.821558, 5]}, {t: 4, p: [39.900361, 3.821558, 6]}]
    rotation: {look_at: {body: link_3, forward: [0, 0, -1], up: [0, 0, 1]}}
  camera_2:
    keys: [{t: 0, p: [39.60194, 5.62906, 5]}, {t: 4, p: [39.60194, 6.62906, 6]}]
    rotation: {look_at: {body: link_3, forward: [0, 0, -1], up: [0, 0, 1]}}
