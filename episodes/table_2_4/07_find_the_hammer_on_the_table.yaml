# Thesis Table 2.4, command 7: "on the table" -- which table? The hammer is pinned to the
# lobby table (a tools' place has no default), so the command's premise holds for any seed.
episode: t24_7_find_the_hammer
label: "Table 2.4 no. 7: Find the hammer on the table."
world: thesis_house
seed: 1
place:
  hammer: {on: lobby_table}
commands:
  - say: Find the hammer on the table.
    user: {truthful: hammer}
    expect:
      - found: hammer
