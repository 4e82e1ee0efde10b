name: map-robot-in-occupied-cell
robots: [{id: 0, type: beta, start: [0.25, 0.25]}]
tasks: [{id: 0, type: A1, location: [5, 0]}]
map: maps/small.yaml
