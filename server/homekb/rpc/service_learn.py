"""The Learn service (protos/homekb/v1/learn.proto): concept learning over a bidirectional stream.

Built as the Command service is (``stream_session``): each Learn stream is a session
of its own, whose ``Learner.learn`` runs in a thread of its own; its "user" is the
stream — asked which sense the object has, it sends the question to the client and
blocks until the client's next message arrives (a queue filled by a reader thread).
An answer, the end of the call (cancelled, deadline passed) and the server shutting
down wake it. The learner's progress callback looks at the same signals between its
steps, so a learn cancelled while it searches or computes features stops there too.
The ontology update is the learner's last step and one all-or-nothing write: a learn
that is cancelled before it leaves the KB as it was.

The image comes in the ``Teach`` message (at most ``Limits.max_image_bytes``, under the
4 MiB message limit) and is written to a private temporary file for the learner, which
checks it as it checks a local file (pixels, format); the file is removed afterwards.
"""

from __future__ import annotations

import os
import tempfile
import threading
from collections.abc import Iterator
from pathlib import Path

import grpc

from homekb.api.questions import Question
from homekb.api.types import Entity
from homekb.kb.knowledge import KnowledgeBase
from homekb.learning.features import EfficientNetLite2
from homekb.learning.images import IMAGE_SUFFIXES, ImageError
from homekb.learning.learner import Learner, default_source
from homekb.learning.web import WEB_SOURCES
from homekb.rpc.protoconv import entity_pb, question_pb
from homekb.rpc.errors import invalid
from homekb.rpc.handlers import Limits, checked_text
from homekb.rpc.stream_session import EOF, SessionSet, StreamSession, StreamUser
from homekb.v1 import command_pb2 as cmd
from homekb.v1 import learn_pb2 as lp

MAX_IMAGES_PER_QUERY = 50  # the "large" setting
ASK = {lp.ASK_UNSPECIFIED: "close", lp.ASK_CLOSE: "close", lp.ASK_ALWAYS: "always",
       lp.ASK_NEVER: "never"}


def _local_name(iri: str) -> str:
    return iri.rsplit("#", 1)[-1].rsplit("/", 1)[-1]


def _class_entity(iri: str, label: str = "") -> Entity:
    name = _local_name(iri)
    return Entity(iri=iri, name=name, label=label or name)


# ---------------------------------------------------------------- to messages


def senses_pb(analysis, assessment) -> lp.Senses:
    ranked = []
    for sc in assessment.ranked:
        s = sc.sense
        m = lp.SenseScore(number=s.number, synset=s.synset, lemmas=list(s.lemmas), gloss=s.gloss,
                          chain=[lp.Hypernym(synset=h.synset, name=h.name, lemmas=list(h.lemmas))
                                 for h in s.chain],
                          images=sc.images)
        if sc.score is not None:
            m.score = float(sc.score)
        ranked.append(m)
    out = lp.Senses(word=analysis.word, ranked=ranked, case=assessment.case,
                    threshold=float(assessment.threshold), backbone=analysis.backbone,
                    images_per_query=analysis.images_per_query, queries=analysis.queries,
                    images_found=analysis.images_found, features_computed=analysis.features_computed,
                    features_cached=analysis.features_cached)
    if assessment.margin is not None:
        out.margin = float(assessment.margin)
    return out


def learned_pb(result) -> lp.Learned:
    u = result.update
    labels = {c.iri: c.label for c in u.classes}
    update = lp.OntologyUpdate(
        classes_created=[lp.NewClass(entity=entity_pb(_class_entity(c.iri, c.label)), gloss=c.gloss,
                                     parent=c.parent, alt_labels=list(c.alt_labels),
                                     **({"synset": c.synset} if c.synset else {}))
                         for c in u.classes],
        word_class=entity_pb(_class_entity(u.word_class, labels.get(u.word_class, u.word))),
        instance=entity_pb(_class_entity(u.instance, u.instance_label)),
        graspable=u.graspable, triples_asserted=result.asserted)
    if u.attached_to is not None:
        update.attached_to.CopyFrom(entity_pb(u.attached_to))
    if u.placement is not None:
        update.location_property = u.placement.property
        update.place.CopyFrom(entity_pb(u.placement.place))
        update.where = u.placement.said
    d = result.decision
    out = lp.Learned(word=result.word, decided_by=d.decided_by, note=d.note, update=update,
                     message=result.message,
                     dialog=[cmd.Exchange(label=q.label, question=q.text,
                                          **({"answer": a} if a is not None else {}))
                             for q, a in d.asked])
    if d.sense is not None:
        out.sense = d.sense.synset
    return out


# ---------------------------------------------------------------- one stream


