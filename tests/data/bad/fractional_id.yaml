name: x
robots:
  - {id: 1.5, type: beta, start: [0, 0]}
tasks: []
