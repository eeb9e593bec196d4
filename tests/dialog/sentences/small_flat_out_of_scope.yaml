# What the robot must refuse in the small flat, with the reason (issue 14).
house: small_flat
kind: out_of_scope
cases:
- say: Take Tom to the front door
  expect:
    says: &id001
    - people
    never:
    - learn
- say: follow me to the kitchen
  expect:
    says: *id001
    never:
    - learn
- say: guide my friend to the bathroom
  expect:
    says: *id001
    never:
    - learn
- say: How many people are in the office?
  expect:
    says: *id001
    never:
    - learn
- say: bring me the plumber
  expect:
    says: *id001
    never:
    - learn
- say: go to the garage
  expect:
    says:
    - no garage
    - hallway
    - office
    never:
    - learn --name
- say: go to the living room
  expect:
    says:
    - no living room
    never:
    - learn --name
- say: put the towel on the sofa
  expect:
    says:
    - no sofa
    never:
    - learn --name
- say: find the keys in the garden
  expect:
    says:
    - no garden
    never:
    - learn --name
- say: bring me something to wear
  expect:
    says:
    - anything to wear
    never:
    - learn
- say: do the dishes
  expect:
    says:
    - don't know the verb 'do'
- say: wash the towel
  expect:
    says:
    - don't know the verb 'wash'
    - I can bring
- say: Bring them to me
  expect:
    says:
    - '''them'' has nothing to refer to'
- say: find the stapeler
  answers:
  - 'no'
  expect:
    says:
    - don't know what a 'stapeler' is
- say: bring me the bed
  expect:
    says:
    - not something i can pick up
# a serving of something the flat has not: the thing served is what is unknown
- say: fetch me a cup of coffee
  expect:
    says:
    - coffee
    never:
    - cup of coffee
