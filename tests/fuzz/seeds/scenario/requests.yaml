name: requests
robots:
  - {id: 0, type: beta, start: [0, 0]}
  - {id: 1, type: alpha, start: [1, 0], capacity: 40}
tasks:
  - {id: 0, type: B, location: [1, 1], height_m: 2}
  - {id: 7, type: D, location: [2, 1], side_m: 0.5, prerequisites: [0]}
pois:
  - {id: 0, tag_id: 4, position: [3, 3, 0], size_m: 0.4}
events: [{step: 500, add: {id: 100, type: B, location: [3, 4], height_m: 2}}, {step: 900, cancel: 7}, {step: 1200, fail: 1}]
poi_tasks: {type: F, min_observations: 3, relocate_m: 0.1}
