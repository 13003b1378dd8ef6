# expect: 6:5: error: keys[1]: keys 0 and 1 (t from 0 to 1e-300) are only about 1e-300 time units apart, below the 1e-60 a double holds for a timing piece (the jerk takes 1/duration^5, which would overflow); choose smaller time units
# Two keys 1e-300 apart in time: S' would overflow (NaN before).
scriptmotion: 1
keys:
  - {t: 0, p: [0, 0, 0]}
  - {t: 1e-300, p: [1, 2, 0]}
