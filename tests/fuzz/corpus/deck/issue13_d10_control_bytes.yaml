tetfront: 1
name: x
domain: {}
