"""The sim's :class:`~homekb_sim.reasoner.Reasoner` over a homekb server (gRPC), for
``homekb episode run --server HOST:PORT``.

Every method goes through :class:`homekb.client.HomekbClient`: commands through the
Converse stream (the dialog answered by the episode's user), classes and rooms through DL
queries, places the user says through the server's grounding (Parse of "Go to <place>"),
beliefs through KnownLocations, observations through the store's triple writes, learning
through the Learn stream. The server plans each subtask as an act step; the executor here
records the acts it really does, so those planned ones are dropped from the record.
"""

from __future__ import annotations

from collections.abc import Sequence

from homekb.api import errors
from homekb.api.vocab import HOME_NS
from homekb.rpc.client import HomekbClient
from homekb.api.questions import User
from homekb.api.goals import Interpretation
from homekb.api.types import Entity

from homekb_sim.reasoner import (BeliefChange, Learned, Observation, Place, PlaceNotUnderstood, members_of, place_answer, write_observations)

HOME = HOME_NS
_RELATION = {"isOn": "on", "isInside": "in", "inRoom": "room"}


class GrpcReasoner:
    """:class:`Reasoner` over a running ``homekb serve`` (``client``: a HomekbClient)."""

    def __init__(self, client: HomekbClient, policy: str = "best") -> None:
        self.client = client
        self.policy = policy
        self._rooms: dict[str, bool] = {}

    @classmethod
    def connect(cls, target: str, policy: str = "best", **kw) -> GrpcReasoner:
        return cls(HomekbClient(target, **kw), policy)

    def close(self) -> None:
        self.client.close()

    # -- commands ----------------------------------------------------------------------

    def interpret(self, text: str, user: User) -> Interpretation:
        result = self.client.say(text, user=user, policy=self.policy)
        steps = result.record.steps
        n = len(result.plan)
        if result.ok and n and len(steps) >= n and all(s.kind == "act" for s in steps[-n:]):
            del steps[-n:]       # the server's planned acts; the executor records the real ones
        return result

    def members(self, iri: str) -> frozenset[str]:
        return members_of(self.client, iri)

    # -- places --------------------------------------------------------------------------

    def resolve_place(self, text: str) -> list[Place]:
        answer = place_answer(text)
        start, end = answer.phrase.span
        said = answer.text[start:end] or answer.phrase.text
        try:
            goals = self.client.parse(f"Go to {said}")
        except errors.KBError as exc:
            raise PlaceNotUnderstood(str(exc)) from None
        dest = goals[0].destination if goals else None
        if dest is None or not dest.referent.members:
            raise PlaceNotUnderstood(f"'{text}' names no room or piece of furniture I know")
        return self._places(dest.referent.members)

    def furniture_in(self, room_iri: str) -> list[Place]:
        return self._places(self.client.ask(f"Furniture and (locatedIn value <{room_iri}>)").results)

    def known_places(self, object_iri: str) -> list[Place]:
        return self._places([place for place, _prop in self.client.known_locations(object_iri)])

    def observe(self, observations: Sequence[Observation]) -> list[BeliefChange]:
        return write_observations(self.client, observations,
                                  lambda obj: [place.iri for place, _prop in self.client.known_locations(obj)])

    # -- learning ----------------------------------------------------------------------

    def learn(self, name: str, image: str, where: str | None, user: User, images: int = 3,
              ask: str = "close") -> Learned:
        out = self.client.learn(name, image, where=where, user=user, images_per_query=images, ask=ask,
                                timeout=600)
        update = out.learned.update
        place = update.place.iri if update.HasField("place") and update.place.iri else None
        rel = _RELATION.get(update.location_property.rsplit("#", 1)[-1], "on")
        return Learned(out.message, update.instance.iri, place, rel, out.sense, len(out.learned.dialog))

    # -- helpers -----------------------------------------------------------------------

    def _places(self, entities: Sequence[Entity]) -> list[Place]:
        out = []
        for e in entities:
            room = self.client.room_of(e.iri)
            is_room = self._is_room(e.iri)
            out.append(Place(e.iri, e.label, is_room, room.label if room is not None and not is_room else None))
        return out

    def _is_room(self, iri: str) -> bool:
        if iri not in self._rooms:
            self._rooms[iri] = self.client.individual_belongs_to_class(iri, HOME + "Room")
        return self._rooms[iri]
