cam:
  {a: 1}: 3
