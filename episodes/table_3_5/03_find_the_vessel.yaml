# Thesis Table 3.5, command 6 (Figure 3.15): the pitcher is learned from a picture and the
# user says where it is ("on the kitchen table"); "Find the vessel" names it by a hypernym
# of its sense, and the robot goes straight there.
episode: t35_6_find_the_vessel
label: "Table 3.5 no. 6: Find the vessel."
world: thesis_house
seed: 3
learn:
  - name: pitcher
    image: tuxpaint:household/dishes/pitcher_small.png
    where: on the kitchen table
    answers: [an ewer]              # "Is it a hurler or an ewer?"
commands:
  - say: Find the vessel.
    user: {truthful: pitcher}
    expect:
      - found: pitcher
