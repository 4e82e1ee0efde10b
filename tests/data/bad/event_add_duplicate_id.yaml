name: x
robots:
  - {id: 0, type: beta, start: [0, 0]}
tasks:
  - {id: 0, type: B, location: [1, 1]}
events:
  - {step: 5, add: {id: 1, type: B, location: [2, 2]}}
  - {step: 9, add: {id: 1, type: F, location: [3, 2]}}
