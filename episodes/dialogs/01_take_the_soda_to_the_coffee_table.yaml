# Thesis section 2.1.2.2: a command of three clauses, "it" is the soda.
episode: dialog_soda_to_coffee_table
label: "2.1.2.2: Go to the living room, take the soda, and place it on the coffee table."
world: thesis_house
seed: 1
commands:
  - say: Go to the living room, take the soda, and place it on the coffee table.
    user: {truthful: soda}
    expect:
      - object: soda
        on: coffee_table
      - believed: soda
        at: coffee_table
