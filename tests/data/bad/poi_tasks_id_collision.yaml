name: x
robots:
  - {id: 0, type: beta, start: [0, 0]}
tasks:
  - {id: 0, type: B, location: [1, 1]}
pois:
  - {id: 0, tag_id: 3, position: [1, 1, 0]}
events:
  - {step: 5, add: {id: 13, type: B, location: [2, 2]}}
poi_tasks: {type: B, height_m: 2, first_task_id: 10}
