# A unit sphere built from an analytic shape: no input file needed.
tetfront: 1
name: shapes-sphere

domain:
  shapes:
    - {sphere: {center: [0, 0, 0], radius: 1.0}, tag: wall}

sizing:
  default: 0.1
