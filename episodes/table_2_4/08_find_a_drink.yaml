# Thesis Table 2.4, command 8 (and Table 2.5): several drinks; the user wants the water.
episode: t24_8_find_a_drink
label: "Table 2.4 no. 8: Find a drink."
world: thesis_house
seed: 1
commands:
  - say: Find a drink.
    user: {truthful: bottle_of_water}
    expect:
      - found: bottle_of_water
