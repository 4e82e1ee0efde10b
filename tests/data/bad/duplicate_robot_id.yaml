name: x
robots:
  - {id: 0, type: beta, start: [0, 0]}
  - {id: 0, type: tau, start: [1, 0]}
tasks: []
