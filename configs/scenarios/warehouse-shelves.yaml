# A 30 x 20 m warehouse for UGVs, its floor plan a ROS map_server map
# (configs/maps/warehouse-map.yaml + .pgm, 0.05 m cells): an outer wall 0.2 m thick and two columns of
# four shelf rows, each 9 m long and 1 m deep (x 3-12 and 15-24; y 3-4, 7.2-8.2, 11.4-12.4,
# 15.6-16.6), 3.2 m aisles between them, a 3 m cross aisle (x 12-15) and a loading area
# (x 24-29.8). Every goal and patrol corner keeps >= 1.5 m from shelves and walls.
name: warehouse-shelves
map: ../maps/warehouse-map.yaml
robots:
  - {id: 0, type: beta, start: [27, 2]}
  - {id: 1, type: epsilon, start: [27, 4]}
  - {id: 2, type: tau, start: [27, 6]}
tasks:
  - {id: 0, type: A1, location: [7.5, 5.6]}
  - {id: 1, type: A1, location: [19.5, 9.8]}
  - {id: 2, type: A1, location: [5, 14]}
  - {id: 3, type: A1, location: [21, 18.2]}
  - {id: 4, type: A1, location: [13.5, 5.6]}
  - {id: 5, type: E, location: [10, 9.8], cost: 0}
  - {id: 6, type: E, location: [17, 14], cost: 0, prerequisites: [5]}
  - {id: 7, type: E, location: [26.5, 9], cost: 0}
  - {id: 8, type: F, location: [22, 5.6], cost: 0}
  - {id: 9, type: F, location: [8, 18.2], cost: 0}
  - {id: 10, type: D, location: [13.5, 9.8], cost: 3.2, side_m: 0.8}
  - {id: 11, type: D, location: [27, 14], cost: 8, side_m: 2}
