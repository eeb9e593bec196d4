# A family house with a garage, a laundry room, a kitchen, a living room, a kids' room
# and the parents' bedroom; the geometry is written out (two rows of rooms).
version: 2
world: family_house
label: Family house with a garage and a laundry room

classes:
  - {name: Garage, parent: Room, labels: [garage]}
  - {name: LaundryRoom, parent: Room, labels: [laundry room, utility room]}
  - {name: KidsRoom, parent: BedRoom, labels: [kids room, children's room, nursery]}
  - {name: Workbench, parent: Table, labels: [workbench, work bench]}
  - {name: Dryer, parent: Furniture, labels: [dryer, tumble dryer]}
  - {name: LaundryBasket, parent: Furniture, labels: [laundry basket, hamper]}
  - {name: ToyBox, parent: Furniture, labels: [toy box, toy chest]}
  - {name: PowerDrill, parent: HandTool, labels: [drill, power drill, cordless drill]}
  - {name: BikeHelmet, labels: [bike helmet, helmet, cycling helmet]}
  - {name: TennisRacket, labels: [tennis racket, racket]}
  - {name: FabricSoftener, labels: [fabric softener, softener]}
  - {name: ClothesPegs, labels: [clothes pegs, pegs]}
  - {name: Crayons, labels: [crayons, crayon box]}
  - {name: Lunchbox, labels: [lunchbox, lunch box]}
categories:
  - {name: sports gear, labels: [sports gear, sports things, sports stuff], members: [BikeHelmet, TennisRacket, Ball]}
  - {name: laundry things, labels: [laundry things, laundry stuff], members: [LaundrySoap, FabricSoftener, ClothesPegs]}
  - {name: school things, labels: [school things, school stuff], members: [Crayons, Lunchbox]}
defaults:
  - {class: sports gear, at: [garage_shelf]}
  - {class: laundry things, at: [laundry_shelf]}
  - {class: Toy, at: [toy_box, kids_shelf]}
  - {class: HandTool, at: [workbench]}
  - {class: school things, at: [kids_desk]}
  - {class: Fruit, at: [kitchen_table], mode: replace}

rooms:
  - {id: garage, class: Garage, extent: [0, 0, 5, 5]}
  - {id: laundry_room, class: LaundryRoom, extent: [5, 0, 8, 5]}
  - {id: kitchen, class: Kitchen, extent: [8, 0, 13, 5]}
  - {id: kids_room, class: KidsRoom, labels: [kids room, children's room], extent: [0, 5, 5, 10]}
  - {id: living_room, class: LivingRoom, labels: [living room, lounge], extent: [5, 5, 13, 10]}
  - {id: bedroom, class: BedRoom, labels: [bedroom, master bedroom], extent: [13, 5, 17, 10]}
doorways:
  - {between: [garage, laundry_room], at: [5, 2.5]}
  - {between: [laundry_room, kitchen], at: [8, 2.5]}
  - {between: [kitchen, living_room], at: [10.5, 5]}
  - {between: [living_room, kids_room], at: [5, 7.5]}
  - {between: [living_room, bedroom], at: [13, 7.5]}
  - {between: [garage, outside], at: [2.5, 0], width: 2.4, id: garage_door}
  - {between: [living_room, outside], at: [9, 10], id: front_door}
furniture:
  - {id: workbench, class: Workbench, room: garage, pose: [2.5, 4.6, 0], size: [2.0, 0.7, 0.9]}
  - {id: garage_shelf, class: Shelf, labels: [garage shelf, metal shelf], room: garage, pose: [0.3, 2.5, 90], size: [1.6, 0.5, 1.8]}
  - {id: washing_machine, class: WashingMachine, labels: [washing machine, washer], room: laundry_room, pose: [5.8, 4.6, 0], size: [0.6, 0.6, 0.85]}
  - {id: dryer, class: Dryer, room: laundry_room, pose: [6.6, 4.6, 0], size: [0.6, 0.6, 0.85]}
  - {id: laundry_basket, class: LaundryBasket, room: laundry_room, pose: [7.5, 4.6, 0], size: [0.5, 0.4, 0.5]}
  - {id: laundry_shelf, class: Shelf, labels: [laundry shelf], room: laundry_room, pose: [6.5, 0.3, 0], size: [1.2, 0.4, 1.6]}
  - {id: fridge, class: Refrigerator, labels: [fridge], room: kitchen, pose: [12.6, 4.5, 0], size: [0.7, 0.7, 1.8]}
  - {id: counter, class: Counter, labels: [counter, worktop], room: kitchen, pose: [10.5, 0.35, 0], size: [2.4, 0.6, 0.9]}
  - {id: sink, class: Sink, room: kitchen, pose: [8.85, 0.35, 0], size: [0.8, 0.6, 0.9]}
  - {id: kitchen_table, class: KitchenTable, labels: [kitchen table], room: kitchen, pose: [10.5, 2.5, 0], size: [1.4, 0.8, 0.75]}
  - {id: kitchen_cabinet, class: KitchenCabinet, labels: [kitchen cabinet, cupboard], room: kitchen, pose: [12.7, 1.5, 90], size: [1.2, 0.5, 0.9]}
  - {id: kids_bed, class: Bed, labels: [kids bed, bunk bed], room: kids_room, pose: [1.1, 8.9, 0], size: [2.0, 1.0, 0.5]}
  - {id: toy_box, class: ToyBox, room: kids_room, pose: [3.5, 9.6, 0], size: [0.8, 0.5, 0.5]}
  - {id: kids_desk, class: Desk, labels: [kids desk, homework desk], room: kids_room, pose: [2.5, 5.4, 0], size: [1.0, 0.6, 0.7]}
  - {id: kids_shelf, class: Shelf, labels: [toy shelf], room: kids_room, pose: [0.3, 6.5, 90], size: [1.2, 0.4, 1.2]}
  - {id: sofa, class: Sofa, labels: [sofa, couch], room: living_room, pose: [7.3, 9.4, 0], size: [2.0, 0.9, 0.8]}
  - {id: coffee_table, class: CoffeeTable, labels: [coffee table], room: living_room, pose: [7.3, 8.0, 0], size: [1.0, 0.6, 0.45]}
  - {id: tv_stand, class: Television, labels: [television, tv], room: living_room, pose: [7.3, 5.3, 0], size: [1.2, 0.4, 0.6]}
  - {id: dining_table, class: DiningTable, labels: [dining table], room: living_room, pose: [11, 8.5, 0], size: [1.6, 0.9, 0.75]}
  - {id: bookshelf, class: Bookshelf, labels: [bookshelf, bookcase], room: living_room, pose: [12.7, 6.0, 90], size: [1.0, 0.4, 1.8]}
  - {id: sideboard, class: Sideboard, room: living_room, pose: [9.0, 5.3, 0], size: [1.2, 0.45, 0.8]}
  - {id: bed, class: Bed, labels: [double bed, big bed], room: bedroom, pose: [15.5, 8.9, 0], size: [1.8, 2.0, 0.5]}
  - {id: nightstand, class: Nightstand, labels: [nightstand, bedside table], room: bedroom, pose: [14.1, 9.6, 0], size: [0.5, 0.4, 0.6]}
  - {id: dresser, class: Dresser, room: bedroom, pose: [15.5, 5.35, 0], size: [1.2, 0.5, 0.9]}
objects:
  - {id: drill, class: PowerDrill, colour: green, on: workbench, size: [0.25, 0.08, 0.2]}
  - {id: hammer, class: Hammer, on: workbench, location_known: false}
  - {id: bike_helmet, class: BikeHelmet, colour: blue, on: garage_shelf, size: [0.25, 0.2, 0.15]}
  - {id: tennis_racket, class: TennisRacket, location_known: false, on: laundry_basket, size: [0.3, 0.1, 0.05]}
  - {id: football, class: Ball, labels: [football, soccer ball], colour: white, location_known: false, on: kids_bed, size: [0.2, 0.2, 0.2]}
  - {id: detergent, class: LaundrySoap, labels: [detergent, laundry soap], colour: orange, on: laundry_shelf}
  - {id: fabric_softener, class: FabricSoftener, colour: purple, location_known: false, on: washing_machine}
  - {id: clothes_pegs, class: ClothesPegs, on: laundry_shelf}
  - {id: milk, class: Milk, in: fridge}
  - {id: orange_juice, class: Juice, labels: [orange juice], in: fridge}
  - {id: apple, class: Apple, colour: red, on: counter, location_known: false}
  - {id: cereal, class: Snack, labels: [cereal, box of cereal], in: kitchen_cabinet}
  - {id: lunchbox, class: Lunchbox, colour: red, on: kitchen_table}
  - {id: crayons, class: Crayons, location_known: false, on: coffee_table}
  - {id: teddy_bear, class: TeddyBear, labels: [teddy bear, teddy], on: kids_bed}
  - {id: toy_car, class: ToyCar, labels: [toy car], location_known: false, on: sofa}
  - {id: picture_book, class: Book, labels: [picture book], on: kids_shelf}
  - {id: remote, class: RemoteControl, labels: [remote, remote control], location_known: false, on: sofa}
  - {id: newspaper, class: Newspaper, on: dining_table}
  - {id: wallet, class: Wallet, location_known: false, on: dresser}
  - {id: cellphone, class: Cellphone, labels: [phone, cellphone, mobile], location_known: false, on: nightstand}
waypoints:
  - {id: front_door_spot, class: EntryPoint, labels: [front door, entrance], room: living_room, at: [9, 9.2]}
  - {id: garage_door_spot, class: ExitPoint, labels: [garage door], room: garage, at: [2.5, 1.0]}
person: {room: living_room, at: [8.8, 7.2]}
robot: {room: kitchen, at: [10.5, 4.0], yaw: 90}
