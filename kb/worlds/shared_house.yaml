# A shared house: three flatmates' rooms, a shared kitchen, a common room, a bathroom and
# a utility room. Each flatmate has things of their own; no coordinates (generated plan).
version: 2
world: shared_house
label: Shared house of three flatmates

classes:
  - {name: CommonRoom, parent: LivingRoom, labels: [common room, lounge room]}
  - {name: Bathroom, parent: Room, labels: [bathroom, shower room]}
  - {name: UtilityRoom, parent: Room, labels: [utility room, storeroom]}
  - {name: MugRack, parent: Furniture, labels: [mug rack, cup rack]}
  - {name: Kettle, parent: Furniture, labels: [kettle, electric kettle]}
  - {name: Locker, parent: Furniture, labels: [locker]}
  - {name: ShoeRack, parent: Furniture, labels: [shoe rack]}
  - {name: Headphones, labels: [headphones, headset], wordnet: headphone.n.01}
  - {name: BoardGame, parent: Toy, labels: [board game], plural: board games}
  - {name: Shampoo, labels: [shampoo], wordnet: shampoo.n.01}
  - {name: Toothpaste, labels: [toothpaste], wordnet: toothpaste.n.01}
  - {name: Candle, labels: [candle], wordnet: candle.n.01}
  - {name: Vase, labels: [vase], wordnet: vase.n.01}
  - {name: Broom, labels: [broom], wordnet: broom.n.01}
  - {name: Bucket, labels: [bucket, pail]}
categories:
  - {name: toiletries, labels: [toiletries, bathroom stuff], members: [Shampoo, Toothpaste]}
  - {name: decorations, labels: [decorations, ornaments], members: [Candle, Vase]}
  - {name: cleaning things, labels: [cleaning things, cleaning gear], members: [Broom, Bucket, DishwashingSoap]}
defaults:
  - {class: Cup, at: [mug_rack], mode: replace}
  - {class: toiletries, at: [bathroom_cabinet]}
  - {class: cleaning things, at: [utility_locker]}
  - {class: BoardGame, at: [games_shelf]}
  - {class: decorations, at: [mantelpiece]}
  - {class: Tray, at: [kitchen_counter]}

rooms:
  - {id: hall, class: Lobby, labels: [hall, entrance hall]}
  - {id: common_room, class: CommonRoom}
  - {id: shared_kitchen, class: Kitchen, labels: [kitchen, shared kitchen]}
  - {id: annas_room, class: BedRoom, labels: [anna's room, anna's bedroom]}
  - {id: bens_room, class: BedRoom, labels: [ben's room, ben's bedroom]}
  - {id: chloes_room, class: BedRoom, labels: [chloe's room, chloe's bedroom]}
  - {id: bathroom, class: Bathroom}
  - {id: utility_room, class: UtilityRoom}
furniture:
  - {id: shoe_rack, class: ShoeRack, room: hall, size: [0.9, 0.35, 0.5]}
  - {id: sofa, class: Sofa, room: common_room, size: [2.0, 0.9, 0.8]}
  - {id: games_shelf, class: Shelf, labels: [games shelf], room: common_room, size: [1.0, 0.4, 1.0]}
  - {id: mantelpiece, class: Sideboard, labels: [mantelpiece, mantel], room: common_room, size: [1.4, 0.4, 1.0]}
  - {id: kitchen_counter, class: Counter, labels: [kitchen counter, counter], room: shared_kitchen, size: [2.0, 0.6, 0.9]}
  - {id: mug_rack, class: MugRack, room: shared_kitchen, size: [0.6, 0.3, 1.0]}
  - {id: kettle, class: Kettle, room: shared_kitchen, size: [0.4, 0.4, 0.9]}
  - {id: fridge, class: Refrigerator, labels: [fridge], room: shared_kitchen, size: [0.7, 0.7, 1.8]}
  - {id: dining_table, class: DiningTable, labels: [kitchen table, dining table], room: shared_kitchen, size: [1.4, 0.8, 0.75]}
  - {id: anna_desk, class: Desk, labels: [anna's desk], room: annas_room, size: [1.2, 0.6, 0.75]}
  - {id: anna_bed, class: Bed, labels: [anna's bed], room: annas_room, size: [1.0, 2.0, 0.5]}
  - {id: ben_desk, class: Desk, labels: [ben's desk], room: bens_room, size: [1.2, 0.6, 0.75]}
  - {id: ben_bed, class: Bed, labels: [ben's bed], room: bens_room, size: [1.0, 2.0, 0.5]}
  - {id: chloe_shelf, class: Bookshelf, labels: [chloe's bookshelf], room: chloes_room, size: [1.0, 0.35, 1.8]}
  - {id: chloe_bed, class: Bed, labels: [chloe's bed], room: chloes_room, size: [1.0, 2.0, 0.5]}
  - {id: bathroom_cabinet, class: Cabinet, labels: [bathroom cabinet, mirror cabinet], room: bathroom, size: [0.8, 0.3, 0.9]}
  - {id: utility_locker, class: Locker, labels: [locker, cleaning locker], room: utility_room, size: [0.8, 0.5, 1.8]}
  - {id: washing_machine, class: WashingMachine, room: utility_room, size: [0.6, 0.6, 0.85]}
objects:
  - {id: anna_mug, class: Mug, labels: [anna's mug, red mug], colour: red, on: mug_rack}
  - {id: ben_mug, class: Mug, labels: [ben's mug, blue mug], colour: blue, location_known: false, on: ben_desk}
  - {id: chloe_cup, class: Cup, labels: [chloe's cup, green cup], colour: green, location_known: false, on: dining_table}
  - {id: headphones, class: Headphones, labels: [headphones, ben's headphones], location_known: false, on: sofa}
  - {id: chess, class: BoardGame, labels: [chess, chess set], on: games_shelf}
  - {id: monopoly, class: BoardGame, labels: [monopoly], location_known: false, on: dining_table}
  - {id: shampoo, class: Shampoo, colour: white, in: bathroom_cabinet}
  - {id: toothpaste, class: Toothpaste, location_known: false, on: anna_desk}
  - {id: candle, class: Candle, colour: white, on: mantelpiece}
  - {id: vase, class: Vase, colour: blue, location_known: false, on: dining_table}
  - {id: tray, class: Tray, on: kitchen_counter}
  - {id: broom, class: Broom, in: utility_locker, size: [0.2, 0.1, 0.3]}
  - {id: bucket, class: Bucket, colour: yellow, location_known: false, on: washing_machine}
  - {id: dish_soap, class: DishwashingSoap, labels: [washing-up liquid, dish soap], on: kitchen_counter}
  - {id: laptop, class: Laptop, labels: [laptop, chloe's laptop], location_known: false, on: chloe_bed}
  - {id: novel, class: Book, labels: [novel], on: chloe_shelf}
  - {id: keys, class: Keys, labels: [keys, front door keys], location_known: false, on: shoe_rack}
  - {id: milk, class: Milk, in: fridge}
waypoints:
  - {id: front_door_spot, class: EntryPoint, labels: [front door], room: hall}
  - {id: dock, class: ChargingDock, labels: [charging dock, dock], room: utility_room}
person: {room: common_room}
robot: {room: hall}
