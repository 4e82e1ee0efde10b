name: x
robots:
  - {id: 0, start: [0, 0]}
tasks: []
