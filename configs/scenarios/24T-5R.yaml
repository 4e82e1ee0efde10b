# Thesis Appendix A1, Tables A.7 (tasks) and A.8 (robots). Capacities unlimited unless given.
name: 24T-5R
robots:
  - {id: 0, type: beta, start: [0, 0]}
  - {id: 1, type: epsilon, start: [-1.5, -1.5]}
  - {id: 2, type: tau, start: [1.5, 1.5]}
  - {id: 3, type: beta, start: [-1.5, 1.5]}
  - {id: 4, type: epsilon, start: [1.5, -1.5]}
tasks:
  - {id: 0, type: D, location: [2.982, -2.928], cost: 2, prerequisites: [1], side_m: 0.5}
  - {id: 1, type: D, location: [-2.107, -7.338], cost: 4, side_m: 1}
  - {id: 2, type: E, location: [-7.177, -9.795], cost: 0, prerequisites: [10]}
  - {id: 3, type: F, location: [-9.085, -5.043], cost: 0}
  - {id: 4, type: D, location: [-7.673, 2.794], cost: 2, side_m: 0.5}
  - {id: 5, type: D, location: [-2.921, 2.007], cost: 4, prerequisites: [1, 18], side_m: 1}
  - {id: 6, type: E, location: [6.461, 8.59], cost: 0}
  - {id: 7, type: F, location: [-3.828, 9.265], cost: 0, prerequisites: [17]}
  - {id: 8, type: D, location: [3.253, -10.438], cost: 2, prerequisites: [1], side_m: 0.5}
  - {id: 9, type: D, location: [9.297, -5.118], cost: 4, side_m: 1}
  - {id: 10, type: E, location: [9.002, 3.905], cost: 0}
  - {id: 11, type: F, location: [2.241, 10.508], cost: 0, prerequisites: [10]}
  - {id: 12, type: D, location: [-3.756, -13.068], cost: 2, side_m: 0.5}
  - {id: 13, type: D, location: [-5.449, -2.881], cost: 4, prerequisites: [18, 22], side_m: 1}
  - {id: 14, type: E, location: [6.218, -7.514], cost: 0}
  - {id: 15, type: F, location: [8.49, -9.776], cost: 0}
  - {id: 16, type: D, location: [4.226, 4.587], cost: 2, prerequisites: [10], side_m: 0.5}
  - {id: 17, type: D, location: [-8.431, 8.449], cost: 4, side_m: 1}
  - {id: 18, type: E, location: [10.807, 9.2], cost: 0, prerequisites: [1]}
  - {id: 19, type: F, location: [8.369, -0.391], cost: 0}
  - {id: 20, type: D, location: [-8.875, -0.335], cost: 2, prerequisites: [13, 16], side_m: 0.5}
  - {id: 21, type: D, location: [1.472, -6.577], cost: 4, side_m: 1}
  - {id: 22, type: E, location: [-0.468, 6.415], cost: 0, prerequisites: [1]}
  - {id: 23, type: F, location: [10.76, 1.444], cost: 0, prerequisites: [17]}
