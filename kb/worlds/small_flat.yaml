# A small city flat: a hallway, an office, a kitchenette, a bathroom and a bedroom.
# Knowledge only: no coordinates, the floor plan is generated (homekb.world.layout).
version: 2
world: small_flat
label: Small flat with a hallway and an office

classes:
  - {name: Hallway, parent: Room, labels: [hallway, corridor]}
  - {name: Office, parent: Room, labels: [office, study, home office]}
  - {name: Bathroom, parent: Room, labels: [bathroom, washroom]}
  - {name: Microwave, parent: Furniture, labels: [microwave, microwave oven]}
  - {name: Dishwasher, parent: Furniture, labels: [dishwasher]}
  - {name: TrashCan, parent: Furniture, labels: [trash can, bin, rubbish bin]}
  - {name: ShoeRack, parent: Furniture, labels: [shoe rack]}
  - {name: PhoneCharger, labels: [charger, phone charger]}
  - {name: Sponge, labels: [sponge], wordnet: sponge.n.01}
  - {name: Cloth, labels: [cloth, rag, dish towel]}
  - {name: Stapler, labels: [stapler], wordnet: stapler.n.01}
  - {name: Towel, labels: [towel], wordnet: towel.n.01}
  - {name: Toothbrush, labels: [toothbrush]}
categories:
  - {name: cleaning supplies, labels: [cleaning supplies, cleaning stuff], members: [Sponge, Cloth, DishwashingSoap]}
  - {name: work things, labels: [work things, office things, work stuff], members: [Stapler, PhoneCharger, Laptop]}
  - {name: toiletries, labels: [toiletries, bathroom things], members: [Toothbrush, Towel]}
defaults:
  - {class: cleaning supplies, at: [sink_cabinet]}
  - {class: work things, at: [desk]}
  - {class: toiletries, at: [bathroom_shelf]}
  - {class: Fruit, at: [worktop], mode: replace}
  - {class: Book, at: [office_shelf, nightstand], mode: replace}

rooms:
  - {id: hallway, class: Hallway}
  - {id: office, class: Office}
  - {id: kitchenette, class: Kitchen, labels: [kitchenette, kitchen]}
  - {id: bathroom, class: Bathroom}
  - {id: bedroom, class: Bedroom}
furniture:
  - {id: shoe_rack, class: ShoeRack, room: hallway, size: [0.8, 0.35, 0.5]}
  - {id: hall_table, class: Table, labels: [hall table, side table], room: hallway, size: [0.8, 0.4, 0.8]}
  - {id: desk, class: Desk, room: office, size: [1.4, 0.7, 0.75]}
  - {id: office_shelf, class: Bookshelf, labels: [bookshelf, office shelf], room: office, size: [1.0, 0.35, 1.8]}
  - {id: worktop, class: Counter, labels: [worktop, counter], room: kitchenette, size: [1.6, 0.6, 0.9]}
  - {id: sink_cabinet, class: KitchenCabinet, labels: [sink cabinet, cupboard under the sink], room: kitchenette}
  - {id: microwave, class: Microwave, room: kitchenette, size: [0.6, 0.45, 0.9]}
  - {id: fridge, class: Refrigerator, room: kitchenette, size: [0.7, 0.7, 1.8]}
  - {id: bin, class: TrashCan, room: kitchenette, size: [0.4, 0.4, 0.6]}
  - {id: bathroom_shelf, class: Shelf, labels: [bathroom shelf], room: bathroom, size: [0.8, 0.3, 1.0]}
  - {id: bed, class: Bed, room: bedroom, size: [1.6, 2.0, 0.5]}
  - {id: nightstand, class: Nightstand, labels: [nightstand, bedside table], room: bedroom, size: [0.5, 0.4, 0.6]}
objects:
  - {id: laptop, class: Laptop, colour: grey, on: desk}
  - {id: stapler, class: Stapler, colour: black, location_known: false, on: office_shelf}
  - {id: charger, class: PhoneCharger, colour: white, location_known: false, on: nightstand}
  - {id: sponge, class: Sponge, colour: yellow, in: sink_cabinet}
  - {id: rag, class: Cloth, colour: blue, on: worktop}
  - {id: dish_soap, class: DishwashingSoap, labels: [dish soap, washing-up liquid], in: sink_cabinet}
  - {id: banana, class: Banana, colour: yellow, location_known: false, on: worktop}
  - {id: apple, class: Apple, colour: red, on: hall_table}
  - {id: novel, class: Book, labels: [novel, paperback], on: nightstand}
  - {id: cookbook, class: Book, labels: [cookbook], location_known: false, on: worktop}
  - {id: towel, class: Towel, colour: white, on: bathroom_shelf}
  - {id: toothbrush, class: Toothbrush, colour: green, on: bathroom_shelf}
  - {id: keys, class: Keys, labels: [keys, house keys], location_known: false, on: shoe_rack}
  - {id: milk, class: Milk, in: fridge}
waypoints:
  - {id: front_door_spot, class: EntryPoint, labels: [entrance, front door, door], room: hallway}
  - {id: dock, class: ChargingDock, labels: [charging dock, dock, charging station], room: office}
person: {room: bedroom}
robot: {room: hallway}
