name: x
robots:
  - {id: 0, type: beta, start: [0, 0]}
tasks:
  - {id: 0, type: E, location: [1, 1], cost: 0, prerequisites: [7]}
