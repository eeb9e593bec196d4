# Thesis Table 2.4, command 3: books are usually on shelves; any book will do.
episode: t24_3_find_a_book
label: "Table 2.4 no. 3: Go to the living room and find a book."
world: thesis_house
seed: 1
commands:
  - say: Go to the living room and find a book.
    user: {truthful: novel}
    expect:
      - robot_in: living_room
