name: x
robots:
  - {id: 0, type: beta, start: [0, 0]}
tasks:
  - {id: 0, type: D, location: [1, 1], cost: 3, side_m: 0.5}
