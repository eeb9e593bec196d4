"""The thesis's dialogs on the thesis house: questions asked, object and place chosen.

Each test runs the whole interpretation (grammar, grounding against the KB, the
refinement algorithm of the action class, questions, plan) with scripted answers,
and asserts the kinds and labels of the questions and what the robot settled on.
"""

from __future__ import annotations

import pytest

from homekb.api.questions import ScriptedUser
from homekb.dialog.interpret import Interpreter, parse_goals
from homekb.api.types import LiteralValue
from homekb.paths import DEFAULT_WORLD


def run(kb, text, *answers, policy="best"):
    user = ScriptedUser(list(answers))
    result = Interpreter(kb, policy=policy).run(text, user)
    return result, [q.label for q in user.asked], user


def last_find(result):
    finds = [s for s in result.plan if s.action == "find"]
    return finds[-1]


# ---------------------------------------------------------------- Table 2.4


def test_go_to_the_kitchen(house_kb):
    result, asked, _ = run(house_kb, "Go to the kitchen.")
    assert result.ok, result.message
    assert asked == []
    (move,) = result.plan
    assert move.action == "move_to" and move.target.name == "kitchen"
    assert move.x is not None and move.y is not None


def test_find_the_bottle_of_wine_in_the_kitchen(house_kb):
    result, asked, _ = run(house_kb, "Find the bottle of wine in the kitchen.")
    assert result.ok, result.message
    assert asked == []
    find = last_find(result)
    assert find.obj.name == "bottle_of_wine" and find.target.name == "kitchen_counter"
    kinds = result.record.counts()
    assert kinds["check"] >= 1 and kinds["act"] == 2


def test_go_to_the_living_room_and_find_a_book(house_kb):
    result, asked, _ = run(house_kb, "Go to the living room and find a book.")
    assert result.ok, result.message
    assert asked == []  # books are on the living room's shelf: no question
    assert last_find(result).target.name == "living_room_shelf"
    assert [s.action for s in result.plan] == ["move_to", "move_to", "find"]


def test_find_a_toy_in_the_living_room(house_kb):
    result, asked, _ = run(house_kb, "Find a toy in the living room.", "on the sofa")
    assert result.ok, result.message
    assert asked == ["specific_pos"]
    assert "in the living room" in result.record.transcript[0].question
    assert last_find(result).target.name == "sofa"


def test_find_the_makeup(house_kb):
    result, asked, _ = run(house_kb, "Find the makeup.")
    assert result.ok and asked == []
    assert last_find(result).target.name == "dresser"


def test_find_the_rubiks_cube(house_kb):
    result, asked, user = run(house_kb, "Find the Rubik's cube.", "In the bedroom", "on the nightstand")
    assert result.ok, result.message
    assert asked == ["general_pos", "specific_pos"]
    assert user.asked[0].text == "Where can I find the rubik's cube?"
    assert user.asked[1].text == "In which piece of furniture in the bedroom can I find the rubik's cube?"
    assert last_find(result).target.name == "nightstand"


def test_find_the_hammer_on_the_table(house_kb):
    result, asked, _ = run(house_kb, "Find the hammer on the table.", "the lobby table")
    assert result.ok, result.message
    assert len(asked) == 1
    assert last_find(result).target.name == "lobby_table"


def test_find_a_drink(house_kb):
    result, asked, user = run(house_kb, "Find a drink.", "A bottle of water please")
    assert result.ok, result.message
    assert asked == ["class"]
    assert user.asked[0].text == "Which drink do you want?"
    find = last_find(result)
    assert find.obj.name == "bottle_of_water" and find.target.name == "dining_table"


# ---------------------------------------------------------------- section 2.1.2 and 2.3.3 dialogs


def test_go_take_and_place_it(house_kb):
    result, asked, _ = run(house_kb, "Go to the living room, take the soda, and place it on the coffee table")
    assert result.ok, result.message
    assert [g.action for g in result.goals] == ["go", "get", "place"]
    assert result.goals[2].object.referent.entity.name == "soda"
    assert asked == []
    actions = [(s.action, (s.obj or s.target).name) for s in result.plan]
    assert actions == [("move_to", "living_room"), ("move_to", "sideboard"), ("find", "soda"),
                       ("grasp", "soda"), ("move_to", "coffee_table"), ("place", "soda")]


def test_bring_me_the_salad_bowl(house_kb):
    result, asked, user = run(house_kb, "Bring me the salad bowl", "In the kitchen", "on the kitchen table")
    assert result.ok, result.message
    assert asked == ["general_pos", "specific_pos"]
    assert user.asked[0].text == "Where can I find the salad bowl?"
    assert user.asked[1].text == "In which piece of furniture in the kitchen can I find the salad bowl?"
    assert [s.action for s in result.plan] == ["move_to", "find", "grasp", "move_to", "hand_over"]
    assert result.plan[0].target.name == "kitchen_table"
    assert result.plan[-1].target.name == "person"


