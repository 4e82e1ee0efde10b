name: x
robots: []
tasks: []
