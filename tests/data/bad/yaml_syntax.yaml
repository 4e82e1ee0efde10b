name: x
robots:
  - {id: 0, type: beta, start: [0, 0]
tasks: []
