"""Questions about the home answered from the KB, in a conversation over the thesis house.

Each kind is answered from the reasoner's facts (known places, default places by the class
axioms, the things on a place, the class chain), says how it knows (known / default /
unknown), never invents, agrees in number, and leaves commands to the command reader.
"""

from __future__ import annotations

import pytest

from homekb.api.questions import ScriptedUser
from homekb.dialog.conversation import Conversation
from homekb.dialog.home_words import a, are, count_phrase, is_mass, is_plural


@pytest.fixture(scope="module")
def ask(house_kb):
    def say(*texts, answers=()):
        conversation = Conversation(house_kb)
        user = ScriptedUser(list(answers))
        for text in texts:
            result = conversation.say(text, user)
        return result
    return say


def names(answer, attr="entity"):
    return {getattr(i, attr).name for i in answer.items if getattr(i, attr) is not None}


def test_where_a_known_thing_is(ask):
    r = ask("where's the remote?")
    assert r.kind == "question" and r.ok and not r.plan
    assert r.answer.kind == "where" and r.answer.subject_entity.name == "remote_control"
    [item] = r.answer.items
    assert (item.place.name, item.status, item.relation) == ("coffee_table", "known", "isOn")
    assert r.message == "The remote control is on the coffee table in the living room."


def test_where_a_thing_of_unknown_place_usually_is_is_a_belief(ask):
    r = ask("Where is the book?")
    assert {i.status for i in r.answer.items} == {"default"}
    assert names(r.answer, "place") == {"bedroom_shelf", "living_room_shelf"}
    assert "don't know where the book is now" in r.message and "usually" in r.message
    assert all(i.because == "bookshelf" for i in r.answer.items)


def test_unknown_place_and_unknown_word_are_said_unknown(ask):
    r = ask("where is the salad bowl")
    assert [i.status for i in r.answer.items] == ["unknown"]
    assert r.message.startswith("I don't know where the salad bowl is")
    r = ask("Where is the durian?")
    assert r.answer.subject_entity is None and [i.status for i in r.answer.items] == ["unknown"]
    assert "don't know what a durian is" in r.message and "homekb learn --name durian" in r.message


def test_an_ambiguous_subject_is_answered_for_each(ask):
    r = ask("Where is the cup?")
    assert names(r.answer) == {"red_cup", "blue_cup"}
    assert "There are 2 cups" in r.message and "red cup" in r.message and "blue cup" in r.message


def test_usual_place_is_the_default_location_rule(ask):
    r = ask("Where do books go?")
    assert r.answer.kind == "usual_place" and {i.status for i in r.answer.items} == {"default"}
    assert r.message.startswith("Books usually go on the shelf")
    r = ask("where does the milk usually live")
    assert r.message.startswith("The milk usually goes in the fridge")


def test_contents_of_furniture_and_of_a_room(ask):
    r = ask("What's on the dining table?")
    assert names(r.answer) == {"blue_cup", "bottle_of_water", "orange"}  # not the wallet: nobody said so
    assert r.answer.count == 3 and r.answer.place.name == "dining_table"
    r = ask("what is in the fridge")
    assert r.message == "In the fridge there is milk and orange juice."
    r = ask("What's in the kitchen?")
    assert {"milk", "apple", "bread"} <= names(r.answer) and "soda" not in names(r.answer)


def test_exists_with_and_without_a_place(ask):
    r = ask("Is there any milk?")
    assert r.answer.kind == "exists" and r.message == "Yes, there is milk in the fridge in the kitchen."
    r = ask("is there any milk in the bedroom")
    assert r.answer.count == 0 and r.message.startswith("No, as far as I know there is no milk in the bedroom.")
    assert "fridge" in r.message
    r = ask("Do we have any pizza?")
    assert "don't know what a pizza is" in r.message


def test_how_many(ask):
    r = ask("How many cups are in the kitchen?")
    assert r.answer.kind == "count" and "blue_cup" not in names(r.answer)
    assert r.message.startswith(f"There are {r.answer.count} cups in the kitchen")
    r = ask("how many apples are on the kitchen table")
    assert r.answer.count == 1 and r.message == "There is one apple on the kitchen table."
    r = ask("how many books are there")  # five books, one of them of unknown place
    assert r.answer.count == 5 and "whose place I don't know" in r.message


