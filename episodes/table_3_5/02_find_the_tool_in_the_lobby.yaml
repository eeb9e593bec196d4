# Table 3.5, command 8: the wrench is learned from a picture with no word of where it
# is, and really lies on the lobby table. "The tool" now covers it (the learning hung it
# under hand tool, a kind of tool), so the robot asks which tool, then the furniture in
# the lobby, and the camera must see it there.
episode: t35_8_find_the_tool_in_the_lobby
label: "Table 3.5 no. 8, with the wrench as the tool (00_all_eight has the drill): Find the tool in the lobby."
world: thesis_house
seed: 2
learn:
  - name: wrench
    image: tuxpaint:household/tools/wrench.png
    truth: {on: lobby_table}
commands:
  - say: Find the tool in the lobby.
    user: {truthful: wrench}
    expect:
      - found: wrench
      - robot_in: lobby
