# Questions about the home in the small flat (a hallway, an office, a kitchenette, a
# bathroom and a bedroom; its own default places: fruit on the worktop, books on the
# office shelf or the nightstand; "cleaning supplies" under the sink). Format: README.md.
house: small_flat
kind: question
cases:
  # ---- where ------------------------------------------------------------------------
  - say: where's the laptop?
    expect: {answer: where, about: laptop, places: [desk], status: known, says: [on the desk in the office]}
  - say: Where is the sponge?
    expect: {answer: where, about: sponge, places: [sink_cabinet], status: known, says: [in the sink cabinet]}
  - say: whereabouts is the washing-up liquid
    expect: {answer: where, about: dish_soap, places: [sink_cabinet]}
  - say: where did i leave my house keys
    expect: {answer: where, about: keys, status: unknown, says: [keys are]}
  - say: Do you know where the stapler is?
    expect: {answer: where, about: stapler, places: [desk], status: default, says: [usually]}
  - say: where is the banana
    expect: {answer: where, about: banana, places: [worktop], status: default, says: [usually]}
  - say: any idea where my cookbook is?
    expect: {answer: where, about: cookbook, places: [office_shelf, nightstand], status: default}
  - say: where's the paperback
    expect: {answer: where, about: novel, places: [nightstand], status: known}
  - say: Where is the towel?
    expect: {answer: where, about: towel, places: [bathroom_shelf], status: known}
  - say: where is the spunge
    answers: ['yes']
    expect: {answer: where, about: sponge, places: [sink_cabinet], status: known}
  - say: where do mugs go
    expect: {answer: usual_place, about: Mug, places: [sink_cabinet], status: default, says: [mugs usually go]}
  - say: Where do you keep the plates?
    expect: {answer: usual_place, about: Plate, places: [sink_cabinet], status: default}
  - say: where do cups belong
    expect: {answer: usual_place, about: Cup, says: [don't know of a usual place], not_places: [sink_cabinet]}
  - say: what's on the desk
    expect: {answer: contents, things: [laptop, PhoneCharger, Stapler], not_things: [charger, stapler], count: 1, says: [there is a laptop, usually go there too]}
  - say: Anything on the worktop?
    expect: {answer: contents, things: [rag, Banana], count: 1, says: [banana usually goes there]}
  - say: what is on the nightstand right now
    expect: {answer: contents, things: [novel], count: 1}
  - say: what have we got on the nightstand
    expect: {answer: contents, things: [novel, Book], not_things: [charger, cookbook], says: [cookbook usually goes there]}
  - say: where is the rag
    expect: {answer: where, about: rag, places: [worktop], status: known}
  - say: Where can I find the milk?
    expect: {answer: where, about: milk, places: [fridge], says: [milk is in the fridge]}
  - say: where is the microwave
    expect: {answer: where, about: microwave, places: [kitchenette]}
  - say: where's the sofa?
    expect: {answer: where, status: unknown, says: [sofa]}
  - say: where is my phone charger
    expect: {answer: where, about: charger, places: [desk], status: default}
  - say: Where is the dog?
    expect: {answer: where, status: unknown, says: [don't know what a dog is]}

  # ---- usual place ---------------------------------------------------------------
  - say: Where do books go?
    expect: {answer: usual_place, places: [office_shelf, nightstand], status: default, not_places: [bedroom_shelf]}
  - say: where does fruit usually go
    expect: {answer: usual_place, places: [worktop], status: default}
  - say: Where should I put the sponge?
    expect: {answer: usual_place, about: sponge, places: [sink_cabinet], status: default}
  - say: where do we keep the stapler
    expect: {answer: usual_place, about: stapler, places: [desk], status: default}
  - say: where does the toothbrush belong?
    expect: {answer: usual_place, about: toothbrush, places: [bathroom_shelf], status: default}
  - say: where are the apples kept
    expect: {answer: usual_place, places: [worktop], status: default}
  - say: where is the charger supposed to go
    expect: {answer: usual_place, about: charger, places: [desk], status: default}

  # ---- contents ---------------------------------------------------------------------
  - say: What's on the desk?
    expect: {answer: contents, things: [laptop], count: 1, says: [there is a laptop]}
  - say: what is in the fridge
    expect: {answer: contents, things: [milk], count: 1, says: [there is milk], never: [a milk]}
  - say: whats under the sink
    expect: {answer: contents, status: unknown, says: [sink]}
  - say: What is in the sink cabinet?
    expect: {answer: contents, things: [sponge, dish_soap], count: 2}
  - say: what's in the bathroom
    expect: {answer: contents, things: [towel, toothbrush]}
  - say: Is there anything on the shoe rack?
    expect: {answer: contents, count: 0, says: [nothing]}
  - say: what do we have in the kitchen?
    expect: {answer: contents, things: [milk, sponge, rag], not_things: [laptop]}
  - say: anything on the nightstand
    expect: {answer: contents, things: [novel], not_things: [charger]}
  - say: what's on the hall table
    expect: {answer: contents, things: [apple]}

  # ---- exists --------------------------------------------------------------------
  - say: Is there any milk?
    expect: {answer: exists, about: milk, says: ["yes", there is milk in the fridge]}
  - say: do we have a towel
    expect: {answer: exists, about: Towel, says: ["yes"]}
  - say: are there any books in the bedroom?
    expect: {answer: exists, things: [novel], says: ["yes"]}
  - say: is there a cookbook in the office
    expect: {answer: exists, says: [probably]}
  - say: have we got any juice?
    expect: {answer: exists, count: 0, says: ["no"]}
  - say: is there any soap
    expect: {answer: exists, says: ["yes"]}

  # ---- how many ------------------------------------------------------------------
  - say: How many books are there?
    expect: {answer: count, count: 2, says: [2 books]}
  - say: how many books do we have in the bedroom
    expect: {answer: count, count: 1, things: [novel]}
  - say: how many apples are in the hallway?
    expect: {answer: count, count: 1, says: [there is one apple]}
  - say: How many cups are in the kitchen?
    expect: {answer: count, count: 0, says: [no cups]}
  - say: how many things are in the sink cabinet
    expect: {answer: count, count: 2, things: [sponge, dish_soap], says: [2 things]}

  # ---- what is it ------------------------------------------------------------------
  - say: What is a sponge?
    expect: {answer: definition, about: Sponge, says: [a sponge is]}
  - say: what's a stapler
    expect: {answer: definition, about: Stapler, says: [wordnet]}
  - say: what are toiletries
    expect: {answer: definition, says: [toiletries]}
  - say: what is a durian
    expect: {answer: definition, status: unknown, says: [durian, picture]}

  # ---- why ---------------------------------------------------------------------------
  - say: ["Bring me the cookbook", "Why there?"]
    answers: [on the nightstand]
    expect: {answer: why, places: [nightstand]}
  - say: ["Find the laptop", "why did you go to the office?"]
    expect: {answer: why, places: [desk], status: known}

  # ---- people ----------------------------------------------------------------------
  - say: where is everyone?
    expect: {ok: false, says: [people]}
