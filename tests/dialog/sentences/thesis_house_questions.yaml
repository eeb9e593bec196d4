# Questions about the home in the thesis house, phrased as different people ask them:
# contractions, lower case, no question mark, "whereabouts", "any idea", polite leads.
# Format and the question checker's expect keys: README.md in this folder.
house: thesis_house
kind: question
cases:
  # ---- where is it now (known places; the book only by its default place) -------------
  - say: Where is the remote control?
    expect: {answer: where, about: remote_control, places: [coffee_table], status: known}
  - say: where's the remote
    expect: {answer: where, about: remote_control, places: [coffee_table], status: known}
  - say: Whereabouts is the laptop?
    expect: {answer: where, about: laptop, places: [desk], status: known}
  - say: any idea where the milk is
    expect: {answer: where, about: milk, places: [fridge], status: known, says: [in the fridge]}
  - say: Could you tell me where the bottle of wine is?
    expect: {answer: where, about: bottle_of_wine, places: [kitchen_counter], status: known}
  - say: do you know where the soda is?
    expect: {answer: where, about: soda, places: [sideboard], says: [soda is on the sideboard]}
  - say: WHERE IS THE LIPSTICK
    expect: {answer: where, about: lipstick, places: [dresser], status: known}
  - say: where can i find the pen
    expect: {answer: where, about: pen, places: [desk], status: known}
  - say: Where's the bread?
    expect: {answer: where, about: bread, places: [kitchen_counter], status: known}
  - say: where are the chips
    expect: {answer: where, about: chips, places: [kitchen_cabinet], says: [bag of chips is in the kitchen cabinet]}
  - say: Robot, where is the novel, please?
    expect: {answer: where, about: novel, places: [living_room_shelf], status: known}
  - say: where is the book
    expect: {answer: where, about: book, places: [bedroom_shelf, living_room_shelf], status: default,
             says: [usually], never: [is on the]}
  - say: Where's my book?
    expect: {answer: where, about: book, status: default, says: [don't know where the book is now]}
  - say: where is the salad bowl?
    expect: {answer: where, about: salad_bowl, status: unknown, says: [don't know where the salad bowl is]}
  - say: Where are my keys?
    expect: {answer: where, about: keys, status: unknown, says: [keys are, them]}
  - say: where did I leave my wallet
    expect: {answer: where, about: wallet, status: unknown}
  - say: Whereabouts is my phone?
    expect: {answer: where, about: cellphone, status: unknown}
  - say: where is the cup
    expect: {answer: where, about: Cup, places: [kitchen_table, dining_table], things: [red_cup, blue_cup],
             says: [red cup, blue cup]}
  - say: Where are the cups?
    expect: {answer: where, things: [red_cup, blue_cup], says: [cups]}
  - say: where is the orange juice right now
    expect: {answer: where, about: juice, places: [fridge], status: known}
  - say: Where is the sofa?
    expect: {answer: where, about: sofa, places: [living_room], says: [sofa is in the living room]}
  - say: where's the fridge
    expect: {answer: where, about: fridge, places: [kitchen]}
  - say: Where is the durian?
    expect: {answer: where, status: unknown, says: [don't know what a durian is, learn]}
  - say: Where do towels go?
    expect: {answer: usual_place, status: unknown, says: [don't know what towels are]}
  - say: tell me where the dictionary is
    expect: {answer: where, about: dictionary, places: [bedroom_shelf]}
  - say: I wonder where the apple is
    expect: {answer: where, about: apple, places: [kitchen_table]}
  - say: ["Find the bottle of water", "where is it?"]
    expect: {answer: where, about: bottle_of_water, places: [dining_table]}

  - say: where is the bottel of wine
    answers: ["yes"]
    expect: {answer: where, about: bottle_of_wine, places: [kitchen_counter], status: known}
  - say: Where's the remote controll?
    answers: [yes please]
    expect: {answer: where, about: remote_control, places: [coffee_table]}
  - say: where is the kup
    answers: ['yes']
    expect: {answer: where, places: [dining_table, kitchen_table], says: [2 cups]}
  - say: What's on the shelf?
    expect: {answer: contents, things: [comic_book, dictionary, novel, photo_album, Book], not_things: [book], says: [book usually goes there]}
  - say: what is on the shelf in the bedroom
    expect: {answer: contents, things: [comic_book, dictionary, Book], not_things: [novel, book], says: [usually goes there too]}
  - say: Where is Michael?
    expect: {ok: false, says: [people]}

  # ---- where does it usually go (default places) -----------------------------------
  - say: Where do books go?
    expect: {answer: usual_place, places: [bedroom_shelf, living_room_shelf], status: default, says: [books usually go]}
  - say: where does the milk usually live
    expect: {answer: usual_place, about: milk, places: [fridge], status: default, says: [usually goes in the fridge]}
  - say: Where should I put the mug?
    expect: {answer: usual_place, about: mug, places: [kitchen_cabinet], status: default}
  - say: where are plates kept
    expect: {answer: usual_place, places: [kitchen_cabinet], status: default}
  - say: Where do we keep the cereal?
    expect: {answer: usual_place, about: cereal, places: [kitchen_cabinet], status: default}
  - say: where is the book supposed to be
    expect: {answer: usual_place, about: book, places: [bedroom_shelf, living_room_shelf], status: default}
  - say: Where does the laundry soap belong?
    expect: {answer: usual_place, about: laundry_soap, status: default}
  - say: where do the keys usually go
    expect: {answer: usual_place, about: keys, says: [don't know of a usual place]}
  - say: where is the juice normally kept?
    expect: {answer: usual_place, about: juice, places: [fridge], status: default}
  - say: Where do toys go?
    expect: {answer: usual_place, says: [don't know of a usual place for toys]}
  - say: do you know where spoons go
    expect: {answer: usual_place, places: [kitchen_cabinet], status: default}

  # ---- what is on / in a place ---------------------------------------------------------
  - say: What's on the dining table?
    expect: {answer: contents, things: [blue_cup, bottle_of_water, orange], not_things: [wallet]}
  - say: what is in the fridge
    expect: {answer: contents, things: [milk, juice], count: 2, says: [milk, orange juice]}
  - say: What's in the kitchen?
    expect: {answer: contents, things: [milk, apple, red_cup, bread], not_things: [sofa, soda]}
  - say: what is there on the coffee table?
    expect: {answer: contents, things: [remote_control], not_things: [newspaper]}
  - say: Is there anything on the desk?
    expect: {answer: contents, things: [laptop, pen, notebook], count: 3}
  - say: what do we have in the fridge
    expect: {answer: contents, things: [milk, juice]}
  - say: anything on the dresser?
    expect: {answer: contents, things: [makeup, lipstick]}
  - say: What things are on the sideboard?
    expect: {answer: contents, things: [soda], count: 1, says: [there is a soda]}
  - say: whats on the kitchen counter
    expect: {answer: contents, things: [bread, bottle_of_wine]}
  - say: Could you tell me what's inside the kitchen cabinet?
    expect: {answer: contents, things: [mug, plate, glass, cereal]}
  - say: what is on the shelf
    expect: {answer: contents, things: [novel, photo_album, comic_book, dictionary]}
  - say: What's on the bed?
    expect: {answer: contents, count: 0, says: [nothing on the bed]}
  - say: what is in the lobby
    expect: {answer: contents, things: [laundry_soap], not_things: [milk]}
  - say: What is on the garage shelf?
    expect: {answer: contents, status: unknown, says: [don't know a place]}

  # ---- is there / do we have ------------------------------------------------------------
  - say: Is there any milk?
    expect: {answer: exists, about: Milk, places: [fridge], says: ["yes", there is milk], never: [a milk]}
  - say: do we have soda
    expect: {answer: exists, about: soda, places: [sideboard], says: ["yes"]}
  - say: Have we got any orange juice?
    expect: {answer: exists, about: juice, says: ["yes", orange juice]}
  - say: got any bread?
    expect: {answer: exists, about: bread, says: ["yes", there is bread]}
  - say: is there an apple in the kitchen
    expect: {answer: exists, places: [kitchen], says: ["yes"]}
  - say: Is there any milk in the bedroom?
    expect: {answer: exists, about: milk, count: 0, says: ["no", fridge]}
  - say: are there any books on the shelf
    expect: {answer: exists, count: 4, says: ["yes", 4 books]}
  - say: are there cups in the kitchen?
    expect: {answer: exists, things: [red_cup], says: ["yes"]}
  - say: Do we have any pizza?
    expect: {answer: exists, says: [don't know what a pizza is]}
  - say: Is there a hammer?
    expect: {answer: exists, about: hammer, says: ["yes", don't know where]}
  - say: any bananas left?
    expect: {answer: exists, says: ["yes"]}
  - say: do we still have cereal
    expect: {answer: exists, about: cereal, says: ["yes", there is cereal]}
  - say: is there wine?
    expect: {answer: exists, says: ["yes"]}
  - say: Is there a book in the living room?
    expect: {answer: exists, says: ["yes"], things: [novel, photo_album]}

  # ---- how many --------------------------------------------------------------------
  - say: How many cups are in the kitchen?
    expect: {answer: count, things: [red_cup], not_things: [blue_cup], says: [in the kitchen]}
  - say: how many books are there
    expect: {answer: count, count: 5, says: [5 books]}
  - say: How many books do we have?
    expect: {answer: count, count: 5}
  - say: how many apples are on the kitchen table
    expect: {answer: count, count: 1, says: [there is one apple]}
  - say: how many books are on the shelf in the bedroom?
    expect: {answer: count, count: 2, things: [comic_book, dictionary]}
  - say: How many drinks are in the fridge?
    expect: {answer: count, count: 2, things: [milk, juice]}
  - say: how many oranges are in the bedroom
    expect: {answer: count, count: 0, says: [no oranges]}
  - say: how many spoons do we have
    expect: {answer: count, count: 1}
  - say: How many things are on the desk?
    expect: {answer: count, count: 3, things: [laptop, pen, notebook]}

  # ---- what is it -----------------------------------------------------------------
  - say: What is a durian?
    expect: {answer: definition, status: unknown, says: [don't know what a durian is, picture]}
  - say: what's a cup
    expect: {answer: definition, about: Cup, says: [drinking vessel]}
  - say: What kind of thing is a teddy bear?
    expect: {answer: definition, about: TeddyBear, says: [a teddy bear is a kind of]}
  - say: what does sideboard mean
    expect: {answer: definition, about: Sideboard, says: [kind of]}
  - say: what are books
    expect: {answer: definition, about: Book, says: [a book is]}
  - say: tell me about the novel
    expect: {answer: definition, about: novel, says: [the novel is a book]}
  - say: do you know what a flurbnik is?
    expect: {answer: definition, status: unknown, says: [flurbnik]}

  # ---- is it there -------------------------------------------------------------------
  - say: Is the milk in the fridge?
    expect: {answer: where, about: milk, says: ["yes"]}
  - say: is the soda on the coffee table
    expect: {answer: where, about: soda, says: ["no", sideboard]}
  - say: is the book on the shelf
    expect: {answer: where, about: book, status: default, says: [probably]}

  # ---- why, after a plan in the same conversation ---------------------------------------
  - say: ["Bring me the book", "Why the shelf?"]
    answers: [in the bedroom]
    expect: {answer: why, places: [bedroom_shelf], status: default, says: [bookshelf, usually]}
  - say: ["Bring me the book", "why there?"]
    answers: [the one in the living room]
    expect: {answer: why, status: default, says: [bookshelf]}
  - say: ["Find the bottle of wine", "Why did you go to the kitchen?"]
    expect: {answer: why, places: [kitchen_counter], status: known, says: [i know the bottle of wine]}
  - say: ["Go to the living room, take the soda, and place it on the coffee table", "why the coffee table?"]
    expect: {answer: why, places: [coffee_table], says: [you asked me]}
  - say: ["Go to the kitchen", "why the kitchen?"]
    expect: {answer: why, places: [kitchen], says: [you asked me to go to the kitchen]}
  - say: Why the shelf?
    expect: {answer: why, status: unknown, says: [not chosen any place]}
  - say: ["Find the milk", "why did you choose the bedroom?"]
    expect: {answer: why, status: unknown, says: [did not choose]}

  # ---- people are out of scope, said plainly --------------------------------------------
  - say: how many people are in the kitchen?
    expect: {ok: false, says: [people]}