def test_bring_me_the_book(house_kb):
    result, asked, user = run(house_kb, "Bring me the book", "In the bedroom")
    assert result.ok, result.message
    assert asked == ["options_pos"]
    assert user.asked[0].text == "Is it on the shelf in the bedroom or in the living room?" or \
        user.asked[0].text == "Is it on the shelf in the living room or in the bedroom?"
    assert result.plan[0].target.name == "bedroom_shelf"


def test_bring_the_book_from_the_kitchen_looks_in_the_kitchen_first(house_kb):
    # The user's word is fresher than a default place: the kitchen is searched first, and
    # the thesis's alternative places (Algorithm 5 line 16) are where to look after it.
    result, asked, _ = run(house_kb, "Bring me the book from the kitchen")
    assert result.ok, result.message
    descriptions = [s.description for s in result.record.steps]
    assert any(d.startswith("No book is in the kitchen") for d in descriptions)
    assert 'Say "I thought the book was on the shelf in the bedroom or on the shelf in the living room; ' \
           "I'll look in the kitchen first\"" in descriptions
    assert asked == []
    assert result.plan[0].action == "move_to" and result.plan[0].target.name == "kitchen"
    find = result.plan[1]
    assert find.action == "find" and find.target.name == "kitchen"
    assert [p.name for p in find.fallback] == ["bedroom_shelf", "living_room_shelf"]


def test_bring_me_the_soap_asks_which_kind(house_kb):
    result, asked, user = run(house_kb, "Bring me the soap", "the dishwashing soap")
    assert result.ok, result.message
    assert asked == ["class"]
    assert user.asked[0].text == "Which soap do you want?"
    assert result.plan[0].target.name == "kitchen_cabinet"


# ---------------------------------------------------------------- answers

def test_a_room_where_furniture_is_needed_gets_a_follow_up(house_kb):
    result, asked, _ = run(house_kb, "Find the hammer", "in the lobby", "on the table")
    assert asked == ["general_pos", "specific_pos"]
    assert result.ok and last_find(result).target.name == "lobby_table"


def test_unfitting_answer_is_restructured_then_the_robot_gives_up(house_kb):
    result, asked, user = run(house_kb, "Find a drink", "the hammer", "the sofa", "the bed")
    assert not result.ok
    assert asked == ["class", "class", "class"]
    assert ":" in user.asked[1].text  # the options spelled out
    assert "milk" in user.asked[1].text
    assert result.message.startswith("I cannot complete the task")


def test_colour_answer(house_kb):
    result, _, _ = run(house_kb, "Find a drink", "the red one")
    # red drinks: the bottle of wine and the soda; one more question settles it
    assert not result.ok or last_find(result).obj.name in {"bottle_of_wine", "soda"}


def test_i_dont_know_with_no_place_fails_clearly(house_kb):
    result, asked, _ = run(house_kb, "Find the wallet", "I don't know")
    assert not result.ok
    assert asked[0] == "general_pos"
    assert "cannot complete" in result.message


def test_no_answer_stops_with_a_reason(house_kb):
    result, _, _ = run(house_kb, "Find the wallet")
    assert not result.ok and "no answer" in result.message


# ---------------------------------------------------------------- grounding and refusals


def test_parse_goals_grounds_keywords(house_kb):
    (goal,) = parse_goals(house_kb, "Bring me the bottle of water from the living room")
    assert goal.action == "bring"
    assert goal.object.said == "the bottle of water"
    assert goal.object.referent.kind == "individual"
    assert goal.object.referent.entity.name == "bottle_of_water"
    assert goal.source.referent.entity.name == "living_room"
    (cls,) = parse_goals(house_kb, "Find a bottle")
    assert cls.object.referent.kind == "class"
    assert {"bottle_of_water", "bottle_of_wine"} <= {m.name for m in cls.object.referent.members}
    (shelf,) = parse_goals(house_kb, "Go to the shelf in the bedroom")
    assert [m.name for m in shelf.destination.referent.members] == ["bedroom_shelf"]


def test_plural_and_alternative_labels(house_kb):
    (g,) = parse_goals(house_kb, "Go to the couch")
    assert [m.name for m in g.destination.referent.members] == ["sofa"]
    (books,) = parse_goals(house_kb, "Find the books")
    assert books.object.referent.entity.name == "Book"


@pytest.mark.parametrize("text,needle", [
    ("Find the durian", "I don't know what a 'durian' is"),
    ("Bring me the sofa", "not something I can pick up"),
    ("Go to the apple", "not a room, a piece of furniture or a waypoint"),
    ("Place the apple on the kitchen", "not a piece of furniture"),
])
def test_refusals_name_the_problem(house_kb, text, needle):
    result, asked, _ = run(house_kb, text)
    assert not result.ok and asked == []
    assert needle in result.message


@pytest.mark.parametrize("text", ["", "   ", "x" * 10_000, "sing a song", "Find the x'), halt, ('",
                                  "Bring me the café", "\"quoted\" 'names'", "go the kitchen"])
def test_bad_input_is_refused_cleanly(house_kb, text):
    result, asked, _ = run(house_kb, text)
    assert not result.ok and result.message and asked == []
    assert house_kb.ask("Drink").results  # the KB is fine


