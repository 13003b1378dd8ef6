scriptmotion: 1
name: bench_chain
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
  link_4:
    parent: link_3
    path: {through: [[0.5, 0, 0], [0.6, 0.1, 0.05], [0.7, 0, 0.1]]}
    timing: {ease_in_out: {start: 0, duration: 4}}
    rotation: {through: [{t: 0, axis: [0, 0, 1], angle_deg: 0}, {t: 2, axis: [0, 0, 1], angle_deg: 60}, {t: 4, axis: [0, 0, 1], angle_deg: 120}]}
  link_5:
    parent: link_4
    path: {through: [[0.5, 0, 0], [0.6, 0.1, 0.05], [0.7, 0, 0.1]]}
    timing: {ease_in_out: {start: 0, duration: 4}}
    rotation: {through: [{t: 0, axis: [0, 0, 1], angle_deg: 0}, {t: 2, axis: [0, 0, 1], angle_deg: 60}, {t: 4, axis: [0, 0, 1], angle_deg: 120}]}
