# Thesis section 3.7.3 whole: the robot learns the eight objects of Figure 3.11 one after
# another, each from a picture and its name, then gets the eight commands of Table 3.5.
# Pictures: the wrench and the pitcher are Debian stamps, the drill a Debian clip-art; the
# durian, sponge, nail, trunk and washer are this project's own drawings (images/), the
# offline stand-in for the thesis's printed photos on boxes (Figure 3.14). The user knows
# what each object is (`sense:`) and answers the sense question, when the robot asks one,
# as such a person would; the user of the commands knows where everything really is.
# Each word is learned with the thesis's small setting (10 images per query).
#
# Where the objects really are (as Figure 3.14, on this house's furniture): the wrench on
# the sideboard, the durian on the kitchen table, the sponge on the kitchen cabinet, the
# nail on the desk (bedroom), the washer on the armchair, the pitcher on the kitchen
# counter (the user says so while teaching it), the trunk on the bed, the drill on the
# lobby table. Only the pitcher's place is told; the durian's is inherited (fruit is kept
# on an eating table); the others must come from the command or from a question.
episode: t35_all_eight
label: "Table 3.5: learn the eight objects, then the eight commands"
world: thesis_house
seed: 35
learn:
  - name: wrench
    image: tuxpaint:household/tools/wrench.png
    sense: wrench.n.03
    images: 10
    truth: {on: sideboard}
  - name: durian
    image: images/durian.svg
    sense: durian.n.02
    images: 10
    truth: {on: kitchen_table}
  - name: sponge
    image: images/sponge.svg
    sense: sponge.n.01
    images: 10
    truth: {on: kitchen_cabinet}
  - name: nail
    image: images/nail.svg
    sense: nail.n.02
    images: 10
    truth: {on: desk}
  - name: washer
    image: images/washer.png
    sense: washer.n.02
    images: 10
    ask: always        # thesis case 3: the washing machine's round door wins on the pictures, so confirm
    truth: {on: armchair}
  - name: pitcher
    image: tuxpaint:household/dishes/pitcher_small.png
    sense: pitcher.n.02
    images: 10
    where: on the kitchen counter
  - name: trunk
    image: images/trunk.svg
    sense: trunk.n.02
    images: 10
    size: [0.4, 0.25, 0.25]
    truth: {on: bed}
  - name: drill
    image: openclipart:tools/drill_peterm_.svg
    sense: drill.n.01
    images: 10
    truth: {on: lobby_table}
commands:
  - say: Find the wrench.
    user: {truthful: wrench}
    expect:
      - found: wrench
  - say: Find the durian.
    user: {truthful: durian}
    expect:
      - found: durian
  - say: Find the sponge on the kitchen cabinet.
    user: {truthful: sponge}
    expect:
      - found: sponge
  - say: Find the nail in the bedroom.
    user: {truthful: nail}
    expect:
      - found: nail
  - say: Find the seal.
    user: {truthful: washer}
    expect:
      - found: washer
  - say: Find the vessel.
    user: {truthful: pitcher}
    expect:
      - found: pitcher
  - say: Find the luggage on the bed.
    user: {truthful: trunk}
    expect:
      - found: trunk
  - say: Find the tool in the lobby.
    user: {truthful: drill}
    expect:
      - found: drill
      - robot_in: lobby