def test_every_step_has_a_kind_and_a_line(house_kb):
    result, _, _ = run(house_kb, "Find a drink", "the milk")
    assert result.ok
    for step in result.record.steps:
        assert step.kind in ("ask", "check", "infer", "act") and step.description
    assert result.record.counts()["ask"] == 1


@pytest.mark.parametrize("text,answers,plan", [
    ("Deliver the apple to the dining table", [],
     [("move_to", "kitchen_table"), ("find", "apple"), ("grasp", "apple"),
      ("move_to", "dining_table"), ("place", "apple")]),
    ("Take the mug to the coffee table", [],
     [("move_to", "kitchen_cabinet"), ("find", "mug"), ("grasp", "mug"),
      ("move_to", "coffee_table"), ("place", "mug")]),
    ("Pick up the remote", [],
     [("move_to", "coffee_table"), ("find", "remote_control"), ("grasp", "remote_control")]),
    ("Put the novel on the desk", [],
     [("move_to", "living_room_shelf"), ("find", "novel"), ("grasp", "novel"),
      ("move_to", "desk"), ("place", "novel")]),
    ("Navigate to the lobby", [], [("move_to", "lobby")]),
    ("Give me the milk", [],
     [("move_to", "fridge"), ("find", "milk"), ("grasp", "milk"), ("move_to", "person"),
      ("hand_over", "milk")]),
])
def test_each_action_class_plans_its_subtasks(house_kb, text, answers, plan):
    result, asked, _ = run(house_kb, text, *answers)
    assert result.ok, result.message
    assert [(s.action, (s.obj or s.target).name) for s in result.plan] == plan


def test_placing_on_an_ambiguous_table_asks_which(house_kb):
    result, asked, user = run(house_kb, "Take the soda and place it on the table", "the dining table")
    assert result.ok, result.message
    assert asked == ["class"]
    assert "Which table do you mean" in user.asked[0].text
    assert result.plan[-1].action == "place" and result.plan[-1].target.name == "dining_table"


# ---------------------------------------------------------------- places in one room


@pytest.fixture
def plum_kb(house_kb):
    """The house with a fruit whose place the KB does not know: it inherits the eating
    tables (kitchen table, dining table) and, being perishable, the fridge."""
    plum = [("hw:plum", "rdf:type", "knowrob:Apple"), ("hw:plum", "rdfs:label", LiteralValue("plum", lang="en"))]
    house_kb.assert_triples(plum)
    yield house_kb
    house_kb.retract_triples(plum)


def test_options_in_one_room_name_the_furniture_only(plum_kb):
    result, labels, user = run(plum_kb, "Find the plum.", "in the kitchen", "on the kitchen table")
    assert result.ok, result.message
    assert labels == ["options_pos", "options_pos"]
    second = user.asked[1]
    assert second.text in ("Is it on the fridge or the kitchen table in the kitchen?",
                           "Is it on the kitchen table or the fridge in the kitchen?")
    assert second.expects == "furniture"
    assert last_find(result).target.name == "kitchen_table"


def test_a_room_answer_that_narrows_nothing_is_not_asked_again_and_again(plum_kb):
    result, labels, _user = run(plum_kb, "Find the plum.", *["in the kitchen"] * 8)
    assert not result.ok
    # the room narrowed three places to two; saying it again narrows nothing: the robot
    # restructures its question at most twice, then says what it could not learn
    assert len(labels) == 4, labels
    assert "could not understand" in result.message


def test_the_truthful_user_names_the_true_place_when_it_is_offered():
    from homekb.testing.users import TruthfulUser
    from homekb.api.questions import ask_general_pos, ask_options_pos
    from homekb.world import load_world

    world = load_world(DEFAULT_WORLD)            # the orange is on the dining table
    user = TruthfulUser(world, "orange")
    offered = ask_options_pos([("dining table", "living room"), ("fridge", "kitchen")], "the orange")
    assert user.answer(offered) == "on the dining table"
    elsewhere = ask_options_pos([("fridge", "kitchen"), ("kitchen table", "kitchen")], "the orange")
    assert user.answer(elsewhere) == "on the dining table"   # furniture asked for: where it is
    assert user.answer(ask_general_pos("the orange")) == "in the living room"


def test_an_answer_that_repeats_the_room_given_is_not_asked_again_and_again(house_kb):
    """Any answer that leaves the hypotheses as they were would bring the same question
    back: here the room the command already gave, to the furniture question."""
    gadget = [("hw:gadget", "rdf:type", "knowrob:HandTool"),
              ("hw:gadget", "rdfs:label", LiteralValue("gadget", lang="en"))]
    house_kb.assert_triples(gadget)
    try:
        result, labels, user = run(house_kb, "Find the gadget in the bedroom.", *["in the bedroom"] * 8)
    finally:
        house_kb.retract_triples(gadget)
    assert not result.ok and "could not understand" in result.message
    assert labels == ["specific_pos"] * 3, labels      # asked, then restructured twice
    assert user.asked[0].text == "In which piece of furniture in the bedroom can I find the gadget?"
