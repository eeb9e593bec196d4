# What the robot must refuse in the thesis house, with the reason (issue 14): people,
# counting people, following and guiding; rooms and furniture the house has not (not to be
# learned from a picture); verbs it has not; uses the ontology has not.
house: thesis_house
kind: out_of_scope
cases:
- say: Take Michael to the exit
  expect:
    says: &id001
    - people
    never:
    - learn
- say: take Sarah to the kitchen
  expect:
    says: *id001
    never:
    - learn
- say: Follow me
  expect:
    says: *id001
    never:
    - learn
- say: please follow me to the bedroom
  expect:
    says: *id001
    never:
    - learn
- say: Guide the guest to the door
  expect:
    says: *id001
    never:
    - learn
- say: could you guide grandma to the living room
  expect:
    says: *id001
    never:
    - learn
- say: escort the visitor to the lobby
  expect:
    says: *id001
    never:
    - learn
- say: How many people are in the kitchen?
  expect:
    says: *id001
    never:
    - learn
- say: how many guests are in the living room
  expect:
    says: *id001
    never:
    - learn
- say: bring me the guest
  expect:
    says: *id001
    never:
    - learn
- say: find my mom
  expect:
    says: *id001
    never:
    - learn
- say: Go to the garage
  expect:
    says:
    - no garage
    - kitchen
    - lobby
    never:
    - learn --name
- say: go to the attic please
  expect:
    says:
    - no attic
    - bedroom
    never:
    - learn --name
- say: Find the keys in the basement
  expect:
    says:
    - no basement
    never:
    - learn --name
- say: put the mug on the workbench
  expect:
    says:
    - no workbench
    never:
    - learn --name
- say: Bring me something to wear
  expect:
    says:
    - anything to wear
    - to drink
    never:
    - learn
- say: Find the bottel of wine
  answers:
  - 'no'
  expect:
    says:
    - don't know what a 'bottel of wine' is
- say: Dance for me
  expect:
    says:
    - don't know the verb 'dance'
    - I can bring
- say: sing a song
  expect:
    says:
    - don't know the verb 'sing'
    - I can bring
- say: Clean the kitchen
  expect:
    says:
    - don't know the verb 'clean'
- say: Bring it to me
  expect:
    says:
    - '''it'' has nothing to refer to'
- say: bring me the
  expect:
    says:
    - the name of a thing
- say: bring me the unicorn
  expect:
    says:
    - '''unicorn'''
    - learn
- say: Go to the milk
  expect:
    says:
    - not a room
- say: bring me the sofa
  expect:
    says:
    - not something i can pick up
# a person's name in lower case is still a person, never a word to teach; counts are refused
# plainly, never as a thing called "two apples"
- say: take michael to the exit
  expect: {says: [people], never: [learn]}
- say: where is michael
  expect: {says: [people], never: [learn]}
- say: could you take the plumber to the front door
  expect: {says: [people], never: [learn]}
- say: bring me two apples
  expect: {says: [one thing at a time, an apple], never: [learn]}
- say: fetch 3 cups please
  expect: {says: [one thing at a time, a cup], never: [learn]}
- say: Can you grab a couple of books for me?
  expect: {says: [one thing at a time, a book], never: [learn]}
# a serving of something the house has not: the thing served is what is unknown
- say: I'd like a cup of tea
  expect: {says: [tea], never: [cup of tea, did you mean]}
