# Commands as people say them in the small flat (issue 14): a house unlike the thesis's,
# with a kitchenette called "kitchen", an office, waypoints.
house: small_flat
kind: command
cases:
- say: fetch me the laptop
  expect:
    goals:
    - action: bring
      object: laptop
    objects:
    - laptop
- say: Could you bring me the stapler?
  expect:
    goals:
    - action: bring
      object: stapler
- say: I need my charger
  expect:
    goals:
    - action: bring
      object: charger
- say: i need the phone charger
  expect:
    goals:
    - action: bring
      object: PhoneCharger
    objects:
    - charger
- say: grab the sponge
  expect:
    goals:
    - action: get
      object: sponge
- say: hand me the rag
  expect:
    goals:
    - action: bring
      object: rag
- say: pass me the dish soap please
  expect:
    goals:
    - action: bring
      object: dish_soap
- say: can I have the washing-up liquid
  expect:
    goals:
    - action: bring
      object: dish_soap
- say: I'd like a banana
  expect:
    goals:
    - action: bring
      object: Banana
    objects:
    - banana
- say: Can I have the apple, please?
  expect:
    goals:
    - action: bring
      object: apple
- say: bring me the novel
  expect:
    goals:
    - action: bring
      object: novel
- say: I want the paperback
  expect:
    goals:
    - action: bring
      object: novel
- say: Would you mind fetching the towel?
  expect:
    goals:
    - action: bring
      object: towel
- say: get me my toothbrush
  expect:
    goals:
    - action: bring
      object: toothbrush
- say: bring me the milk
  expect:
    goals:
    - action: bring
      object: milk
- say: go to the bathroom
  expect:
    goals:
    - action: go
      destination: bathroom
- say: move to the office
  expect:
    goals:
    - action: go
      destination: office
- say: head to the hallway please
  expect:
    goals:
    - action: go
      destination: hallway
- say: go to the kitchen
  expect:
    goals:
    - action: go
      destination: kitchenette
- say: Go to the front door
  expect:
    goals:
    - action: go
      destination: front_door_spot
- say: go to the charging dock
  expect:
    goals:
    - action: go
      destination: dock
- say: put the apple on the worktop
  expect:
    goals:
    - action: place
      object: apple
      destination: worktop
- say: set the laptop on the bed
  expect:
    goals:
    - action: place
      object: laptop
      destination: bed
- say: carry the towel to the bed
  expect:
    goals:
    - action: deliver
      object: towel
      destination: bed
- say: take the novel to the nightstand
  expect:
    goals:
    - action: deliver
      object: novel
      destination: nightstand
- say: deliver the milk to me
  expect:
    goals:
    - action: bring
      object: milk
- say: look for the sponge in the sink cabinet
  expect:
    goals:
    - action: find
      object: sponge
      source: sink_cabinet
- say: search for the stapler
  expect:
    goals:
    - action: find
      object: stapler
- say: find the rag and the sponge
  expect:
    goals:
    - action: find
      object: rag
    - action: find
      object: sponge
- say: bring me the towel and the toothbrush
  expect:
    goals:
    - action: bring
      object: towel
    - action: bring
      object: toothbrush
    objects:
    - towel
    - toothbrush
- say: I need the apple and the banana
  expect:
    goals:
    - action: bring
      object: apple
    - action: bring
      object: banana
- say: bring me something to eat
  answers:
  - the apple
  expect:
    goals:
    - action: bring
      object: Food
    objects:
    - apple
- say: fetch me something to drink
  expect:
    goals:
    - action: bring
      object: Drink
    objects:
    - milk
- say: I'd like something to read
  answers:
  - the novel
  expect:
    goals:
    - action: bring
      object: Book
    objects:
    - novel
- say: find the stapeler
  answers:
  - 'yes'
  expect:
    goals:
    - action: find
      object: stapler
- say: bring me the tothbrush
  answers:
  - 'yes'
  expect:
    goals:
    - action: bring
      object: toothbrush
- say: go to the bathrom
  answers:
  - 'yes'
  expect:
    goals:
    - action: go
      destination: bathroom
- say: fetch the lapttop
  answers:
  - yep
  expect:
    goals:
    - action: bring
      object: laptop
- say:
  - find the towel
  - bring it to me
  expect:
    goals:
    - action: bring
      object: towel
    objects:
    - towel
- say:
  - Look for the laptop
  - put it on the desk
  expect:
    goals:
    - action: place
      object: laptop
      destination: desk
- say:
  - find the apple and the banana
  - bring them to me
  expect:
    goals:
    - action: bring
      object: apple
    - action: bring
      object: banana
    objects:
    - apple
    - banana
- say: put the milk away please
  expect:
    goals:
    - action: place
      object: milk
- say: bring the towel here
  expect:
    goals:
    - action: bring
      object: towel
# words spelt as they sound: "Did you mean the stapler?", the plan only after a yes
- say: Bring me the stapplar
  answers:
  - 'yes'
  expect:
    goals:
    - action: bring
      object: stapler
    objects:
    - stapler
- say: find the banaana
  answers:
  - yes please
  expect:
    goals:
    - action: find
      object: banana
# a serving said by its vessel, and handing over
- say: fetch me a glass of milk
  expect:
    objects:
    - milk
- say: hand over the stapler
  expect:
    goals:
    - action: bring
      object: stapler
