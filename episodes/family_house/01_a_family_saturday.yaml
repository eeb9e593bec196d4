episode: a_family_saturday
label: "Family house: twelve commands of two to four clauses"
world: family_house
randomize: false
commands:
  - say: Go to the garage and find the drill
    user: {truthful: drill}
    expect:
      - found: drill
  - say: Take the drill from the garage shelf and put it on the kitchen table
    user: {truthful: drill}
    expect:
      - {object: drill, on: kitchen_table}
  - say: Go to the laundry room, find the tennis racket and put it on the workbench
    user: {truthful: tennis_racket}
    expect:
      - {object: tennis_racket, on: workbench}
  - say: Go to the kids room, take the teddy bear and put it on the toy box
    user: {truthful: teddy_bear}
    expect:
      - {object: teddy_bear, on: toy_box}
  - say: Find the remote and place it on the coffee table
    user: {truthful: remote}
    expect:
      - {object: remote, on: coffee_table}
  - say: Find the crayons in the living room and take them to the kids desk
    user: {truthful: crayons}
    expect:
      - {object: crayons, on: kids_desk}
  - say: Go to the kitchen, take the lunchbox and bring it to me
    user: {truthful: lunchbox}
    expect:
      - person_has: lunchbox
  - say: Find the fabric softener and put it on the dryer
    user: {truthful: fabric_softener}
    expect:
      - {object: fabric_softener, on: dryer}
  - say: Go to the front door and then go to the garage door
    expect:
      - robot_in: garage
  - say: Take the apple from the counter, go to the living room and put it on the dining table
    user: {truthful: apple}
    expect:
      - {object: apple, on: dining_table}
  - say: Go to the bedroom, find my phone and bring it to me
    user: {truthful: cellphone}
    expect:
      - person_has: cellphone
  - say: Find the football, pick it up, go to the kids room and put it on the toy shelf
    user: {truthful: football}
    expect:
      - {object: football, on: kids_shelf}
