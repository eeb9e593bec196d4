"""The Command service: dialogs over a bidirectional stream, on a real server.

A dialog over gRPC must be the dialog ``homekb say`` has locally (the same questions,
plan, steps and transcript), each stream its own dialog however many run at once,
and a dialog that ends early (cancelled, deadline, no answer, server limits) must
end with a clear status and leave nothing behind.
"""

from __future__ import annotations

import threading
import time

import grpc
import pytest
from google.protobuf import empty_pb2

from homekb.api import errors
from homekb.cli.say import format_interpretation
from homekb.api.questions import ScriptedUser
from homekb.dialog.interpret import Interpreter, parse_goals
from homekb.rpc.errors import ServiceError
from homekb.v1 import command_pb2 as cmd
from homekb.v1 import command_pb2_grpc
from homekb_server import Stream, wait_until

DIALOGS = [  # command, answers (the thesis's dialogs on its house)
    ("Find a drink", ["the milk"]),
    ("Bring me the book", ["in the bedroom"]),
    ("Go to the kitchen", []),
    ("Bring me a cup", ["the mug", "in the kitchen"]),
    ("Go to the living room, take the soda, and place it on the coffee table", []),
    ("Find the durian", []),
    ("Bring me the book", []),
]


@pytest.fixture(scope="module")
def stub(server):
    channel = grpc.insecure_channel(server.address)
    yield command_pb2_grpc.CommandStub(channel)
    channel.close()


# ---------------------------------------------------------------- a dialog


def test_find_a_drink_dialog_over_the_stream(stub, remote):
    s = Stream(stub)
    s.say("Find a drink")
    q = s.next()
    assert q.WhichOneof("turn") == "question"
    assert (q.question.label, q.question.text, q.question.expects) == (
        "class", "Which drink do you want?", "thing")
    assert q.question.about == "drink"
    s.answer("the milk")
    plan = s.next()
    assert plan.WhichOneof("turn") == "plan"
    assert [(t.action, t.target.name) for t in plan.plan.subtasks] == [("move_to", "fridge"),
                                                                       ("find", "fridge")]
    move = plan.plan.subtasks[0]
    assert move.HasField("x") and move.HasField("y") and move.room.name == "kitchen"
    assert plan.plan.subtasks[1].object.name == "milk"
    assert plan.plan.subtasks[1].description == "Find the milk at the fridge in the kitchen"
    res = s.next()
    assert res.WhichOneof("turn") == "result"
    r = res.result
    assert r.ok and r.message == "Done: Find a drink" and r.command == "Find a drink"
    assert (r.counts.ask, r.counts.check, r.counts.infer, r.counts.act) == (1, 2, 0, 2)
    assert [s_.kind for s_ in r.steps] == ["check", "check", "ask", "act", "act"]
    (ex,) = r.transcript
    assert (ex.label, ex.question, ex.answer) == ("class", "Which drink do you want?", "the milk")
    assert r.goals[0].action == "find" and r.goals[0].object.grounded.name == "Drink"
    assert {c.name for c in r.goals[0].object.candidates} >= {"milk", "soda", "juice"}
    assert r.chosen[0].object == "milk" and r.chosen[0].place == "fridge"
    s.close()
    with pytest.raises(StopIteration):
        s.next()
    assert s.call.code() == grpc.StatusCode.OK
    wait_until(lambda: remote.dialog_status().active_dialogs == 0, "closed")


@pytest.mark.parametrize("text,answers", DIALOGS)
def test_remote_dialog_is_the_local_dialog(remote, house_kb, text, answers):
    """The client's Interpretation is the local one: same JSON, same printout."""
    local = Interpreter(house_kb).run(text, ScriptedUser(list(answers)))
    user = ScriptedUser(list(answers))
    got = remote.say(text, user=user)
    assert got.to_json() == local.to_json()
    assert format_interpretation(got) == format_interpretation(local)
    assert [q.text for q in user.asked] == [e.question for e in local.record.transcript]


