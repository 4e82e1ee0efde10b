name: map-truncated-image
robots: [{id: 0, type: beta, start: [0, 0]}]
tasks: [{id: 0, type: A1, location: [5, 0]}]
map: {file: maps/truncated.yaml, blocks: ground}
