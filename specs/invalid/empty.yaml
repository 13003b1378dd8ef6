# expect: 1:1: error: the spec is empty: expected a mapping starting with 'scriptmotion: 1'

