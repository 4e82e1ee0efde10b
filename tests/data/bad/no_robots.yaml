name: x
robots: []
