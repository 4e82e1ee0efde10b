name: x
robots:
  - {id: 0, type: beta, start: [0, 0]}
tasks:
  - {id: 9,[-4.95, 3.92], cost: 0}
