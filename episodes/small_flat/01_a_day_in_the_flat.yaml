episode: a_day_in_the_flat
label: "Small flat: twelve commands of two to four clauses"
world: small_flat
randomize: false
commands:
  - say: Go to the office and find the stapler
    user: {truthful: stapler}
    expect:
      - found: stapler
  - say: Take the banana from the hallway and put it on the desk
    user: {truthful: banana}
    expect:
      - {object: banana, on: desk}
  - say: Find the house keys and put them on the hall table
    user: {truthful: keys}
    expect:
      - {object: keys, on: hall_table}
  - say: Go to the bathroom, take the towel and place it on the bed
    user: {truthful: towel}
    expect:
      - {object: towel, on: bed}
  - say: Find a book in the bedroom and put it on the desk
    user: {truthful: novel}
    expect:
      - {object: novel, on: desk}
  - say: Grasp the cookbook and place it on the worktop
    user: {truthful: cookbook}
    expect:
      - {object: cookbook, on: worktop}
  - say: Go to the office, find the charger and bring it to me
    user: {truthful: charger}
    expect:
      - person_has: charger
  - say: Go to the entrance and then go to the charging dock
    expect:
      - robot_in: office
  - say: Find the dish soap and place it on the worktop
    user: {truthful: dish_soap}
    expect:
      - {object: dish_soap, on: worktop}
  - say: Go to the kitchen, find a fruit and bring it to me
    user: {truthful: apple}
    expect:
      - person_has: apple
  - say: Pick up the milk, go to the bedroom and put it on the nightstand
    user: {truthful: milk}
    expect:
      - {object: milk, on: nightstand}
  - say: Go to the bathroom, take the toothbrush, go to the bedroom and place it on the nightstand
    user: {truthful: toothbrush}
    expect:
      - {object: toothbrush, on: nightstand}
