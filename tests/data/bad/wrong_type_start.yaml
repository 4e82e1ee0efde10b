name: x
robots:
  - {id: 0, type: beta, start: "here"}
tasks: []
