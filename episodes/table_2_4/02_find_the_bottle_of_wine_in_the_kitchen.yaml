# Thesis Table 2.4, command 2: the KB knows the wine is on the kitchen counter.
episode: t24_2_find_the_bottle_of_wine
label: "Table 2.4 no. 2: Find the bottle of wine in the kitchen."
world: thesis_house
seed: 1
commands:
  - say: Find the bottle of wine in the kitchen.
    user: {truthful: bottle_of_wine}
    expect:
      - found: bottle_of_wine
