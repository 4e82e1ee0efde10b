# Thesis Appendix A1, Tables A.13 (tasks) and A.14 (robots). Capacities unlimited unless given.
name: 11T-2R
robots:
  - {id: 0, type: beta, start: [-2.021, 1.461]}
  - {id: 1, type: epsilon, start: [-2.023, -0.661]}
tasks:
  - {id: 0, type: E, location: [-0.75, -0.5], cost: 0}
  - {id: 1, type: F, location: [-0.85, 1.25], cost: 0}
  - {id: 2, type: D, location: [-0.5, 0.3], cost: 2.8, side_m: 0.7}
  - {id: 3, type: F, location: [0.5, -0.5], cost: 0}
  - {id: 4, type: E, location: [-0.1, 1], cost: 0, prerequisites: [0, 2]}
  - {id: 5, type: F, location: [0.8, 0.5], cost: 0, prerequisites: [2]}
  - {id: 6, type: E, location: [0.45, 0.8], cost: 0, prerequisites: [4]}
  - {id: 7, type: E, location: [1.5, 0.25], cost: 0, prerequisites: [5, 6]}
  - {id: 8, type: F, location: [2, 0.75], cost: 0, prerequisites: [7]}
  - {id: 9, type: E, location: [2, -0.25], cost: 0, prerequisites: [7]}
  - {id: 10, type: F, location: [2.5, 1], cost: 2}
