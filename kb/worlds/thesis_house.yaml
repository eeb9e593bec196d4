# The house of the thesis experiments (Villamar Gomez & Miura 2021, section 2.4.1):
# four rooms -- kitchen, bedroom, living room with dining room, lobby -- with static
# furniture (tables, cabinets, shelves, a sofa, a bed, ...) and graspable objects (food,
# dishes, drinks, toys, tools, electronic devices, makeup, books, soaps, clutter).
#
# Most objects are where intuition (and the ontology's hasDefaultLocation) says.
# Toys, tools, personal items and clutter have no default location: the file still
# says where they really are, for the simulator, but marks them `location_known:
# false`, so the knowledge base is not told -- the robot must ask or look.
# The salad bowl is the same: "Bring me the salad bowl" makes the robot ask
# "Where can I find the salad bowl?" (thesis 2.3.3.2).
#
# Floor plan (metres, x to the east, y to the north):
#
#   y=8 +--------------+---------------------------+
#       |   bedroom    |  living room              |
#       |              D  (with the dining room)   |
#   y=4 +--------------+                           |
#       |   kitchen    |                           |
#   y=3 |              +-----------D---------------+
#       |              D  lobby                    D (front door)
#   y=0 +--------------+---------------------------+
#      x=0           x=4                          x=10
#
# Format: kb/worlds/README.md.

world: thesis_house
label: The thesis house

rooms:
  - id: kitchen
    class: Kitchen
    extent: [0, 0, 4, 4]
  - id: bedroom
    class: BedRoom
    extent: [0, 4, 4, 8]
  # "Living room with dining room": one open room that is both a living room and a
  # dining room (thesis Table 2.5: the dining table is "in the living room").
  - id: living_room
    class: [LivingRoom, DiningRoom]
    labels: [living room, dining room, living-dining room]
    extent: [4, 3, 10, 8]
  - id: lobby
    class: Lobby
    labels: [lobby, entrance hall, hall]
    extent: [4, 0, 10, 3]

doorways:
  - between: [kitchen, lobby]
    at: [4, 1.5]
    width: 0.9
  - between: [lobby, living_room]
    at: [7, 3]
    width: 1.2
  - between: [living_room, bedroom]
    at: [4, 6.5]
    width: 0.9
  - id: front_door
    between: [lobby, outside]
    at: [10, 1.5]
    width: 1.0

furniture:
  # --- kitchen ---
  - id: fridge
    class: Refrigerator
    labels: [fridge, refrigerator]
    room: kitchen
    pose: [0.4, 0.4, 0]
    size: [0.7, 0.7, 1.8]
    colour: white
  - id: kitchen_cabinet
    class: KitchenCabinet
    labels: [kitchen cabinet, cabinet]
    room: kitchen
    pose: [0.3, 2.2, 90]
    size: [2.0, 0.6, 0.9]
    colour: white
  - id: kitchen_counter
    class: Counter
    labels: [kitchen counter, counter]
    room: kitchen
    pose: [2.0, 3.7, 0]
    size: [2.0, 0.6, 0.9]
    colour: grey
  - id: sink
    class: Sink
    labels: [sink, kitchen sink]
    room: kitchen
    pose: [3.45, 3.7, 0]
    size: [0.8, 0.6, 0.9]
    colour: silver
  - id: kitchen_table
    class: [KitchenTable, HighTable]
    labels: [kitchen table, high table]
    room: kitchen
    pose: [2.0, 1.6, 0]
    size: [1.2, 0.8, 1.0]
    colour: white

  # --- lobby ---
  - id: lobby_table
    class: SideTable
    labels: [lobby table, side table]
    room: lobby
    pose: [5.0, 0.3, 0]
    size: [1.0, 0.5, 0.8]
    colour: brown
  - id: washing_machine
    class: WashingMachine
    labels: [washing machine, washer]
    room: lobby
    pose: [9.6, 2.6, 0]
    size: [0.6, 0.6, 0.85]
    colour: white

  # --- living room (with the dining room) ---
  - id: living_room_shelf
    class: Bookshelf
    labels: [shelf, bookshelf, living room shelf]
    room: living_room
    pose: [5.0, 7.8, 0]
    size: [1.2, 0.4, 1.8]
    colour: brown
  - id: television
    class: Television
    labels: [television, tv]
    room: living_room
    pose: [6.6, 7.8, 0]
    size: [1.2, 0.3, 1.0]
    colour: black
  - id: sofa
    class: Sofa
    labels: [sofa, couch]
    room: living_room
    pose: [5.3, 4.2, 0]
    size: [2.0, 0.9, 0.8]
    colour: grey
  - id: coffee_table
    class: CoffeeTable
    labels: [coffee table]
    room: living_room
    pose: [5.5, 5.4, 0]
    size: [1.0, 0.6, 0.45]
    colour: brown
  - id: armchair
    class: Armchair
    labels: [armchair]
    room: living_room
    pose: [4.5, 5.4, 0]
    size: [0.8, 0.8, 0.9]
    colour: red
  - id: dining_table
    class: DiningTable
    labels: [dining table]
    room: living_room
    pose: [7.9, 5.5, 0]          # leaves room for the robot in front of the sideboard
    size: [1.6, 0.9, 0.75]
    colour: brown
  - id: sideboard
    class: Sideboard
    labels: [sideboard]
    room: living_room
    pose: [9.75, 5.5, 90]
    size: [1.6, 0.5, 0.9]
    colour: brown

  # --- bedroom ---
  - id: bed
    class: Bed
    labels: [bed]
    room: bedroom
    pose: [1.0, 7.3, 0]
    size: [2.0, 1.4, 0.5]
    colour: blue
  - id: nightstand
    class: Nightstand
    labels: [nightstand, bedside table]
    room: bedroom
    pose: [2.3, 7.75, 0]
    size: [0.45, 0.4, 0.55]
    colour: white
  - id: bedroom_shelf
    class: Bookshelf
    labels: [shelf, bookshelf, bedroom shelf]
    room: bedroom
    pose: [0.2, 5.0, 90]
    size: [1.2, 0.4, 1.8]
    colour: white
  - id: desk
    class: Desk
    labels: [desk, office desk]
    room: bedroom
    pose: [3.0, 4.35, 0]
    size: [1.2, 0.6, 0.75]
    colour: brown
  - id: dresser
    class: Dresser
    labels: [dresser, dressing table]
    room: bedroom
    pose: [3.75, 7.6, 90]
    size: [0.8, 0.5, 0.8]
    colour: white