def test_fixed_policy_is_honoured(remote, house_kb):
    local = Interpreter(house_kb, policy="fixed").run("Bring me a cup", ScriptedUser(["the mug"]))
    got = remote.say("Bring me a cup", answers=["the mug"], policy="fixed")
    assert got.to_json() == local.to_json()


def test_parse_is_the_local_parse(remote, house_kb):
    text = "Go to the living room, take the soda, and place it on the coffee table"
    assert [g.to_json() for g in remote.parse(text)] == [g.to_json() for g in parse_goals(house_kb, text)]
    with pytest.raises(errors.InvalidArgument, match="durian"):
        remote.parse("Find the durian")


def test_a_callback_answers_and_sees_each_question(remote):
    seen = []

    def answer(question):
        seen.append((question.label, question.expects, question.options))
        return "the milk"

    result = remote.say("Find a drink", user=answer)
    assert result.ok and seen == [("class", "thing", ())]


def test_several_commands_in_one_conversation(remote):
    with remote.conversation() as conv:
        first = conv.say("Find a drink", answers=["the soda"])
        second = conv.say("Bring me the book", answers=["in the living room"])
        third = conv.say("Go to the kitchen")
    assert first.chosen[0]["object"] == "soda"
    assert second.plan[0].target.name == "living_room_shelf"
    assert third.plan[0].target.name == "kitchen"


def test_a_client_that_stops_answering_gets_a_no_answer_result(stub):
    s = Stream(stub)
    s.say("Find a drink")
    assert s.next().WhichOneof("turn") == "question"
    s.close()  # half-close: no more answers
    assert s.next().WhichOneof("turn") == "plan"
    res = s.next().result
    assert not res.ok and "got no answer" in res.message
    assert res.transcript[0].HasField("answer") is False
    with pytest.raises(StopIteration):
        s.next()


def test_an_answer_without_text_is_no_answer(remote):
    result = remote.say("Find a drink", user=lambda q: None)
    assert not result.ok and result.record.transcript[0].answer is None


# ---------------------------------------------------------------- many dialogs


def test_two_concurrent_dialogs_do_not_mix(server):
    """Both dialogs are waiting for their answer at the same time; each gets its own
    question, its own answer and its own plan."""
    both_asked = threading.Barrier(2, timeout=60)
    results, questions, failures = {}, {}, []

    def run(name, text, reply):
        def answer(q):
            questions[name] = q.text
            both_asked.wait()  # neither answers before the other has its question
            return reply
        try:
            with server.client(timeout=60) as c:
                results[name] = c.say(text, user=answer)
        except Exception as exc:  # noqa: BLE001 - asserted below
            failures.append(f"{name}: {exc!r}")

    threads = [threading.Thread(target=run, args=("drink", "Find a drink", "the milk")),
               threading.Thread(target=run, args=("book", "Bring me the book", "in the bedroom"))]
    for t in threads:
        t.start()
    for t in threads:
        t.join(120)
    assert failures == []
    assert questions == {"drink": "Which drink do you want?",
                         "book": "Is it on the shelf in the bedroom or in the living room?"}
    drink, book = results["drink"], results["book"]
    assert drink.ok and book.ok
    assert [e.answer for e in drink.record.transcript] == ["the milk"]
    assert [e.answer for e in book.record.transcript] == ["in the bedroom"]
    assert drink.plan[-1].obj.name == "milk" and drink.plan[0].target.name == "fridge"
    assert book.plan[1].obj.name == "book" and book.plan[0].room.name == "bedroom"
    assert book.plan[-1].action == "hand_over"


