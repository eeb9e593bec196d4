"""The Python client of a homekb server: the facade's methods, over gRPC.

    from homekb.client import HomekbClient
    with HomekbClient("127.0.0.1:50051") as kb:
        kb.ask("Drink and (hasDefaultLocation some Table)")
        kb.default_locations("mug")
        result = kb.say("Find a drink", answers=["the milk"])   # an Interpretation
        kb.assert_facts([("hw:soda", "home:isOn", "hw:dining_table")])
        kb.learn("wrench", "wrench.png", where="on the sideboard")  # a LearnOutcome

The client implements the knowledge API (``homekb.api.protocol.KnowledgeAPI``), as the
facade does: its uniform methods are built from the declaration by :func:`_uniform`
(arguments into the request's fields, the reply back into the declared result type);
only those declared ``custom`` are written below, with the Command and Learn services.
Answers come back as the same dataclasses a local KnowledgeBase returns (Entity,
DLAnswer, Violation, PlaceCandidate, Place, Interpretation with its plan and steps), and
errors as the same exceptions (DLSyntaxError with its column, NotFound,
PlaceNotUnderstood, ...), so code and output do not depend on where the KB runs.
Failures of the call itself (unreachable, deadline, refused token) raise
``ServiceError`` with the gRPC status.
"""

from __future__ import annotations

import os
import queue
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import grpc
from google.protobuf import empty_pb2

from homekb.api import errors
from homekb.api.goals import Goal, Interpretation
from homekb.api.protocol import Declared, Text, fill_uniform
from homekb.api.learned import relation_of
from homekb.api.memory import PlaceEvent
from homekb.api.questions import Question
from homekb.api.robot import Answerer, as_user
from homekb.api.types import DLAnswer, FactTriple, LiteralValue, Stats, Violation
from homekb.api.vocab import OBSERVATIONS_GRAPH, SERVER_ENV, TOKEN_ENV
from homekb.rpc import protoconv as pc
from homekb.rpc.errors import ServiceError, error_from_rpc
from homekb.v1 import command_pb2 as cmd
from homekb.v1 import command_pb2_grpc
from homekb.v1 import knowledge_pb2 as kn
from homekb.v1 import knowledge_pb2_grpc
from homekb.v1 import learn_pb2 as lp
from homekb.v1 import learn_pb2_grpc


@dataclass(frozen=True)
class WriteOutcome:
    """The server's answer to a write (after ARMOR): applied or refused, and whether the
    KB is consistent right after it."""

    accepted: bool
    count: int
    refusal: str
    is_consistent: bool
    violations: tuple[Violation, ...]


@dataclass(frozen=True)
class DialogStatus:
    active_dialogs: int
    max_dialogs: int


AUDIO_CHUNK = 32_000  # bytes of raw audio a message: 1 s at 16 kHz s16le


