episode: house_chores
label: "Shared house: twelve commands of two to four clauses"
world: shared_house
randomize: false
limits: {sim_seconds: 1500}   # eight rooms in a row: long drives
commands:
  - say: Go to the kitchen and find Ben's mug
    user: {truthful: ben_mug}
    expect:
      - found: ben_mug
  - say: Take Ben's mug from the kitchen counter and put it on the mug rack
    user: {truthful: ben_mug}
    expect:
      - {object: ben_mug, on: mug_rack}
  - say: Find the headphones and bring them to me
    user: {truthful: headphones}
    expect:
      - person_has: headphones
  - say: Go to the common room, take the chess set and put it on the kitchen table
    user: {truthful: chess}
    expect:
      - {object: chess, on: dining_table}
  - say: Find the monopoly and place it on the games shelf
    user: {truthful: monopoly}
    expect:
      - {object: monopoly, on: games_shelf}
  - say: Go to Anna's room, find the toothpaste and put it on the washing machine
    user: {truthful: toothpaste}
    expect:
      - {object: toothpaste, on: washing_machine}
  - say: Find the vase and put it on the mantelpiece
    user: {truthful: vase}
    expect:
      - {object: vase, on: mantelpiece}
  - say: Pick up the tray, go to the common room and place it on the sofa
    user: {truthful: tray}
    expect:
      - {object: tray, on: sofa}
  - say: Go to the front door and then go to the charging dock
    expect:
      - robot_in: utility_room
  - say: Go to Chloe's room, find the laptop and bring it to me
    user: {truthful: laptop}
    expect:
      - person_has: laptop
  - say: Find the bucket, pick it up, go to the kitchen and put it on the counter
    user: {truthful: bucket}
    expect:
      - {object: bucket, on: kitchen_counter}
  - say: Take the keys from the kitchen table and put them on Ben's desk
    user: {truthful: keys}
    expect:
      - {object: keys, on: ben_desk}