def test_what_is_a_known_class(ask):
    r = ask("What is a cup?")
    [item] = r.answer.items
    assert r.answer.kind == "definition" and item.classes[0].name == "DrinkingVessel"
    assert item.gloss and "WordNet" in r.message and r.message.startswith("A cup is a kind of drinking vessel")


def test_why_after_a_plan_names_the_default_rule_and_the_answer(ask):
    r = ask("Bring me the book", "Why the shelf?", answers=["in the bedroom"])
    assert r.answer.kind == "why"
    [item] = r.answer.items
    assert (item.place.name, item.status) == ("bedroom_shelf", "default")
    assert "Book hasDefaultLocation some bookshelf" in item.because or "bookshelf" in item.because
    assert "usually go on a bookshelf" in r.message and 'You told me: "in the bedroom"' in r.message
    r = ask("Find the bottle of wine", "why there?")
    assert r.answer.items[0].status == "known" and "I know the bottle of wine is on" in r.message
    r = ask("Why the shelf?")
    assert r.answer.items[0].status == "unknown" and "not chosen any place" in r.message


def test_a_pronoun_refers_to_the_last_thing(ask):
    r = ask("Find the soda", "where is it?")
    assert r.answer.subject_entity.name == "soda" and names(r.answer, "place") == {"sideboard"}
    r = ask("where is it?")
    assert not r.ok and "nothing to refer to" in r.message


def test_commands_are_left_to_the_command_reader(ask):
    for text in ("Can you bring me the book?", "Bring me the book", "go to the kitchen"):
        r = ask(text, answers=["in the bedroom"])
        assert r.kind == "command" and r.answer is None and r.plan, text


def test_a_question_not_understood_says_where_and_is_no_command(ask):
    r = ask("where is")
    assert r.kind == "question" and not r.ok and "column 9" in r.message
    r = ask("how many people are in the kitchen?")
    assert r.kind == "question" and not r.ok and "people" in r.message and "learn" not in r.message


def test_number_agreement_and_mass_nouns():
    assert is_plural("keys") and is_plural("bag of chips") is False and not is_plural("glass")
    assert is_mass("milk") and is_mass("orange juice") and not is_mass("bottle of wine")
    assert (a("cup"), a("apple"), a("milk"), a("keys")) == ("a cup", "an apple", "milk", "keys")
    assert (are("keys"), are("book")) == ("are", "is")
    assert (count_phrase(1, "cup"), count_phrase(2, "cup"), count_phrase(0, "glass")) == \
        ("one cup", "2 cups", "no glasses")
    assert count_phrase(3, "milk") == "milk"


def test_a_learned_concept_has_its_chain_and_gloss(house_kb, ask):
    from homekb.learning.senses import senses_of
    from homekb.learning.update import apply_update, parse_where, plan_update

    assert ask("What is a durian?").answer.items[0].status == "unknown"
    sense = next(s for s in senses_of("durian") if s.synset == "durian.n.02")
    apply_update(house_kb, plan_update(house_kb, "durian", sense, parse_where(house_kb, "on the kitchen table")))
    r = ask("What is a durian?")
    [item] = r.answer.items
    assert item.status == "known" and item.gloss == sense.gloss and r.answer.count == 1
    assert [c.label for c in item.classes][:1] == [sense.chain[0].lemmas[0]] or item.classes
    assert "WordNet" in r.message and sense.gloss in r.message
    r = ask("where is the durian")
    assert names(r.answer, "place") == {"kitchen_table"} and r.answer.items[0].status == "known"


def test_a_misspelt_thing_is_asked_about_never_silently_corrected(ask):
    r = ask("where is the bottel of wine", answers=["yes"])
    assert r.record.transcript[0].question == "Did you mean the bottle of wine?"
    assert r.answer.subject_entity.name == "bottle_of_wine" and r.answer.items[0].place.name == "kitchen_counter"
    r = ask("where is the bottel of wine", answers=["no"])
    assert r.answer.subject_entity is None and "bottel of wine" in r.message


def test_a_place_the_user_told_is_said_to_be_told(ask):
    # last in the module: it moves the keys (the shared KB's memory) for good
    told = ask("I put the keys on the desk")
    assert told.kind == "statement" and told.ok, told.message
    r = ask("Where are my keys?")
    [item] = r.answer.items
    assert (item.place.name, item.status, item.because) == ("desk", "known", "you said so")
    assert r.message.startswith("The keys are on the desk in the bedroom: you told me so")