class Conversation:
    """One Converse stream: say commands one after another, answering the robot's questions.
    Use ``HomekbClient.conversation()`` as a context manager; leaving it ends the stream."""

    def __init__(self, client: HomekbClient, timeout: float | None) -> None:
        self._client = client
        self._outgoing: queue.Queue = queue.Queue()
        self._responses = client._command.Converse(self._requests(), timeout=timeout,
                                                   metadata=client._metadata)
        self._closed = False

    def _requests(self) -> Iterator[cmd.ClientTurn]:
        while True:
            message = self._outgoing.get()
            if message is None:
                return
            yield message

    def say(self, text: str, *, answers: Sequence[str] | None = None, user: Answerer | None = None,
            policy: str = "best", plan_acts: bool = True,
            on_progress: Callable[[cmd.ExecutionProgress], None] | None = None) -> Interpretation:
        """Give a command; answer each question with ``user`` (anything with
        ``answer(question)``, or a function) or from ``answers`` in order. ``plan_acts`` False:
        the plan's subtasks are not counted as act steps (the caller executes them)."""
        if policy not in pc.POLICIES:
            raise errors.InvalidArgument(f"policy must be one of {', '.join(pc.POLICIES)}, not {policy!r}")
        answerer = as_user(user, answers)
        self._outgoing.put(cmd.ClientTurn(say=cmd.Say(text=text, policy=pc.POLICIES[policy],
                                                       plan_acts=plan_acts)))

        def answer(question: cmd.Question) -> None:
            said = answerer.answer(pc.question(question))
            self._outgoing.put(cmd.ClientTurn(answer=cmd.Answer(text=said) if said is not None else cmd.Answer()))

        return self._until_result({"question": answer, "progress": on_progress})

    def _until_result(self, on_turn: dict[str, Callable[[Any], None] | None]) -> Interpretation:
        """Read the server's turns up to the result: a turn of each kind in ``on_turn`` goes to
        its handler; the plan and the result make the Interpretation."""
        plan = cmd.Plan()
        try:
            for turn in self._responses:
                which = turn.WhichOneof("turn")
                if which == "plan":
                    plan = turn.plan
                elif which == "result":
                    return pc.interpretation(plan, turn.result)
                elif on_turn.get(which) is not None:
                    on_turn[which](getattr(turn, which))
        except grpc.RpcError as exc:
            self._closed = True
            raise self._client._error(exc) from None
        raise ServiceError(grpc.StatusCode.UNKNOWN, "the server ended the dialog without a result")

    def say_spoken(self, utterances: Iterable[bytes | None] | Callable[[Question | None], bytes | None], *,
                   speak: bool = False, policy: str = "best", plan_acts: bool = True,
                   on_heard: Callable[[cmd.Heard], None] | None = None,
                   on_speech: Callable[[str, bytes], None] | None = None) -> Interpretation:
        """Give a command by voice: each utterance is raw 16 kHz mono s16le audio, heard by the
        server (the command, then the answer to each question, a "Did you say" one included).
        ``utterances``: in order, or a function of the question (None for the command) that
        returns the next; None gives no answer. ``speak``: the robot's sentences come back as
        WAV, handed to ``on_speech(text, wav)``; each hearing to ``on_heard``."""
        if policy not in pc.POLICIES:
            raise errors.InvalidArgument(f"policy must be one of {', '.join(pc.POLICIES)}, not {policy!r}")
        if callable(utterances):
            next_utterance = utterances
        else:
            pending = iter(utterances)
            next_utterance = lambda _question: next(pending, None)  # noqa: E731

        def send(pcm: bytes | None) -> None:
            if pcm is None:
                self._outgoing.put(cmd.ClientTurn(answer=cmd.Answer()))
                return
            for i in range(0, len(pcm), AUDIO_CHUNK):
                self._outgoing.put(cmd.ClientTurn(audio=cmd.Audio(pcm=pcm[i:i + AUDIO_CHUNK])))
            self._outgoing.put(cmd.ClientTurn(audio=cmd.Audio(end=True)))

        self._outgoing.put(cmd.ClientTurn(say=cmd.Say(listen=True, speak=speak, policy=pc.POLICIES[policy],
                                                       plan_acts=plan_acts)))
        send(next_utterance(None))
        return self._until_result({
            "question": lambda question: send(next_utterance(pc.question(question))),
            "heard": on_heard,
            "speech": (lambda speech: on_speech(speech.text, speech.wav)) if on_speech is not None else None,
        })

    def close(self) -> None:
        """Half-close the stream and wait for the server to end it (cancel if it does not)."""
        if self._closed:
            return
        self._closed = True
        self._outgoing.put(None)
        try:
            for _ in self._responses:
                pass
        except grpc.RpcError:
            pass

    def cancel(self) -> None:
        """Abandon the dialog at once (the server unwinds it; nothing of it is kept)."""
        self._closed = True
        self._responses.cancel()
        self._outgoing.put(None)

    def __enter__(self) -> Conversation:
        return self

    def __exit__(self, exc_type: object, *exc: object) -> None:
        if exc_type is None:
            self.close()
        else:  # an error on our side (a user who gave up, Ctrl-C): abandon, do not finish
            self.cancel()


@dataclass(frozen=True)
class LearnOutcome:
    """What a learn over the server did: the senses scored (``senses``, a
    ``homekb.v1.Senses``; None when no scores came, e.g. an error before) and the result
    (``learned``, a ``homekb.v1.Learned``: the sense chosen, the dialog, the update)."""

    senses: lp.Senses | None
    learned: lp.Learned

    @property
    def sense(self) -> str | None:
        return self.learned.sense if self.learned.HasField("sense") else None

    @property
    def message(self) -> str:
        return self.learned.message

    @property
    def instance(self) -> str | None:
        """The new individual's IRI (None when nothing was learned)."""
        return self.learned.update.instance.iri or None

    @property
    def place(self) -> str | None:
        """Where the KB now believes the new object is (None: unknown)."""
        update = self.learned.update
        return update.place.iri if update.HasField("place") and update.place.iri else None

    @property
    def relation(self) -> str:
        """How it is at its place: "on", "in" or "room"."""
        return relation_of(self.learned.update.location_property)

    @property
    def questions(self) -> int:
        """How many questions the robot asked."""
        return len(self.learned.dialog)

    def to_json(self) -> dict:
        from google.protobuf.json_format import MessageToDict

        return {"senses": MessageToDict(self.senses) if self.senses is not None else None,
                **MessageToDict(self.learned)}


