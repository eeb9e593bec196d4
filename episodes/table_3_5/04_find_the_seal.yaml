# Thesis Table 3.5, command 5 (Figure 3.15, dialog 5): the washer is learned from a drawn
# picture (a grey ring: images/washer.png, the same drawing as tests/test_learning_learner.py)
# in its seal sense, and really lies on the armchair. "Find the seal" reaches the washer;
# the KB does not know where it is, so the robot asks the truthful user.
episode: t35_5_find_the_seal
label: "Table 3.5 no. 5: Find the seal."
world: thesis_house
seed: 4
learn:
  - name: washer
    image: images/washer.png
    ask: always                       # confirm the sense: the pictures alone pick the washing machine
    answers: [no, a flat disk that prevents leakage]
    truth: {on: armchair}
commands:
  - say: Find the seal.
    user: {truthful: washer}
    expect:
      - found: washer
