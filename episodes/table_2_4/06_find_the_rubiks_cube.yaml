# Thesis Table 2.4, command 6: the Rubik's cube is somewhere (random per seed); the robot asks.
episode: t24_6_find_the_rubiks_cube
label: "Table 2.4 no. 6: Find the Rubik's cube."
world: thesis_house
seed: 1
commands:
  - say: Find the Rubik's cube.
    user: {truthful: rubiks_cube}
    expect:
      - found: rubiks_cube
