name: x
min_suitability: 1.5
robots:
  - {id: 0, type: beta, start: [0, 0]}
tasks: []
