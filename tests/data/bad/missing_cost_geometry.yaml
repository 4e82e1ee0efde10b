name: x
robots:
  - {id: 0, type: beta, start: [0, 0]}
tasks:
  - {id: 0, type: C, location: [1, 1], side_m: 4}
