# Thesis Table 2.4, command 1.
episode: t24_1_go_to_the_kitchen
label: "Table 2.4 no. 1: Go to the kitchen."
world: thesis_house
seed: 1
commands:
  - say: Go to the kitchen.
    expect:
      - robot_in: kitchen
