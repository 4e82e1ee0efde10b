name: x
mission: {time_limit_s: 60, deadline_s: 30}
robots:
  - {id: 0, type: beta, start: [0, 0]}
tasks:
  - {id: 0, type: B, location: [1, 1]}