objects:
  # --- dishes and utensils (kitchen cabinet) ---
  - id: mug
    class: Mug
    colour: white
    in: kitchen_cabinet
    size: [0.08, 0.08, 0.1]
  - id: plate
    class: Plate
    colour: white
    in: kitchen_cabinet
    size: [0.25, 0.25, 0.02]
  - id: glass
    class: Glass
    colour: transparent
    in: kitchen_cabinet
    size: [0.07, 0.07, 0.12]
  - id: bowl
    class: Bowl
    colour: blue
    in: kitchen_cabinet
    size: [0.15, 0.15, 0.07]
  - id: spoon
    class: Spoon
    colour: silver
    in: kitchen_cabinet
    size: [0.04, 0.18, 0.02]
  - id: fork
    class: Fork
    colour: silver
    in: kitchen_cabinet
    size: [0.03, 0.19, 0.02]
  - id: red_cup               # two cups by one name: only the colour tells them apart
    class: Cup
    labels: [cup]
    colour: red
    on: kitchen_table
    size: [0.08, 0.08, 0.1]
  - id: blue_cup
    class: Cup
    labels: [cup]
    colour: blue
    on: dining_table
    size: [0.08, 0.08, 0.1]
  - id: salad_bowl            # no default location: the KB must ask where it is
    class: SaladBowl
    labels: [salad bowl]
    colour: green
    on: kitchen_table
    location_known: false
    size: [0.28, 0.28, 0.1]

  # --- food ---
  - id: apple
    class: Apple
    colour: red
    on: kitchen_table
    size: [0.08, 0.08, 0.08]
  - id: banana
    class: Banana
    colour: yellow
    on: kitchen_table
    size: [0.18, 0.05, 0.04]
  - id: orange
    class: Orange
    colour: orange
    on: dining_table
    size: [0.08, 0.08, 0.08]
  - id: bread
    class: Bread
    labels: [bread, loaf of bread]
    colour: brown
    on: kitchen_counter
    size: [0.25, 0.12, 0.1]
  - id: cereal
    class: Cereal
    labels: [cereal, box of cereal]
    colour: yellow
    in: kitchen_cabinet
    size: [0.2, 0.07, 0.3]
  - id: chips
    class: Snack
    labels: [bag of chips, chips]
    colour: orange
    in: kitchen_cabinet
    size: [0.2, 0.08, 0.28]

  # --- drinks: several, in different places ("Find a drink") ---
  - id: milk
    class: Milk
    labels: [milk, carton of milk]
    colour: white
    in: fridge
    size: [0.07, 0.07, 0.2]
  - id: juice
    class: Juice
    labels: [orange juice, juice]
    colour: orange
    in: fridge
    size: [0.07, 0.07, 0.2]
  - id: bottle_of_wine        # "Find the bottle of wine in the kitchen"
    class: BottleOfWine
    labels: [bottle of wine, wine]
    colour: red
    on: kitchen_counter
    size: [0.08, 0.08, 0.3]
  - id: bottle_of_water       # thesis Table 2.5: on the dining table in the living room
    class: BottleOfWater
    labels: [bottle of water, water]
    colour: transparent
    on: dining_table
    size: [0.07, 0.07, 0.25]
  - id: soda                  # "Go to the living room, take the soda, and place it on the coffee table"
    class: Soda
    labels: [soda, can of soda]
    colour: red
    on: sideboard
    size: [0.066, 0.066, 0.12]

  # --- soaps: "Bring me the soap" -- which kind? ---
  - id: dishwashing_soap
    class: DishwashingSoap
    labels: [dishwashing soap, dish soap]
    colour: green
    on: kitchen_cabinet
    size: [0.07, 0.05, 0.22]
  - id: laundry_soap
    class: LaundrySoap
    labels: [laundry soap, laundry detergent]
    colour: blue
    on: washing_machine
    size: [0.2, 0.12, 0.28]

  # --- books: on the two shelves ("Is it on the shelf in the living room or in the bedroom?") ---
  - id: book                  # "Bring me the book": the KB only knows books are on shelves
    class: Book
    labels: [book]
    colour: green
    on: bedroom_shelf
    location_known: false
  - id: novel
    class: Book
    labels: [novel]
    colour: blue
    on: living_room_shelf
    size: [0.15, 0.03, 0.22]
  - id: photo_album
    class: Book
    labels: [photo album, album]
    colour: red
    on: living_room_shelf
    size: [0.25, 0.04, 0.3]
  - id: comic_book
    class: Book
    labels: [comic book, comic]
    colour: yellow
    on: bedroom_shelf
    size: [0.17, 0.01, 0.26]
  - id: dictionary
    class: Book
    labels: [dictionary]
    colour: red
    on: bedroom_shelf
    size: [0.15, 0.06, 0.23]

  # --- stationery and electronic devices ---
  - id: laptop
    class: Laptop
    colour: grey
    on: desk
    size: [0.33, 0.23, 0.02]
  - id: pen
    class: Pen
    colour: blue
    on: desk
    size: [0.14, 0.01, 0.01]
  - id: notebook
    class: Notebook
    colour: green
    on: desk
    size: [0.15, 0.21, 0.01]
  - id: remote_control
    class: RemoteControl
    labels: [remote control, remote]
    colour: black
    on: coffee_table
    size: [0.05, 0.18, 0.03]

  # --- makeup ("Find the makeup") ---
  - id: makeup
    class: Makeup
    labels: [makeup, makeup bag]
    colour: pink
    on: dresser
    size: [0.2, 0.1, 0.12]
  - id: lipstick
    class: Lipstick
    colour: red
    on: dresser
    size: [0.02, 0.02, 0.08]

  # --- toys: no default location ("Find a toy in the living room", "Find the Rubik's cube") ---
  - id: rubiks_cube
    class: RubiksCube
    labels: [rubik's cube, cube]
    colour: multicoloured
    on: nightstand
    location_known: false
    size: [0.057, 0.057, 0.057]
  - id: teddy_bear
    class: TeddyBear
    labels: [teddy bear, teddy]
    colour: brown
    on: sofa
    location_known: false
    size: [0.25, 0.2, 0.35]
  - id: toy_car
    class: ToyCar
    labels: [toy car]
    colour: red
    in: living_room
    at: [7.5, 7.0]
    location_known: false
    size: [0.15, 0.07, 0.05]
  - id: ball
    class: Ball
    colour: blue
    in: bedroom
    at: [2.5, 5.5]
    location_known: false
    size: [0.2, 0.2, 0.2]

  # --- tools: no default location ("Find the hammer on the table") ---
  - id: hammer
    class: Hammer
    colour: black
    on: lobby_table
    location_known: false
    size: [0.3, 0.1, 0.03]
  - id: screwdriver
    class: Screwdriver
    colour: yellow
    on: kitchen_counter
    location_known: false
    size: [0.2, 0.03, 0.03]

  # --- personal items: no default location ---
  - id: wallet
    class: Wallet
    colour: brown
    on: dining_table
    location_known: false
    size: [0.11, 0.09, 0.02]
  - id: cellphone
    class: Cellphone
    labels: [cellphone, phone]
    colour: black
    on: bed
    location_known: false
    size: [0.07, 0.15, 0.01]
  - id: keys
    class: Keys
    labels: [keys]
    colour: silver
    on: lobby_table
    location_known: false
    size: [0.08, 0.05, 0.02]

  # --- clutter: no default location ---
  - id: newspaper
    class: Newspaper
    colour: white
    on: coffee_table
    location_known: false
    size: [0.3, 0.4, 0.01]
  - id: sock
    class: Sock
    colour: white
    in: lobby
    at: [8.0, 1.0]
    location_known: false
    size: [0.2, 0.08, 0.02]

person:
  room: living_room
  at: [7.0, 4.5]

robot:
  room: lobby
  at: [6.0, 1.5]
  yaw: 90
