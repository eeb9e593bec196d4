# Thesis Table 3.5, command 1 (Figure 3.15, dialog 1): the robot learns the wrench from a
# picture, with no word of where it is; it really lies on the sideboard. "Find the
# wrench": the KB knows what a wrench is but not where, so the robot asks; the truthful
# user names the room, then the furniture, and the camera must see it there.
episode: t35_1_find_the_wrench
label: "Table 3.5 no. 1: Find the wrench."
world: thesis_house
seed: 1
learn:
  - name: wrench
    image: tuxpaint:household/tools/wrench.png
    truth: {on: sideboard}
commands:
  - say: Find the wrench.
    user: {truthful: wrench}
    expect:
      - found: wrench
      - believed: wrench
        at: sideboard
