# Questions about the home in the shared house: three flatmates (Anna, Ben, Chloe), each
# with things of their own ("anna's mug"), a shared kitchen and a common room. Format: README.md.
house: shared_house
kind: question
cases:
  - say: where is anna's mug?
    expect: {answer: where, about: anna_mug, places: [mug_rack], status: known, says: [anna's mug is on the mug rack],
             never: [the anna's]}
  - say: Where's Ben's mug?
    expect: {answer: where, about: ben_mug, status: default, places: [mug_rack], says: [ben's mug]}
  - say: any idea where chloe's laptop is
    expect: {answer: where, about: laptop, status: default}
  - say: where does the red mug go
    expect: {answer: usual_place, about: anna_mug, places: [mug_rack]}
  - say: what's on the mug rack?
    expect: {answer: contents, things: [anna_mug], not_things: [ben_mug]}
  - say: what is in the bathroom cabinet
    expect: {answer: contents, things: [shampoo]}
  - say: Is there a candle?
    expect: {answer: exists, says: ["yes", candle]}
  - say: do we have any headphones
    expect: {answer: exists, about: headphones, says: ["yes"]}
  - say: how many mugs are there
    expect: {answer: count, count: 2, things: [anna_mug, ben_mug]}
  - say: What is in Anna's room?
    expect: {answer: contents, says: [anna's room], never: [the anna's]}
  - say: where is the washing-up liquid now
    expect: {answer: where, places: [kitchen_counter], status: known}
  - say: where does the bucket go?
    expect: {answer: usual_place, places: [utility_locker], status: default}
  - say: what's a vase
    expect: {answer: definition, says: [a vase is a kind of]}
  - say: Where is Chloe?
    expect: {ok: false, says: [people]}
  # ---- a class with no individual here: its usual place from the class axioms, or none --
  - say: where do plates go
    expect: {answer: usual_place, about: Plate, status: unknown, says: [don't know of a usual place]}
