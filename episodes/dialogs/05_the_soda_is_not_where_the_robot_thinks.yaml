# Belief versus truth (thesis Table 2.5): the KB believes the soda is on the sideboard,
# but it is on the dining table. The robot does not see it where it expected, asks
# "Do you know where I can find it?", searches the room it is told, and writes what it
# saw to the KB; the next command goes straight to the dining table.
episode: dialog_soda_not_where_expected
label: "Table 2.5: the soda is not where the robot thinks"
world: thesis_house
seed: 1
place:
  soda: {on: dining_table}
commands:
  - say: Find the soda.
    user: {truthful: soda}
    expect:
      - found: soda
      - believed: soda
        at: dining_table
  - say: Bring me the soda.
    user: {truthful: soda}
expect:
  - person_has: soda
