# What people tell the robot about where things are in the small flat (issue 16). Format:
# README.md in this folder; the checker: server/homekb/testing/memory_checks.py. Cases share
# the flat's KB in file order: each conversation uses a thing no earlier case talks about.
house: small_flat
kind: statement
cases:
  - say: I put the keys on the shoe rack
    expect: {object: keys, place: shoe_rack}
  - say: I left the stapler on the desk.
    expect: {object: stapler, place: desk}
  - say: the charger's on the bedside table now
    expect: {object: charger, place: nightstand}
  - say: The milk is finished
    expect: {object: milk, gone: true}
  - say: I put the towel in the bathroom
    expect: {object: towel, place: bathroom}
  - say: I've put the sponge in the microwave
    expect: {object: sponge, place: microwave, says: [in the microwave]}
  - say:
      - "I put the cookbook on the counter"
      - "Bring me the cookbook"
    expect: {kind: command, place: worktop, asks: []}
  - say:
      - "I put the rag on the hall table"
      - "Bring me the rag"
    expect: {kind: command, place: hall_table, fallback: worktop}
  - say:
      - "I moved the novel to the bookshelf"
      - "Where did you see the novel last?"
    expect: {kind: question, answer: where_seen, says: [not seen the novel]}
  - say:
      - "I put the apple on the desk at 8:00"
      - "Where was the apple at 8:00?"
    expect: {kind: question, answer: was_at, object: apple, place: desk}
  - say:
      - "The banana is on the hall table"
      - "What happened to the banana?"
    expect: {kind: question, answer: happened, says: [hall table]}
  - say: What did you see on the worktop?
    expect: {kind: question, answer: seen_at, says: [not seen anything on the worktop]}
  - say: Where was the towel at step 2?
    expect: {kind: question, answer: was_at, says: [did not see the towel at step 2]}
  - say: what did you see on the desk during step three
    expect: {kind: question, answer: seen_at, says: [not seen anything on the desk at step 3]}
  - say:
      - "we're out of dish soap"
      - "what happened to the dish soap"
    expect: {kind: question, answer: happened, says: [finished]}
  - say: I put the toothbrush on the ceiling
    expect: {ok: false, says: [ceiling]}
