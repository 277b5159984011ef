tetfront: 1
domain:
  shapes:
    - {sphere: {center: [0, 0, 0], radius: 1}, tag: wall}
sizing: {default: 0.1}
seeding:
  intervall: 0.02
