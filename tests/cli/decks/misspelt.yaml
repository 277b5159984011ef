tetfront: 1
name: misspelt
domain:
  shapes:
    - {sphere: {center: [0, 0, 0], radius: 1.0}, tag: wall}
sizng:
  default: 0.2