class LearnSession(StreamSession):
    """One Learn call: a Teach in, progress, scores and questions out, then what was learned."""

    rpc = "Learn"
    what = "learn"
    shutdown_message = "the homekb server is shutting down: the learn is stopped, nothing of it was kept"

    def work(self) -> None:
        message = self._next("Teach message")
        if message is EOF:
            raise invalid("expected a Teach message with the name and the image")
        if message.WhichOneof("turn") != "teach":
            raise invalid("expected a Teach message with the name and the image first; an "
                          "Answer is only for a question the robot asked")
        result = self._run(message.teach)
        self._stop_if_ended()
        self._outbox.put(lp.LearnEvent(learned=learned_pb(result)))

    def _run(self, teach: lp.Teach):
        lim = self._limits
        name = checked_text(teach.name, "the name", lim.max_name_chars)
        where = (checked_text(teach.where, "where", lim.max_command_chars, required=False) or None
                 if teach.HasField("where") else None)
        shown = checked_text(teach.image_name, "the image name", lim.max_name_chars,
                             required=False) or "the image"
        size = len(teach.image)
        if size == 0:
            raise invalid("the image is empty: send the picture's bytes in Teach.image")
        if size > lim.max_image_bytes:
            raise invalid(f"the image is {size:,} bytes; at most {lim.max_image_bytes:,} bytes "
                          f"({lim.max_image_bytes / 2**20:.2f} MiB) are accepted")
        n = teach.images_per_query or "small"
        if not isinstance(n, str) and not 1 <= n <= MAX_IMAGES_PER_QUERY:
            raise invalid(f"images_per_query is {n}; it must be 1 to {MAX_IMAGES_PER_QUERY} "
                          "(0: the default, 10)")
        ask = ASK.get(teach.ask)
        if ask is None:
            raise invalid(f"unknown ask policy {teach.ask}; use one of "
                          + ", ".join(lp.AskPolicy.Name(v) for v in ASK))
        web = checked_text(teach.web, "the web image source", lim.max_name_chars, required=False) or None
        if web is not None and web not in WEB_SOURCES + ("off",):
            raise invalid(f"unknown web image source {web!r}; use one of {', '.join(WEB_SOURCES)} or off")
        learner = self._service.learner(n, ask, web)
        suffix = Path(shown).suffix.lower()
        fd, tmp = tempfile.mkstemp(prefix="homekb-learn-",
                                   suffix=suffix if suffix in IMAGE_SUFFIXES else "")
        try:
            with os.fdopen(fd, "wb") as f:
                f.write(teach.image)
            try:
                return learner.learn(name, tmp, where=where, user=StreamUser(self),
                                     progress=self._progress, on_scores=self._scores)
            except ImageError as exc:
                raise ImageError(str(exc).replace(tmp, shown)) from None
        finally:
            os.unlink(tmp)

    def _progress(self, p) -> None:
        self._stop_if_ended()  # between the learner's steps: a cancelled learn goes no further
        self._outbox.put(lp.LearnEvent(progress=lp.LearnProgress(
            stage=p.stage, done=p.done, total=p.total, message=p.message)))

    def _scores(self, analysis, assessment) -> None:
        self._stop_if_ended()
        self._outbox.put(lp.LearnEvent(senses=senses_pb(analysis, assessment)))

    def ask(self, question: Question) -> str | None:
        self._stop_if_ended()
        self._outbox.put(lp.LearnEvent(question=question_pb(question)))
        return self._answer(question, f'expected an Answer to "{question.text}", not another Teach')


# ---------------------------------------------------------------- the service


class _LockedBackbone:
    """One feature network for every stream, used by one at a time (the model is shared)."""

    def __init__(self, backbone) -> None:
        self._backbone = backbone
        self._lock = threading.Lock()
        self.name, self.key, self.dim = backbone.name, backbone.key, backbone.dim

    def embed(self, images):
        with self._lock:
            return self._backbone.embed(images)


class LearnService:
    """Servicer of ``homekb.v1.Learn``."""

    READ_ONLY: frozenset[str] = frozenset()

    def __init__(self, kb: KnowledgeBase, limits: Limits = Limits()) -> None:
        self.kb = kb
        self.limits = limits
        self._lock = threading.Lock()     # the shared backbone and source, made once
        self._sessions = SessionSet(limits.max_learns, f"at most {limits.max_learns} learns at once; "
                                    "try again when one has ended")
        self._backbone = None
        self._sources: dict[str | None, object] = {}   # web choice -> image source

    def learner(self, images, ask: str, web: str | None = None):
        """A Learner over the server's KB, with the shared backbone and the image source
        for ``web`` (None: the server's own setting), each made once."""
        with self._lock:
            if self._backbone is None:
                self._backbone = _LockedBackbone(EfficientNetLite2())
            if web not in self._sources:
                self._sources[web] = default_source(self.kb.data_dir, web=web)
            source = self._sources[web]
        return Learner(self.kb, source=source, backbone=self._backbone, images=images, ask=ask)

    def Learn(self, requests: Iterator, context: grpc.ServicerContext) -> Iterator[lp.LearnEvent]:
        return self._sessions.admit(LearnSession(self, requests, context))

    def session_ended(self, session: LearnSession) -> None:
        self._sessions.ended(session)

    def shutdown(self) -> None:
        """Refuse new learns and stop the open ones with UNAVAILABLE."""
        self._sessions.shutdown()
