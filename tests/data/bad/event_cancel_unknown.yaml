name: x
robots:
  - {id: 0, type: beta, start: [0, 0]}
tasks:
  - {id: 0, type: B, location: [1, 1]}
events:
  - {step: 9, cancel: 1}
  - {step: 10, add: {id: 1, type: B, location: [2, 2]}}
