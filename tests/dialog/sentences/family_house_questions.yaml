# Questions about the home in the family house (a garage, a laundry room, a kids' room).
# Format: README.md.
house: family_house
kind: question
cases:
  # ---- a class with no individual in this house: where things of it go, from its axioms ----
  - say: where do mugs go
    expect: {answer: usual_place, about: Mug, places: [kitchen_cabinet, sideboard], status: default}
  - say: Where should the mugs go?
    expect: {answer: usual_place, about: Mug, places: [kitchen_cabinet, sideboard], status: default}
  - say: where do books go
    expect: {answer: usual_place, places: [bookshelf], status: default}
