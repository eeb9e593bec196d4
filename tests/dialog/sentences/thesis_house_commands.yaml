# Commands as people say them in the thesis house (issue 14): synonyms, polite and indirect
# forms, several things, a class by its use, misspellings ("did you mean"), pronouns across
# sentences. Written for this set, not taken from the thesis.
house: thesis_house
kind: command
cases:
- say: Could you fetch me the milk?
  expect:
    goals:
    - action: bring
      object: milk
    objects:
    - milk
- say: fetch the orange juice
  expect:
    goals:
    - action: bring
      object: juice
    objects:
    - juice
- say: grab the remote control
  expect:
    goals:
    - action: get
      object: remote_control
- say: Grab me the remote control please
  expect:
    goals:
    - action: bring
      object: remote_control
- say: hand me the lipstick
  expect:
    goals:
    - action: bring
      object: lipstick
- say: Pass me the pen please
  expect:
    goals:
    - action: bring
      object: pen
- say: pass the notebook to me
  expect:
    goals:
    - action: bring
      object: notebook
- say: can you bring me the laptop
  expect:
    goals:
    - action: bring
      object: laptop
- say: Robot, bring me the dictionary.
  expect:
    goals:
    - action: bring
      object: dictionary
- say: please bring me the comic book
  expect:
    goals:
    - action: bring
      object: comic_book
- say: bring me the photo album thanks
  expect:
    goals:
    - action: bring
      object: photo_album
- say: I need the novel
  expect:
    goals:
    - action: bring
      object: novel
- say: i need the bread
  expect:
    goals:
    - action: bring
      object: bread
- say: I'd like the bottle of water
  expect:
    goals:
    - action: bring
      object: bottle_of_water
- say: I’d like the soda, thank you
  expect:
    goals:
    - action: bring
      object: soda
- say: I would like the cereal.
  expect:
    goals:
    - action: bring
      object: cereal
- say: I want the bag of chips
  expect:
    goals:
    - action: bring
      object: chips
- say: Can I have an apple?
  expect:
    goals:
    - action: bring
      object: Apple
    objects:
    - apple
- say: can i have the banana please
  expect:
    goals:
    - action: bring
      object: banana
- say: May I have the orange
  expect:
    goals:
    - action: bring
      object: orange
- say: Could I please have the glass
  expect:
    goals:
    - action: bring
      object: glass
- say: Would you mind bringing me the mug?
  expect:
    goals:
    - action: bring
      object: mug
- say: do you mind fetching me the plate
  expect:
    goals:
    - action: bring
      object: plate
- say: Hey robot, could you get me the spoon?
  expect:
    goals:
    - action: bring
      object: spoon
- say: hi robot, bring me the fork
  expect:
    goals:
    - action: bring
      object: fork
- say: I want you to bring me the bowl
  expect:
    goals:
    - action: bring
      object: bowl
- say: Please could you fetch the laundry soap
  expect:
    goals:
    - action: bring
      object: laundry_soap
- say: Get the dishwashing soap for me
  expect:
    goals:
    - action: bring
      object: dishwashing_soap
- say: get the makeup for me, thanks!
  expect:
    goals:
    - action: bring
      object: makeup
- say: Take the remote control to me
  expect:
    goals:
    - action: bring
      object: remote_control
- say: carry the notebook to me
  expect:
    goals:
    - action: bring
      object: notebook
- say: Deliver the bottle of wine to me
  expect:
    goals:
    - action: bring
      object: bottle_of_wine
- say: deliver the soda to the coffee table
  expect:
    goals:
    - action: deliver
      object: soda
      destination: coffee_table
- say: carry the laptop to the dining table
  expect:
    goals:
    - action: deliver
      object: laptop
      destination: dining_table
- say: Take the pen to the nightstand
  expect:
    goals:
    - action: deliver
      object: pen
      destination: nightstand
