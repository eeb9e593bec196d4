# Thesis Table 2.4, command 4: toys have no usual place; the robot asks.
# The teddy bear is pinned to the sofa, so that a toy is in the living room whatever the seed.
episode: t24_4_find_a_toy
label: "Table 2.4 no. 4: Find a toy in the living room."
world: thesis_house
seed: 1
place:
  teddy_bear: {on: sofa}
commands:
  - say: Find a toy in the living room.
    user: {truthful: teddy_bear}
    expect:
      - found: teddy_bear
