# What the robot must refuse in the family house, with the reason (issue 14).
house: family_house
kind: out_of_scope
cases:
- say: take the kids to the garage
  expect:
    says: &id001
    - people
    never:
    - learn
- say: follow my son
  expect:
    says: *id001
    never:
    - learn
- say: how many children are in the kids room
  expect:
    says: *id001
    never:
    - learn
- say: go to the attic
  expect:
    says:
    - no attic
    - garage
    never:
    - learn --name
- say: paint the garage
  expect:
    says:
    - don't know the verb 'paint'
