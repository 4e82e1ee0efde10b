name: x
robots:
  - {id: 0, type: beta, start: [0, 0]}
tasks:
  - {id: 3, type: E, location: [1, 1], cost: 0}
  - {id: 3, type: F, location: [2, 1], cost: 0}
