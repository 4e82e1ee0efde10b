name: &n x
robots: *n
tasks: []