- say: put the mug on the kitchen table
  expect:
    goals:
    - action: place
      object: mug
      destination: kitchen_table
- say: set the plate on the dining table
  expect:
    goals:
    - action: place
      object: plate
      destination: dining_table
- say: leave the novel on the sofa
  expect:
    goals:
    - action: place
      object: novel
      destination: sofa
- say: pick up the glass
  expect:
    goals:
    - action: get
      object: glass
- say: pick the spoon up
  expect:
    goals:
    - action: get
      object: spoon
- say: grab the apple from the kitchen table
  expect:
    goals:
    - action: get
      object: apple
      source: kitchen_table
- say: Search for the lipstick
  expect:
    goals:
    - action: find
      object: lipstick
- say: look for the notebook on the desk
  expect:
    goals:
    - action: find
      object: notebook
      source: desk
- say: locate the bread
  expect:
    goals:
    - action: find
      object: bread
- say: find the juice in the fridge
  expect:
    goals:
    - action: find
      object: juice
      source: fridge
- say: find the remote control for me
  expect:
    goals:
    - action: find
      object: remote_control
- say: go to the kitchen
  expect:
    goals:
    - action: go
      destination: kitchen
- say: move to the bedroom please
  expect:
    goals:
    - action: go
      destination: bedroom
- say: Head to the lobby
  expect:
    goals:
    - action: go
      destination: lobby
- say: could you go to the living room
  expect:
    goals:
    - action: go
      destination: living_room
- say: Bring me a book and a cup
  answers:
  - the novel
  - the red one
  expect:
    goals:
    - action: bring
      object: Book
    - action: bring
      object: Cup
    objects:
    - novel
    - red_cup
- say: bring me the milk and the orange juice
  expect:
    goals:
    - action: bring
      object: milk
    - action: bring
      object: juice
    objects:
    - milk
    - juice
- say: I need the pen and the notebook
  expect:
    goals:
    - action: bring
      object: pen
    - action: bring
      object: notebook
    objects:
    - pen
    - notebook
- say: find the mug, the plate and the glass
  expect:
    goals:
    - action: find
      object: mug
    - action: find
      object: plate
    - action: find
      object: glass
- say: Find the bread and the cereal
  expect:
    goals:
    - action: find
      object: bread
    - action: find
      object: cereal
- say: put the mug and the glass on the kitchen table
  expect:
    goals:
    - action: place
      object: mug
      destination: kitchen_table
    - action: place
      object: glass
      destination: kitchen_table
- say: Bring me something to drink
  answers:
  - the milk
  expect:
    goals:
    - action: bring
      object: Drink
    objects:
    - milk
- say: could you fetch me something to drink
  answers:
  - the soda
  expect:
    goals:
    - action: bring
      object: Drink
    objects:
    - soda
- say: I'd like something to eat
  answers:
  - the banana
  expect:
    goals:
    - action: bring
      object: Food
    objects:
    - banana
- say: bring me something to read
  answers:
  - the dictionary
  expect:
    goals:
    - action: bring
      object: Book
    objects:
    - dictionary
- say: fetch me anything to write with
  expect:
    goals:
    - action: bring
      object: Pen
    objects:
    - pen
- say: I want a drink
  answers:
  - the bottle of water
  expect:
    goals:
    - action: bring
      object: Drink
    objects:
    - bottle_of_water
- say: Find the bottel of wine
  answers:
  - 'yes'
  expect:
    goals:
    - action: find
      object: bottle_of_wine
- say: bring me the mlik
  answers:
  - yes please
  expect:
    goals:
    - action: bring
      object: milk
- say: Go to the kitchn
  answers:
  - 'yes'
  expect:
    goals:
    - action: go
      destination: kitchen
- say: go to the bedrom
  answers:
  - yep
  expect:
    goals:
    - action: go
      destination: bedroom
- say: fetch the dictionery
  answers:
  - 'yes'
  expect:
    goals:
    - action: bring
      object: dictionary
