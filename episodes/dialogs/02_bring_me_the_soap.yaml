# Thesis section 2.3.3.2: two soaps -- "Which soap do you want?"
episode: dialog_bring_me_the_soap
label: "2.3.3.2: Bring me the soap."
world: thesis_house
seed: 1
commands:
  - say: Bring me the soap.
    user: {answers: [the dishwashing soap]}
expect:
  - person_has: dishwashing_soap
