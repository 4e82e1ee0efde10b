name: environment-seed
robots:
  - {id: 0, type: beta, start: [0, 0]}
  - {id: 1, type: alpha, start: [1, 0]}
tasks:
  - {id: 0, type: A1, location: [6, 0]}
obstacles:
  - {vertices: [[2, -1], [3, -1], [3, 1], [2, 1]], height_m: 4, blocks: all}
  - {vertices: [[4, 2], [5, 2], [4.5, 3]], blocks: aerial}
  - {vertices: [[4, -3], [5, -2], [4, -2]], blocks: ground}
map: {file: ../maps/warehouse-map.yaml, blocks: ground}
