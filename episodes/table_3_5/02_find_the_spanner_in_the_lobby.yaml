# After Table 3.5, command 8 ("Find the tool in the lobby"): the wrench is learned from a
# picture with no word of where it is, and really lies on the lobby table. The command
# names it by a WordNet synonym the learning added ("spanner") and gives the room; the
# robot asks for the furniture, and the camera must see it there.
# (The thesis's own wording, "the tool", does not reach the wrench yet: the learned wrench
# hangs from knowrob:HandTool, which is not under home:Tool in the KB.)
episode: t35_8_find_the_spanner_in_the_lobby
label: "After Table 3.5 no. 8: Find the spanner in the lobby."
world: thesis_house
seed: 2
learn:
  - name: wrench
    image: tuxpaint:household/tools/wrench.png
    truth: {on: lobby_table}
commands:
  - say: Find the spanner in the lobby.
    user: {truthful: wrench}
    expect:
      - found: wrench
      - robot_in: lobby
