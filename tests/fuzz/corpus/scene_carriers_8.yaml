scriptmotion: 1
name: bench_carriers
bodies:
  base:
    path: {through: [[0, 0, 0], [1, 0.5, 0], [2, 0, 0]]}
    timing: {ease_in_out: {start: 0, duration: 4}}
    rotation: {through: [{t: 0, axis: [0, 0, 1], angle_deg: 0}, {t: 2, axis: [0, 0, 1], angle_deg: 60}, {t: 4, axis: [0, 0, 1], angle_deg: 120}]}
  carrier_1:
    parent: base
    path: {through: [[2.993708, 0.194189, 0.1], [3.193708, 0.294189, 0.2], [3.293708, 0.094189, 0.1]]}
    timing: {ease_in_out: {start: 0, duration: 4}}
    rotation: {through: [{t: 0, axis: [0, 0, 1], angle_deg: 0}, {t: 2, axis: [0, 0, 1], angle_deg: 120}, {t: 4, axis: [0, 0, 1], angle_deg: 240}]}
  carrier_2:
    parent: base
    path: {through: [[2.97486, 0.387564, 0.1], [3.17486, 0.487564, 0.2], [3.27486, 0.287564, 0.1]]}
    timing: {ease_in_out: {start: 0, duration: 4}}
    rotation: {through: [{t: 0, axis: [0, 0, 1], angle_deg: 0}, {t: 2, axis: [0, 0, 1], angle_deg: 60}, {t: 4, axis: [0, 0, 1], angle_deg: 120}]}
  carrier_3:
    parent: base
    path: {through: [[2.943535, 0.579314, 0.1], [3.143535, 0.679314, 0.2], [3.243535, 0.479314, 0.1]]}
    timing: {ease_in_out: {start: 0, duration: 4}}
    rotation: {through: [{t: 0, axis: [0, 0, 1], angle_deg: 0}, {t: 2, axis: [0, 0, 1], angle_deg: 120}, {t: 4, axis: [0, 0, 1], angle_deg: 240}]}
  carrier_4:
    parent: base
    path: {through: [[2.899863, 0.768633, 0.1], [3.099863, 0.868633, 0.2], [3.199863, 0.668633, 0.1]]}
    timing: {ease_in_out: {start: 0, duration: 4}}
    rotation: {through: [{t: 0, axis: [0, 0, 1], angle_deg: 0}, {t: 2, axis: [0, 0, 1], angle_deg: 60}, {t: 4, axis: [0, 0, 1], angle_deg: 120}]}
  carrier_5:
    parent: base
    path: {through: [[2.844028, 0.954729, 0.1], [3.044028, 1.054729, 0.2], [3.144028, 0.854729, 0.1]]}
    timing: {ease_in_out: {start: 0, duration: 4}}
    rotation: {through: [{t: 0, axis: [0, 0, 1], angle_deg: 0}, {t: 2, axis: [0, 0, 1], angle_deg: 120}, {t: 4, axis: [0, 0, 1], angle_deg: 240}]}
  carrier_6:
    parent: base
    path: {through: [[2.776264, 1.13682, 0.1], [2.976264, 1.23682, 0.2], [3.076264, 1.03682, 0.1]]}
    timing: {ease_in_out: {start: 0, duration: 4}}
    rotation: {through: [{t: 0, axis: [0, 0, 1], angle_deg: 0}, {t: 2, axis: [0, 0, 1], angle_deg: 60}, {t: 4, axis: [0, 0, 1], angle_deg: 120}]}
  carrier_7:
    parent: base
    path: {through: [[2.696855, 1.314143, 0.1], [2.896855, 1.414143, 0.2], [2.996855, 1.214143, 0.1]]}
    timing: {ease_in_out: {start: 0, duration: 4}}
    rotation: {through: [{t: 0, axis: [0, 0, 1], angle_deg: 0}, {t: 2, axis: [0, 0, 1], angle_deg: 120}, {t: 4, axis: [0, 0, 1], angle_deg: 240}]}
