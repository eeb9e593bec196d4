# Answers to the robot's questions as people give them, in the small flat (issue 14).
house: small_flat
kind: answer
cases:
- say: find the cookbook
  answers:
  - the bedroom one
  expect:
    goals:
    - action: find
      object: cookbook
    places:
    - nightstand
- say: find the cookbook
  answers:
  - the one in the office
  expect:
    goals:
    - action: find
      object: cookbook
    places:
    - office_shelf
- say: bring me the cookbook
  answers:
  - on the bookshelf
  expect:
    goals:
    - action: bring
      object: cookbook
    places:
    - office_shelf
- say: Find the cookbook
  answers:
  - the second one
  expect:
    goals:
    - action: find
      object: cookbook
    places:
    - office_shelf
- say: Find the cookbook
  answers:
  - the first
  expect:
    goals:
    - action: find
      object: cookbook
    places:
    - nightstand
- say: find the cookbook
  answers:
  - neither
  - in the kitchen
  - on the worktop
  expect:
    goals:
    - action: find
      object: cookbook
    places:
    - worktop
- say: find the cookbook
  answers:
  - not the one in the office
  expect:
    goals:
    - action: find
      object: cookbook
    places:
    - nightstand
- say: find the cookbook
  answers:
  - huh
  - what
  - '1'
  expect:
    goals:
    - action: find
      object: cookbook
    places:
    - nightstand
- say: find the keys
  answers:
  - in the hallway
  - on the shoe rack
  expect:
    goals:
    - action: find
      object: keys
    places:
    - shoe_rack
- say: Bring me my keys
  answers:
  - they're in the hallway
  - on the shoe rack
  expect:
    goals:
    - action: bring
      object: keys
    places:
    - shoe_rack
- say: find the keys
  answers:
  - on the shoe rack
  expect:
    goals:
    - action: find
      object: keys
    places:
    - shoe_rack
- say: Bring me a book
  answers:
  - the novel
  expect:
    goals:
    - action: bring
      object: Book
    objects:
    - novel
- say: bring me a book
  answers:
  - the cookbook
  - the bedroom one
  expect:
    goals:
    - action: bring
      object: Book
    objects:
    - cookbook
    places:
    - nightstand
# "the other one" after a plan: the remaining option
- say:
  - find the cookbook
  - the other one
  answers:
  - the bedroom one
  expect:
    goals:
    - action: find
      object: cookbook
    places:
    - office_shelf
