# What people tell the robot about where things are in the thesis house (issue 16), and the
# history questions and commands that follow. Format and the statement checker's expect
# keys: README.md in this folder and server/homekb/testing/memory_checks.py. Cases share the
# house's KB in file order: each conversation uses a thing no earlier case talks about.
house: thesis_house
kind: statement
cases:
  # ---- statements: kept as the user's claims ----------------------------------------------
  - say: I put the keys on the lobby table
    expect: {object: keys, place: lobby_table, says: [lobby table]}
  - say: I've just put my wallet on the nightstand.
    expect: {object: wallet, place: nightstand}
  - say: The remote control is on the sofa now
    expect: {object: remote_control, place: sofa, says: [remote control is on the sofa]}
  - say: the soda's on the dining table
    expect: {object: soda, place: dining_table}
  - say: Robot, the milk is finished
    expect: {object: milk, gone: true, says: [finished]}
  - say: we're out of juice
    expect: {object: juice, gone: true}
  - say: I moved the dictionary to the shelf in the living room
    expect: {object: dictionary, place: living_room_shelf, says: [moved the dictionary]}
  - say: i left the cellphone on the kitchen table
    expect: {object: cellphone, place: kitchen_table}
  - say: The hammer is in the lobby
    expect: {object: hammer, place: lobby, says: [in the lobby]}
  - say: just so you know, I put the comic book on the armchair
    expect: {object: comic_book, place: armchair}
  # ---- a statement, then a command that uses it -----------------------------------------
  - say:
      - "I put the laptop on the bed"
      - "Find the laptop"
    expect: {kind: command, place: bed, fallback: desk, asks: []}
  - say:
      - "The newspaper is on the sideboard"
      - "Bring me the newspaper"
    expect: {kind: command, place: sideboard, asks: []}
  # ---- a statement, then a history question ---------------------------------------------
  - say:
      - "I put the teddy bear on the bed at 9:00"
      - "Where was the teddy bear at 9:00?"
    expect: {kind: question, answer: was_at, object: teddy_bear, place: bed, says: [you told me so]}
  - say:
      - "The ball is on the armchair"
      - "What happened to the ball?"
    expect: {kind: question, answer: happened, object: ball, says: [you said it was on the armchair]}
  - say:
      - "I put the notebook on the dresser"
      - "I moved the notebook to the kitchen table"
      - "what happened to the notebook"
    expect: {kind: question, answer: happened, says: [dresser, kitchen table, desk]}
  - say: When did you last see the toy car?
    expect: {kind: question, answer: last_seen, object: toy_car, says: [not seen the toy car]}
  - say: What did you see on the washing machine?
    expect: {kind: question, answer: seen_at, place: washing_machine, says: [not seen anything on the washing machine]}
  - say:
      - "I put the pen on the dresser"
      - "Where is the pen?"
    expect: {kind: question, says: [dresser]}
  # ---- statements it cannot keep, said so ----------------------------------------------
  - say: I put the flurb on the sofa
    expect: {ok: false, says: [flurb]}
  - say: I put the mug on the shelf
    expect: {ok: false, says: [which shelf, bedroom, living room]}
  - say: the lipstick is on the moon
    expect: {ok: false, says: [moon]}
