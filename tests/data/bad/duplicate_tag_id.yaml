name: x
robots:
  - {id: 0, type: beta, start: [0, 0]}
pois:
  - {id: 0, tag_id: 4, position: [1, 1, 0]}
  - {id: 1, tag_id: 4, position: [2, 1, 0]}
tasks: []
