scriptmotion: 1
name: bench_carriers
bodies:
  base:
    path: {through: [[0, 0, 0], [1, 0.5, 0], [2, 0, 0]]}
    timing: {ease_in_out: {start: 0, duration: 4}}
    rotation: {through: [{t: 0, axis: [0, 0, 1], angle_deg: 0}, {t: 2, axis: [0, 0, 1], angle_deg: 60}, {t: 4, axis: [0, 0, 1], angle_deg: 120}]}
  carrier_1:
    parent: base
    path: {through: [[2.993708, 0.194189, 0.1], [3.193708, 0.29418900000000003, 0.2], [3.2937079999999996, 0.094189, 0.1]]}
    timing: {ease_in_out: {start: 0, duration: 4}}
    rotation: {through: [{t: 0, axis: [0, 0, 1], angle_deg: 0}, {t: 2, axis: [0, 0, 1], angle_deg: 120}, {t: 4, axis: [0, 0, 1], angle_deg: 240}]}
  carrier_2:
    parent: base
    path: {through: [[2.97486, 0.387564, 0.1], [3.1748600000000002, 0.487564, 0.2], [3.27486, 0.28756400000000004, 0.1]]}
    timing: {ease_in_out: {start: 0, duration: 4}}
    rotation: {through: [{t: 0, axis: [0, 0, 1], angle_deg: 0}, {t: 2, axis: [0, 0, 1], angle_deg: 60}, {t: 4, axis: [0, 0, 1], angle_deg: 120}]}
  carrier_3:
    parent: base
    path: {through: [[2.943535, 0.579314, 0.1], [3.143535, 0.679314, 0.2], [3.2435349999999996, 0.479314, 0.1]]}
    timing: {ease_in_out: {start: 0, duration: 4}}
    rotation: {through: [{t: 0, axis: [0, 0, 1], angle_deg: 0}, {t: 2, axis: [0, 0, 1], angle_deg: 120}, {t: 4, axis: [0, 0, 1], angle_deg: 240}]}
  carrier_4:
    parent: base
    path: {through: [[2.899863, 0.768633, 0.1], [3.099863, 0.868633, 0.2], [3.1998629999999997, 0.668633, 0.1]]}
    timing: {ease_in_out: {start: 0, duration: 4}}
    rotation: {through: [{t: 0, axis: [0, 0, 1], angle_deg: 0}, {t: 2, axis: [0, 0, 1], angle_deg: 60}, {t: 4, axis: [0, 0, 1], angle_deg: 120}]}
  carrier_5:
    parent: base
    path: {through: [[2.844028, 0.954729, 0.1], [3.044028, 1.054729, 0.2], [3.1440279999999996, 0.8547290000000001, 0.1]]}
    timing: {ease_in_out: {start: 0, duration: 4}}
    rotation: {through: [{t: 0, axis: [0, 0, 1], angle_deg: 0}, {t: 2, axis: [0, 0, 1], angle_deg: 120}, {t: 4, axis: [0, 0, 1], angle_deg: 240}]}
  carrier_6:
    parent: base
    path: {through: [[2.776264, 1.13682, 0.1], [2.976264, 1.23682, 0.2], [3.0762639999999997, 1.0368199999999999, 0.1]]}
    timing: {ease_in_out: {start: 0, duration: 4}}
    rotation: {through: [{t: 0, axis: [0, 0, 1], angle_deg: 0}, {t: 2, axis: [0, 0, 1], angle_deg: 60}, {t: 4, axis: [0, 0, 1], angle_deg: 120}]}
  carrier_7:
    parent: base
    path: {through: [[2.696855, 1.314143, 0.1], [2.896855, 1.4141430000000001, 0.2], [2.9968549999999996, 1.214143, 0.1]]}
    timing: {ease_in_out: {start: 0, duration: 4}}
    rotation: {through: [{t: 0, axis: [0, 0, 1], angle_deg: 0}, {t: 2, axis: [0, 0, 1], angle_deg: 120}, {t: 4, axis: [0, 0, 1], angle_deg: 240}]}
