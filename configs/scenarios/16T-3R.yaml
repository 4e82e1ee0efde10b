# Thesis Appendix A1, Tables A.5 (tasks) and A.6 (robots); C: L = 4 m, w_s = 0.8 m gives c_j = 24 (eq. 4.35). Capacities unlimited unless given.
name: 16T-3R
robots:
  - {id: 0, type: alpha, start: [-12, -12]}
  - {id: 1, type: delta, start: [-12, -15]}
  - {id: 2, type: rho, start: [-15, -12]}
tasks:
  - {id: 0, type: C, location: [-3.32, -3.81], cost: 24, side_m: 4, swath_m: 0.8, height_m: 2}
  - {id: 1, type: C, location: [2.18, 1.01], cost: 24, prerequisites: [0], side_m: 4, swath_m: 0.8, height_m: 2}
  - {id: 2, type: C, location: [4.91, 6], cost: 24, prerequisites: [10], side_m: 4, swath_m: 0.8, height_m: 2}
  - {id: 3, type: C, location: [-2.04, 7.92], cost: 24, side_m: 4, swath_m: 0.8, height_m: 2}
  - {id: 4, type: C, location: [12.52, 4.28], cost: 24, side_m: 4, swath_m: 0.8, height_m: 2}
  - {id: 5, type: B, location: [10.02, -12.01], cost: 0, width_m: 2}
  - {id: 6, type: B, location: [-11.83, 0.489], cost: 0, prerequisites: [4], width_m: 2}
  - {id: 7, type: B, location: [-10.3, 6.5], cost: 0, width_m: 2}
  - {id: 8, type: B, location: [-8, 9.59], cost: 0, width_m: 2}
  - {id: 9, type: B, location: [-4.95, 3.92], cost: 0, prerequisites: [0], width_m: 2}
  - {id: 10, type: B, location: [10.1, 7.2], cost: 0, width_m: 2}
  - {id: 11, type: B, location: [10.51, 0], cost: 0, width_m: 2}
  - {id: 12, type: B, location: [4.4, -3.4], cost: 0, width_m: 2}
  - {id: 13, type: B, location: [1.98, -8.3], cost: 0, width_m: 2}
  - {id: 14, type: B, location: [7.7, -6.4], cost: 0, prerequisites: [5], width_m: 2}
  - {id: 15, type: B, location: [12.56, -9.37], cost: 0, prerequisites: [5], width_m: 2}
