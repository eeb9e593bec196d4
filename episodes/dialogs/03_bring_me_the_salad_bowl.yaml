# Thesis section 2.3.3.2: the salad bowl has no default place -- "Where can I find the
# salad bowl?" The user answers with the room first, then the furniture, as in the thesis.
episode: dialog_bring_me_the_salad_bowl
label: "2.3.3.2: Bring me the salad bowl."
world: thesis_house
seed: 1
place:
  salad_bowl: {on: kitchen_table}
commands:
  - say: Bring me the salad bowl.
    user: {keyed: {general_pos: [the kitchen], specific_pos: [on the kitchen table]}}
expect:
  - person_has: salad_bowl
