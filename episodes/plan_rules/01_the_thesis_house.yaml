episode: plan_rules_in_the_thesis_house
label: "The issue's commands in the thesis house: the user's place first, 'it', one question"
world: thesis_house
randomize: false
commands:
  - say: Take the apple from the living room to the dining table
    user: {truthful: apple}
    expect:
      - {object: apple, on: dining_table}
  - say: Grasp a book from the bedroom shelf and place it on the desk
    user: {truthful: book}
  - say: Find the salad bowl and place it on the dining table
    user: {truthful: salad_bowl}
    expect:
      - {object: salad_bowl, on: dining_table}
  - say: Go to the bedroom and find my keys
    user: {truthful: keys}
    expect:
      - found: keys
  - say: Go to the kitchen, take the milk and bring it to me
    user: {truthful: milk}
    expect:
      - person_has: milk