def test_many_dialogs_at_once_each_get_their_own_plan(server):
    wanted = {"the milk": "milk", "the soda": "soda", "the orange juice": "juice",
              "the bottle of wine": "bottle_of_wine", "the bottle of water": "bottle_of_water"}
    got, failures = {}, []

    def run(i, answer):
        try:
            with server.client(timeout=120) as c:
                got[i] = (answer, c.say("Find a drink", answers=[answer]).plan[-1].obj.name)
        except Exception as exc:  # noqa: BLE001
            failures.append(repr(exc))

    threads = [threading.Thread(target=run, args=(i, a)) for i, a in enumerate(list(wanted) * 3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(300)
    assert failures == [] and len(got) == 15
    assert all(wanted[answer] == obj for answer, obj in got.values())


# ---------------------------------------------------------------- ending early


def test_cancel_in_the_middle_of_a_dialog_leaves_nothing(stub, remote):
    before = remote.stats().triples
    s = Stream(stub)
    s.say("Bring me the book")
    assert s.next().WhichOneof("turn") == "question"
    assert remote.dialog_status().active_dialogs >= 1
    s.call.cancel()
    with pytest.raises(grpc.RpcError) as info:
        s.next()
    assert info.value.code() == grpc.StatusCode.CANCELLED
    # the server's dialog wakes up, unwinds and ends: no thread left waiting for an answer
    wait_until(lambda: remote.dialog_status().active_dialogs == 0, "ended")
    assert remote.stats().triples == before
    assert remote.say("Bring me the book", answers=["in the bedroom"]).ok


def test_a_deadline_in_the_middle_of_a_dialog_ends_it(stub, remote):
    s = Stream(stub, timeout=3)
    s.say("Find a drink")
    assert s.next().WhichOneof("turn") == "question"
    with pytest.raises(grpc.RpcError) as info:
        s.next()  # no answer is sent: the deadline passes
    assert info.value.code() == grpc.StatusCode.DEADLINE_EXCEEDED
    wait_until(lambda: remote.dialog_status().active_dialogs == 0, "ended")


def test_client_side_cancel_through_the_library(remote):
    conv = remote.conversation()
    asked = threading.Event()
    failure = []

    def say():
        try:
            conv.say("Find a drink", user=lambda q: (asked.set(), time.sleep(0.5), "the milk")[2])
        except ServiceError as exc:
            failure.append(exc)

    t = threading.Thread(target=say)
    t.start()
    assert asked.wait(60)
    conv.cancel()
    t.join(60)
    assert failure and failure[0].status == grpc.StatusCode.CANCELLED
    wait_until(lambda: remote.dialog_status().active_dialogs == 0, "ended")


# ---------------------------------------------------------------- bad input


def status_of_stream(stub, *turns):
    s = Stream(stub)
    for t in turns:
        s.send(**t)
    with pytest.raises(grpc.RpcError) as info:
        while True:
            s.next()
    s.close()
    return info.value


def test_protocol_mistakes_are_invalid_argument(stub, remote):
    first = status_of_stream(stub, {"answer": cmd.Answer(text="the milk")})
    assert first.code() == grpc.StatusCode.INVALID_ARGUMENT and "expected a Say" in first.details()
    twice = status_of_stream(stub, {"say": cmd.Say(text="Find a drink")}, {"say": cmd.Say(text="Go home")})
    assert twice.code() == grpc.StatusCode.INVALID_ARGUMENT
    assert 'expected an Answer to "Which drink do you want?"' in twice.details()
    empty = status_of_stream(stub, {"say": cmd.Say(text="   ")})
    assert empty.code() == grpc.StatusCode.INVALID_ARGUMENT and "the command is empty" in empty.details()
    long = status_of_stream(stub, {"say": cmd.Say(text="find a drink " * 200)})
    assert long.code() == grpc.StatusCode.INVALID_ARGUMENT and "at most 1000" in long.details()
    emoji = status_of_stream(stub, {"say": cmd.Say(text="Find a 🥤")})
    assert emoji.code() == grpc.StatusCode.INVALID_ARGUMENT and "U+1F964" in emoji.details()
    policy = status_of_stream(stub, {"say": cmd.Say(text="Find a drink", policy=7)})
    assert policy.code() == grpc.StatusCode.INVALID_ARGUMENT and "POLICY_FIXED" in policy.details()
    long_answer = status_of_stream(stub, {"say": cmd.Say(text="Find a drink")},
                                   {"answer": cmd.Answer(text="milk " * 500)})
    assert long_answer.code() == grpc.StatusCode.INVALID_ARGUMENT and "the answer" in long_answer.details()
    wait_until(lambda: remote.dialog_status().active_dialogs == 0, "ended")


def test_malformed_stream_messages_are_invalid_argument(server):
    channel = grpc.insecure_channel(server.address)
    try:
        raw = channel.stream_stream("/homekb.v1.Command/Converse")
        with pytest.raises(grpc.RpcError) as info:
            list(raw(iter([b"\x0a\x03\x0a\x01\xff"]), timeout=30))  # Say.text with bad UTF-8
        assert info.value.code() == grpc.StatusCode.INVALID_ARGUMENT
        assert "malformed" in info.value.details()
    finally:
        channel.close()


def test_words_the_robot_does_not_know_are_a_refused_result_not_an_error(remote):
    result = remote.say("Find the durian")
    assert not result.ok and "durian" in result.message and result.plan == []


def test_status_reports_the_limit(stub):
    status = stub.Status(empty_pb2.Empty(), timeout=30)
    assert status.max_dialogs == 32


# ---------------------------------------------------------------- the server's limits


@pytest.fixture(scope="module")
def small_server(serve):
    """A server that holds one dialog at a time and waits 2 s for an answer."""
    return serve("--max-dialogs", "1", "--answer-timeout", "2")


def test_too_many_dialogs_are_resource_exhausted_with_the_limit(small_server):
    channel = grpc.insecure_channel(small_server.address)
    stub = command_pb2_grpc.CommandStub(channel)
    try:
        first = Stream(stub)
        first.say("Find a drink")
        assert first.next().WhichOneof("turn") == "question"
        second = status_of_stream(stub, {"say": cmd.Say(text="Go to the kitchen")})
        assert second.code() == grpc.StatusCode.RESOURCE_EXHAUSTED
        assert "at most 1 dialogs at once" in second.details()
        first.answer("the milk")
        assert first.next().WhichOneof("turn") == "plan"
        assert first.next().result.ok
        first.close()
        with small_server.client() as c:
            wait_until(lambda: c.dialog_status().active_dialogs == 0, "ended")
            assert c.say("Go to the kitchen").ok
    finally:
        channel.close()


def test_a_dialog_waits_for_an_answer_only_so_long(small_server):
    channel = grpc.insecure_channel(small_server.address)
    try:
        s = Stream(command_pb2_grpc.CommandStub(channel))
        s.say("Find a drink")
        assert s.next().WhichOneof("turn") == "question"
        with pytest.raises(grpc.RpcError) as info:
            s.next()
        assert info.value.code() == grpc.StatusCode.DEADLINE_EXCEEDED
        assert "no answer within 2 s" in info.value.details()
    finally:
        channel.close()


def test_nothing_a_client_says_is_internal(server, remote):
    odd = ["x'), halt, ('", "bring", "bring me", "the the the", "Go to the", "find a", ",,,", "and and",
           "Bring me the book and", "please", "é" * 40, "Find the 'mug'", "Find a drink\nGo home",
           "Place it on the sofa", "Take the soda to the", "Get the cup from the the kitchen",
           "Bring me the book from the book", "Go to the mug", "Place the sofa on the mug"]
    answers = ["", " ", "the", "x'), halt, ('", "1", "99", "none", "in the", "yes", "é" * 30]
    channel = grpc.insecure_channel(server.address)
    stub = command_pb2_grpc.CommandStub(channel)
    before = remote.stats().triples
    try:
        for text in odd:
            try:
                stub.Parse(cmd.ParseRequest(text=text), timeout=30)
            except grpc.RpcError as exc:
                assert exc.code() == grpc.StatusCode.INVALID_ARGUMENT, (text, exc.details())
            result = remote.say(text, answers=answers)
            assert isinstance(result.ok, bool) and (result.ok or result.message), text
        for answer in answers:
            result = remote.say("Bring me a cup", answers=[answer] * 4)
            assert isinstance(result.ok, bool)
    finally:
        channel.close()
    assert remote.stats().triples == before


def test_a_user_who_gives_up_abandons_the_dialog(remote):
    class GaveUp(Exception):
        pass

    def answer(question):
        raise GaveUp(question.text)

    with pytest.raises(GaveUp, match="Which drink"):
        remote.say("Find a drink", user=answer)
    wait_until(lambda: remote.dialog_status().active_dialogs == 0, "ended")
