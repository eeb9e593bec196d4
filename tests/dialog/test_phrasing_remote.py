"""Commands as people say them over gRPC (issue 14): the Converse stream of a real server
asks "Did you mean ...?" as a question of its own type, and one stream
(``HomekbClient.conversation()``) is one conversation, so "Bring it to me" refers to the
sentence before it."""

from __future__ import annotations


def test_did_you_mean_and_it_over_the_converse_stream(remote):
    asked = []

    def user(question):
        asked.append((question.label, question.text, question.expects))
        return "yes"

    first = remote.say("Find the bottel of wine", user=user)
    assert asked == [("did_you_mean", "Did you mean the bottle of wine?", "yes_no")]
    assert first.ok and first.goals[0].object.referent.entity.name == "bottle_of_wine"
    refused = remote.say("Find the bottel of wine", answers=["no"])
    assert not refused.ok and "'bottel of wine'" in refused.message


def test_a_refusal_for_people_over_the_stream(remote):
    result = remote.say("Take Michael to the exit")
    assert not result.ok and "people" in result.message and "learn" not in result.message


def test_it_refers_to_the_sentence_before_on_the_same_stream(remote):
    with remote.conversation() as conversation:
        assert conversation.say("Find the milk").ok
        result = conversation.say("Bring it to me")
    assert result.ok, result.message
    assert [s.obj.name for s in result.plan if s.action == "hand_over"] == ["milk"]
