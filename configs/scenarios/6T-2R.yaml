# Thesis Appendix A1, Tables A.11 (tasks) and A.12 (robots). Capacities unlimited unless given.
name: 6T-2R
robots:
  - {id: 0, type: beta, start: [-1.857, 1.315]}
  - {id: 1, type: epsilon, start: [-1.784, -0.581]}
tasks:
  - {id: 0, type: F, location: [4.1, -0.64], cost: 0}
  - {id: 1, type: D, location: [0.97, -0.1], cost: 2, side_m: 0.5}
  - {id: 2, type: F, location: [2.69, 1.75], cost: 0}
  - {id: 3, type: D, location: [2.3, -1.2], cost: 2, side_m: 0.5}
  - {id: 4, type: F, location: [-0.38, -1.84], cost: 0}
  - {id: 5, type: F, location: [3.9, -1.5], cost: 0}
