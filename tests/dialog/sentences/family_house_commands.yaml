# Commands as people say them in the family house (issue 14): a garage, a laundry room and
# a kids room the thesis house has not.
house: family_house
kind: command
cases:
- say: fetch me the power drill
  expect:
    goals:
    - action: bring
      object: PowerDrill
    objects:
    - drill
- say: grab the hammer from the workbench
  expect:
    goals:
    - action: get
      object: hammer
      source: workbench
- say: I need the bike helmet
  expect:
    goals:
    - action: bring
      object: bike_helmet
- say: bring me the racket
  expect:
    goals:
    - action: bring
      object: TennisRacket
    objects:
    - tennis_racket
- say: could you get me the detergent
  expect:
    goals:
    - action: bring
      object: detergent
- say: pass me the fabric softener
  expect:
    goals:
    - action: bring
      object: fabric_softener
- say: bring me the orange juice
  expect:
    goals:
    - action: bring
      object: orange_juice
- say: I'd like the cereal
  expect:
    goals:
    - action: bring
      object: cereal
- say: go to the garage
  expect:
    goals:
    - action: go
      destination: garage
- say: go to the laundry room
  expect:
    goals:
    - action: go
      destination: laundry_room
- say: head to the kids room
  expect:
    goals:
    - action: go
      destination: kids_room
- say: move to the lounge
  expect:
    goals:
    - action: go
      destination: living_room
- say: put the crayons on the kids desk
  expect:
    goals:
    - action: place
      object: crayons
      destination: kids_desk
- say: take the teddy to the kids bed
  expect:
    goals:
    - action: deliver
      object: teddy_bear
      destination: kids_bed
- say: bring me the lunchbox and the apple
  expect:
    goals:
    - action: bring
      object: lunchbox
    - action: bring
      object: apple
- say: find the drill and the hammer
  expect:
    goals:
    - action: find
      object: drill
    - action: find
      object: hammer
- say: bring me something to drink
  expect:
    goals:
    - action: bring
      object: Drink
- say: find the toy car
  answers:
  - the toy box
  expect:
    goals:
    - action: find
      object: toy_car
    places:
    - toy_box
- say: find the football
  answers:
  - the garage one
  expect:
    goals:
    - action: find
      object: football
    places:
    - garage_shelf
- say: find the newspapper
  answers:
  - 'yes'
  expect:
    goals:
    - action: find
      object: newspaper
- say:
  - find the remote
  - bring it to me
  expect:
    goals:
    - action: bring
      object: remote
    objects:
    - remote
# a serving said by its vessel, and handing over
- say: could you bring me a glass of juice
  expect:
    objects:
    - orange_juice
- say: hand over the teddy bear
  expect:
    goals:
    - action: bring
      object: teddy_bear
- say: pass me over the remote
  expect:
    goals:
    - action: bring
      object: remote
