# Thesis section 2.3.3.2: books are usually on shelves, and there are two --
# "Is it on the shelf in the living room or in the bedroom?"
episode: dialog_bring_me_the_book
label: "2.3.3.2: Bring me the book."
world: thesis_house
seed: 1
place:
  book: {on: bedroom_shelf}
commands:
  - say: Bring me the book.
    user: {truthful: book}
expect:
  - person_has: book
