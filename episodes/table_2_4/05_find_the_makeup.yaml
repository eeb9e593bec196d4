# Thesis Table 2.4, command 5: the KB knows where the makeup is.
episode: t24_5_find_the_makeup
label: "Table 2.4 no. 5: Find the makeup."
world: thesis_house
seed: 1
commands:
  - say: Find the makeup.
    user: {truthful: makeup}
    expect:
      - found: makeup
