# expect: 2:1: error: expected a mapping, found a list
- scriptmotion
- 1
