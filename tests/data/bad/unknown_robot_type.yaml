name: x
robots:
  - {id: 0, type: gamma, start: [0, 0]}
tasks: []
