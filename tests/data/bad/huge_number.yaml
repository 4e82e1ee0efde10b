name: x
robots:
  - {id: 0, type: beta, start: [1e400, 0]}
tasks: []