- say: find the remote controll
  answers:
  - 'yes'
  expect:
    goals:
    - action: find
      object: remote_control
- say: I need the lipstik
  answers:
  - 'yes'
  expect:
    goals:
    - action: bring
      object: lipstick
- say: bring me the banan
  answers:
  - yeah
  expect:
    goals:
    - action: bring
      object: banana
- say:
  - Find the bottle of wine
  - Bring it to me
  expect:
    goals:
    - action: bring
      object: bottle_of_wine
    objects:
    - bottle_of_wine
- say:
  - find the novel
  - deliver it to me
  expect:
    goals:
    - action: bring
      object: novel
    objects:
    - novel
- say:
  - Look for the milk
  - put it on the kitchen table
  expect:
    goals:
    - action: place
      object: milk
      destination: kitchen_table
- say:
  - find the milk and the orange juice
  - bring them to me
  expect:
    goals:
    - action: bring
      object: milk
    - action: bring
      object: juice
    objects:
    - milk
    - juice
- say:
  - Find a book
  - Bring it to me
  answers:
  - the dictionary
  expect:
    goals:
    - action: bring
      object: dictionary
    objects:
    - dictionary
- say:
  - Go to the kitchen
  - Bring me the milk
  expect:
    goals:
    - action: bring
      object: milk
    objects:
    - milk
- say: put the milk away
  expect:
    goals:
    - action: place
      object: milk
    places:
    - fridge
- say:
  - Find the book
  - bring it to me
  answers:
  - the living room one
  expect:
    goals:
    - action: bring
      object: book
    places:
    - living_room_shelf
- say:
  - Where is the remote control?
  - bring it to me
  expect:
    goals:
    - action: bring
      object: remote_control
    objects:
    - remote_control
- say:
  - where's the laptop
  - could you fetch it for me
  expect:
    goals:
    - action: bring
      object: laptop
    objects:
    - laptop
- say: could you put away the orange juice
  expect:
    goals:
    - action: place
      object: juice
- say: put away the mug
  answers:
  - the sideboard
  expect:
    goals:
    - action: place
      object: mug
- say: bring the novel over here
  expect:
    goals:
    - action: bring
      object: novel
    objects:
    - novel
- say: Take the bread here please
  expect:
    goals:
    - action: bring
      object: bread
# words spelt as they sound (a phonetic key, not only the letters): asked, never corrected
- say: Find the bokks
  answers:
  - 'yes'
  - in the bedroom
  expect:
    goals:
    - action: find
      object: book
    places:
    - bedroom_shelf
- say: could you fetch me the kup
  answers:
  - yeah
  - the red one
  expect:
    objects:
    - red_cup
- say: hand me the fone
  answers:
  - 'yes'
  expect:
    # the cellphone's place is unknown: the plan then asks where, unanswered here
    ok: false
    goals:
    - action: bring
      object: cellphone
# a serving said by its vessel: what is served is fetched ("a glass of water": the water)
- say: bring me a glass of water
  answers:
  - the bottle of water
  expect:
    goals:
    - action: bring
      object: Water
    objects:
    - bottle_of_water
- say: Could I have a glass of milk please
  expect:
    objects:
    - milk
- say: get me a glass of the orange juice
  expect:
    goals:
    - action: bring
      object: juice
- say: I'd love a bowl of cereal
  expect:
    objects:
    - cereal
# handing over: "hand over the X", "hand me over the X", "pass the X over"
- say: hand over the remote control
  expect:
    goals:
    - action: bring
      object: remote_control
- say: Hand me over the lipstick please
  expect:
    goals:
    - action: bring
      object: lipstick
- say: could you pass the pen over
  expect:
    goals:
    - action: bring
      object: pen
- say: hand the book over
  answers:
  - the bedroom one
  expect:
    goals:
    - action: bring
      object: book
    places:
    - bedroom_shelf
