name: x
suitability: tables/suitability_out_of_range.yaml
robots:
  - {id: 0, type: beta, start: [0, 0]}
tasks: []