_ASK = {"close": lp.ASK_CLOSE, "always": lp.ASK_ALWAYS, "never": lp.ASK_NEVER}


class HomekbClient:
    """A connection to a homekb server. ``target`` defaults to ``$HOMEKB_SERVER`` or
    127.0.0.1:50051; ``token`` to ``$HOMEKB_TOKEN``; ``root_certificates`` (PEM bytes)
    turns TLS on (``tls=True`` uses the system's roots). ``timeout`` is each query's deadline."""

    def __init__(self, target: str | None = None, *, token: str | None = None,
                 root_certificates: bytes | None = None, tls: bool = False,
                 timeout: float | None = 30.0, server_name: str | None = None) -> None:
        self.target = target or os.environ.get(SERVER_ENV) or "127.0.0.1:50051"
        self.timeout = timeout
        token = token if token is not None else os.environ.get(TOKEN_ENV) or None
        self._metadata = (("authorization", f"Bearer {token}"),) if token else ()
        options = [("grpc.max_receive_message_length", 64 * 1024 * 1024)]
        if server_name:
            options.append(("grpc.ssl_target_name_override", server_name))
        if root_certificates is not None or tls:
            creds = grpc.ssl_channel_credentials(root_certificates=root_certificates)
            self._channel = grpc.secure_channel(self.target, creds, options=options)
        else:
            self._channel = grpc.insecure_channel(self.target, options=options)
        self._knowledge = knowledge_pb2_grpc.KnowledgeStub(self._channel)
        self._command = command_pb2_grpc.CommandStub(self._channel)
        self._learn = learn_pb2_grpc.LearnStub(self._channel)

    # ------------------------------------------------------------------ plumbing

    def close(self) -> None:
        self._channel.close()

    def __enter__(self) -> HomekbClient:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    @property
    def channel(self) -> grpc.Channel:
        return self._channel

    def _error(self, exc: grpc.RpcError, query: str | None = None) -> Exception:
        err = error_from_rpc(exc, query=query)
        if isinstance(err, ServiceError) and err.status == grpc.StatusCode.UNAVAILABLE:
            return ServiceError(err.status, f"cannot reach the homekb server at {self.target}: {err}")
        return err

    def _call(self, method: str, request: Any, *, query: str | None = None) -> Any:
        try:
            return getattr(self._knowledge, method)(request, timeout=self.timeout,
                                                     metadata=self._metadata)
        except grpc.RpcError as exc:
            raise self._error(exc, query) from None

    # ------------------------------------------------------------------ DL queries

    def ask(self, query: str, kind: str = "instances", direct: bool = False,
            limit: int | None = None, offset: int = 0, labels: bool = True) -> DLAnswer:
        """Answer a Manchester-syntax DL query (as ``KnowledgeBase.ask``)."""
        if kind not in pc.DL_KINDS:
            raise errors.InvalidArgument(f"kind must be one of {', '.join(pc.DL_KINDS)}, not {kind!r}")
        for name, value, low in (("limit", limit, 1), ("offset", offset, 0)):
            if value is not None and (isinstance(value, bool) or not isinstance(value, int)
                                      or not low <= value < 2 ** 32):
                raise errors.InvalidArgument(f"{name} must be a whole number from {low}, not {value!r}")
        answer = self._call("Query", kn.DLQuery(query=query, kind=pc.DL_KINDS[kind], direct=direct,
                                                limit=limit or 0, offset=offset, no_labels=not labels),
                            query=query)
        return pc.dl_answer(answer)

    # ------------------------------------------------------------------ the query language

    def tell(self, text: str) -> int:
        """As ``KnowledgeBase.tell``: the triples written, or errors.Inconsistent when refused."""
        return self._call("Tell", kn.TellRequest(statements=text)).asserted

    # ------------------------------------------------------------------ the store

    @staticmethod
    def _facts(triples: Iterable[FactTriple]) -> list[kn.Fact]:
        out = []
        for s, p, o in triples:
            f = kn.Fact(subject=s, predicate=p)
            lit = LiteralValue.of(o)
            if lit is None:
                f.entity = str(o)
            else:
                f.literal.CopyFrom(pc.literal_pb(lit))
            out.append(f)
        return out

    @staticmethod
    def _outcome(m: kn.WriteResult) -> WriteOutcome:
        return WriteOutcome(accepted=m.accepted, count=m.count, refusal=m.refusal,
                            is_consistent=m.is_consistent,
                            violations=tuple(pc.violation(v) for v in m.violations))

    def assert_facts(self, triples: Iterable[FactTriple], graph: str = OBSERVATIONS_GRAPH) -> WriteOutcome:
        """Add facts as one all-or-nothing change; a change that would make the KB
        inconsistent comes back not accepted, with the reason, and nothing is written.
        Objects are names, LiteralValue or Python bool / int / float (as the facade)."""
        return self._outcome(self._call("AssertFacts", kn.AssertRequest(facts=self._facts(triples),
                                                                          graph=graph)))

    def retract_facts(self, triples: Iterable[FactTriple], graph: str | None = None) -> WriteOutcome:
        """Remove facts (from ``graph``, or from every graph) as one change."""
        return self._outcome(self._call("RetractFacts", kn.RetractRequest(facts=self._facts(triples),
                                                                            graph=graph or "")))

    def assert_triples(self, triples: Iterable[FactTriple], graph: str = OBSERVATIONS_GRAPH) -> int:
        """As ``KnowledgeBase.assert_triples``: the count, or errors.Inconsistent when refused."""
        outcome = self.assert_facts(triples, graph)
        if not outcome.accepted:
            raise errors.Inconsistent(outcome.refusal)
        return outcome.count

    def retract_triples(self, triples: Iterable[FactTriple], graph: str | None = None) -> int:
        """As ``KnowledgeBase.retract_triples``."""
        outcome = self.retract_facts(triples, graph)
        if not outcome.accepted:
            raise errors.Inconsistent(outcome.refusal)
        return outcome.count

    def remember(self, events: Iterable[PlaceEvent]) -> int:
        """As ``KnowledgeBase.remember``: sightings and claims, in order, as one journaled write."""
        events = list(events)
        if not events:
            return 0
        return self._call("Remember", kn.RememberRequest(events=[pc.place_event_pb(e) for e in events])).recorded

    def check(self) -> list[Violation]:
        """The consistency report: empty when consistent."""
        return [pc.violation(v) for v in self._call("Check", empty_pb2.Empty()).violations]

    def export_turtle(self) -> tuple[str, int]:
        """The whole KB as Turtle text, and its triple count."""
        try:
            chunks = list(self._knowledge.Export(kn.ExportRequest(), timeout=self.timeout,
                                                 metadata=self._metadata))
        except grpc.RpcError as exc:
            raise self._error(exc) from None
        triples = chunks[0].triples if chunks else 0
        return b"".join(c.data for c in chunks).decode("utf-8"), triples

    def export(self, path: str | Path) -> int:
        """Write the whole KB as Turtle to a local file; returns the triple count."""
        path = Path(path)
        if path.parent and not path.parent.exists():
            raise errors.NotFound(f"no such directory: {path.parent}")
        text, triples = self.export_turtle()
        path.write_text(text, encoding="utf-8")
        return triples

    def stats(self) -> Stats:
        """Size of the store: triples, graphs, the server's data directory."""
        info = self._call("Info", empty_pb2.Empty())
        return Stats(triples=info.triples, graphs=len(info.graphs), data_dir=info.data_dir or None)

    # ------------------------------------------------------------------ commands

    def conversation(self, timeout: float | None = None) -> Conversation:
        """A Converse stream for several commands in a row (``timeout``: the whole stream's)."""
        return Conversation(self, timeout)

    def say(self, text: str, *, answers: Sequence[str] | None = None, user: Answerer | None = None,
            policy: str = "best", plan_acts: bool = True, timeout: float | None = None) -> Interpretation:
        """Give the robot a command, as ``homekb say``: answers from ``answers`` in order or
        from ``user`` (an object with ``answer(question)``, or a function of the question)."""
        with self.conversation(timeout) as conv:
            return conv.say(text, answers=answers, user=user, policy=policy, plan_acts=plan_acts)

    def say_spoken(self, utterances: Iterable[bytes | None] | Callable[[Question | None], bytes | None], *,
                   speak: bool = False, policy: str = "best", timeout: float | None = None,
                   **callbacks: Any) -> Interpretation:
        """A spoken command (``Conversation.say_spoken``): raw 16 kHz s16le utterances in, the
        server hears them; ``on_heard``, ``on_speech`` as there."""
        with self.conversation(timeout) as conv:
            return conv.say_spoken(utterances, speak=speak, policy=policy, **callbacks)

    def parse(self, text: str) -> list[Goal]:
        """The goals of a command, grounded, before refinement (as ``homekb parse``)."""
        try:
            found = self._command.Parse(cmd.ParseRequest(text=text), timeout=self.timeout,
                                        metadata=self._metadata)
        except grpc.RpcError as exc:
            raise self._error(exc) from None
        return [pc.goal(g) for g in found.goals]

    def dialog_status(self) -> DialogStatus:
        try:
            s = self._command.Status(empty_pb2.Empty(), timeout=self.timeout, metadata=self._metadata)
        except grpc.RpcError as exc:
            raise self._error(exc) from None
        return DialogStatus(active_dialogs=s.active_dialogs, max_dialogs=s.max_dialogs)

    # ------------------------------------------------------------------ learning

    def learn(self, name: str, image: str | Path | bytes, *, where: str | None = None,
              answers: Sequence[str] | None = None, user: Answerer | None = None,
              images_per_query: int = 0, ask: str = "close",
              on_progress: Callable[[lp.LearnProgress], None] | None = None,
              on_senses: Callable[[lp.Senses], None] | None = None,
              timeout: float | None = None, web: str | None = None) -> LearnOutcome:
        """Learn a new object from its name and a picture (a file or its bytes), as
        ``homekb learn``: the robot's question, if any, is answered by ``user`` or from
        ``answers``; ``on_progress`` and ``on_senses`` see the turns as they come.
        ``web``: a web image search the server adds ("openverse", "commons", "off";
        None: the server's own setting)."""
        if ask not in _ASK:
            raise errors.InvalidArgument(f"ask must be one of {', '.join(_ASK)}, not {ask!r}")
        answerer = as_user(user, answers)
        if isinstance(image, bytes):
            data, image_name = image, ""
        else:
            try:
                data, image_name = Path(image).read_bytes(), Path(image).name
            except OSError as exc:
                raise errors.InvalidArgument(f"cannot read the image {image}: {exc.strerror}") from None
        teach = lp.Teach(name=name, image=data, image_name=image_name,
                         images_per_query=images_per_query, ask=_ASK[ask], web=web or "")
        if where is not None:
            teach.where = where
        outgoing: queue.Queue = queue.Queue()
        outgoing.put(lp.LearnTurn(teach=teach))
        responses = self._learn.Learn(iter(outgoing.get, None), timeout=timeout, metadata=self._metadata)
        senses = None
        try:
            for event in responses:
                which = event.WhichOneof("event")
                if which == "progress" and on_progress is not None:
                    on_progress(event.progress)
                elif which == "senses":
                    senses = event.senses
                    if on_senses is not None:
                        on_senses(senses)
                elif which == "question":
                    said = answerer.answer(pc.question(event.question))
                    outgoing.put(lp.LearnTurn(answer=cmd.Answer(text=said) if said is not None
                                              else cmd.Answer()))
                elif which == "learned":
                    outgoing.put(None)
                    return LearnOutcome(senses, event.learned)
        except grpc.RpcError as exc:
            raise self._error(exc) from None
        except BaseException:
            responses.cancel()  # a user who gave up, Ctrl-C: abandon the learn, nothing is kept
            raise
        finally:
            outgoing.put(None)
        raise ServiceError(grpc.StatusCode.UNKNOWN, "the server ended the learn without a result")

    def health(self, service: str = "") -> str:
        """The standard health check: SERVING, NOT_SERVING, ... (no token needed)."""
        from grpc_health.v1 import health_pb2, health_pb2_grpc

        try:
            reply = health_pb2_grpc.HealthStub(self._channel).Check(
                health_pb2.HealthCheckRequest(service=service), timeout=self.timeout)
        except grpc.RpcError as exc:
            raise self._error(exc) from None
        return health_pb2.HealthCheckResponse.ServingStatus.Name(reply.status)


def _uniform(d: Declared) -> Callable[..., Any]:
    """The client method of a uniform declared one: its arguments into the RPC's request,
    the reply back into the declared result type (errors as the facade raises them)."""
    codec = pc.reply_codec(d)
    pc.check_request(d)
    signature = d.signature
    query = next((p for p, kind in d.text.items() if kind is Text.EXPRESSION), None)

    def method(self: HomekbClient, *args: Any, **kwargs: Any) -> Any:
        bound = signature.bind(self, *args, **kwargs)
        bound.apply_defaults()
        arguments = {k: v for k, v in bound.arguments.items() if k != "self"}
        reply = self._call(d.rpc, pc.request_pb(d, arguments),
                           query=arguments[query] if query is not None else None)
        return codec.from_pb(reply)

    method.__name__ = d.name
    method.__qualname__ = f"HomekbClient.{d.name}"
    method.__doc__ = d.doc
    method.__signature__ = signature  # type: ignore[attr-defined]
    return method


fill_uniform(HomekbClient, _uniform)


__all__ = ["Conversation", "DialogStatus", "HomekbClient", "LearnOutcome", "ServiceError", "WriteOutcome"]
