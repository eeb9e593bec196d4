# Issue 16: things move between commands. A person moves the soda while the robot does not
# look; once the user says so. Run with memory and as the robot that keeps only "now"
# (bench/bench_memory.py --episodes): questions asked and wasted looks per command.
episode: moving_soda_wanders
label: "Memory: the soda moves between the sideboard, the dining table and the kitchen table"
world: thesis_house
seed: 3
commands:
  - say: Find the soda.
    user: {truthful: soda}
  - say: Find the soda.
    moves: [{soda: dining_table}]
    user: {truthful: soda}
  - say: Find the soda.
    moves: [{soda: sideboard}]
    user: {truthful: soda}
  - say: Find the soda.
    moves: [{soda: kitchen_table}]
    tell: I moved the soda to the kitchen table
    user: {truthful: soda}
  - say: Find the soda.
    moves: [{soda: dining_table}]
    user: {truthful: soda}
expect:
  - found: soda
