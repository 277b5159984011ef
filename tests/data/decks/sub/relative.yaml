# Relative paths start at this deck's directory (tests/data/decks/sub/).
tetfront: 1
domain:
  surfaces:
    - {file: ../files/box.stl, tag: walls}
    - {file: "../files/./cavity.stl", tag: hole}
