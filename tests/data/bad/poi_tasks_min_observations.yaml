name: x
robots:
  - {id: 0, type: beta, start: [0, 0]}
tasks:
  - {id: 0, type: B, location: [1, 1]}
poi_tasks: {type: F, min_observations: 0}
