# Answers to the robot's questions as people give them, in the thesis house (issue 14):
# "the bedroom one", "the second", "neither", "not the red one", numbers after a follow-up.
house: thesis_house
kind: answer
cases:
- say: Find the book
  answers:
  - the bedroom one
  expect:
    goals:
    - action: find
      object: book
    places:
    - bedroom_shelf
- say: find the book
  answers:
  - the living room one
  expect:
    goals:
    - action: find
      object: book
    places:
    - living_room_shelf
- say: Bring me the book
  answers:
  - the one in the bedroom
  expect:
    goals:
    - action: bring
      object: book
    places:
    - bedroom_shelf
- say: bring me the book
  answers:
  - The one in the living room, please.
  expect:
    goals:
    - action: bring
      object: book
    places:
    - living_room_shelf
- say: Find the book
  answers:
  - the second
  expect:
    goals:
    - action: find
      object: book
    places:
    - living_room_shelf
- say: find the book
  answers:
  - the first one
  expect:
    goals:
    - action: find
      object: book
    places:
    - bedroom_shelf
- say: Find the book
  answers:
  - the last one
  expect:
    goals:
    - action: find
      object: book
    places:
    - living_room_shelf
- say: find the book
  answers:
  - in the bedroom
  expect:
    goals:
    - action: find
      object: book
    places:
    - bedroom_shelf
- say: find the book
  answers:
  - not the bedroom one
  expect:
    goals:
    - action: find
      object: book
    places:
    - living_room_shelf
- say: Find the book
  answers:
  - neither
  - in the kitchen
  - on the kitchen table
  expect:
    goals:
    - action: find
      object: book
    places:
    - kitchen_table
- say: find the book
  answers:
  - banana
  - no idea what you mean
  - '2'
  expect:
    goals:
    - action: find
      object: book
    places:
    - living_room_shelf
- say: find the book
  answers:
  - the other one
  - '1'
  expect:
    goals:
    - action: find
      object: book
    places:
    - bedroom_shelf
- say: Bring me a cup
  answers:
  - the red one
  expect:
    goals:
    - action: bring
      object: Cup
    objects:
    - red_cup
- say: bring me a cup
  answers:
  - red
  expect:
    goals:
    - action: bring
      object: Cup
    objects:
    - red_cup
- say: bring me a cup
  answers:
  - the blue one please
  expect:
    goals:
    - action: bring
      object: Cup
    objects:
    - blue_cup
- say: Bring me a cup
  answers:
  - not the red one
  - blue
  expect:
    goals:
    - action: bring
      object: Cup
    objects:
    - blue_cup
- say: Find a book
  answers:
  - the dictionary
  expect:
    goals:
    - action: find
      object: Book
    objects:
    - dictionary
- say: find a book
  answers:
  - I'd like the comic book
  expect:
    goals:
    - action: find
      object: Book
    objects:
    - comic_book
- say: Bring me a drink
  answers:
  - the milk
  expect:
    goals:
    - action: bring
      object: Drink
    objects:
    - milk
- say: bring me a drink
  answers:
  - it's the soda
  expect:
    goals:
    - action: bring
      object: Drink
    objects:
    - soda
- say: Find the keys
  answers:
  - in the lobby
  - on the lobby table
  expect:
    goals:
    - action: find
      object: keys
    places:
    - lobby_table
- say: find the wallet
  answers:
  - I think it's in the bedroom
  - on the nightstand
  expect:
    goals:
    - action: find
      object: wallet
    places:
    - nightstand
- say: Find the hammer
  answers:
  - It is in the lobby
  - on the lobby table
  expect:
    goals:
    - action: find
      object: hammer
    places:
    - lobby_table
- say: bring me the teddy bear
  answers:
  - on the bed
  expect:
    goals:
    - action: bring
      object: teddy_bear
    places:
    - bed
- say: find the salad bowl
  answers:
  - in the kitchen
  - in the kitchen cabinet
  expect:
    goals:
    - action: find
      object: salad_bowl
    places:
    - kitchen_cabinet
# "the other one" / "not that one" after a plan: the remaining option, no question again
- say:
  - Find the book
  - no, the other one
  answers:
  - the bedroom one
  expect:
    goals:
    - action: find
      object: book
    places:
    - living_room_shelf
- say:
  - bring me the book
  - not that one
  answers:
  - in the living room
  expect:
    objects:
    - book
    places:
    - bedroom_shelf
- say:
  - Bring me a cup
  - the other one please
  answers:
  - the red one
  - the blue one
  expect:
    objects:
    - blue_cup
