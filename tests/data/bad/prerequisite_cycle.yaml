name: x
robots:
  - {id: 0, type: beta, start: [0, 0]}
tasks:
  - {id: 0, type: E, location: [1, 1], cost: 0, prerequisites: [2]}
  - {id: 1, type: E, location: [2, 1], cost: 0, prerequisites: [0]}
  - {id: 2, type: E, location: [3, 1], cost: 0, prerequisites: [1]}
