tetfront: 1
domain:
  shapes:
    - {sphere: {center: [0, 0, 0], radius: -1.0}, tag: wall}
