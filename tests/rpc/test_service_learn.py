"""The Learn service against a real ``homekb serve`` on 127.0.0.1: a full learn over the
stream (progress, senses, a question, the ontology update), image limits, bad input, and a
cancelled learn that leaves the KB as it was.

The server's learning cache is the one the learning tests share (``learning_cache``), so
the wrench's features are computed once per run.
"""

from __future__ import annotations

import http.server
import io
import json
import queue
import threading
import time
from pathlib import Path
from urllib.parse import unquote_plus

import grpc
import pytest
from PIL import Image

from conftest import run_homekb
from homekb.api import errors
from homekb.learning.captions import TUXPAINT_DIR
from homekb.rpc.errors import ServiceError
from homekb.v1 import command_pb2 as cmd
from homekb.v1 import learn_pb2 as lp
from homekb.v1 import learn_pb2_grpc

WRENCH = TUXPAINT_DIR / "household" / "tools" / "wrench.png"
FIXTURES = Path(__file__).resolve().parents[1] / "learning" / "fixtures"


class _Commons(http.server.BaseHTTPRequestHandler):
    """Wikimedia Commons' API on 127.0.0.1: every search is answered with the hand-written
    fixture of tests/learning/fixtures (its addresses made local), thumbnails drawn here."""

    requests: list[str] = []

    def do_GET(self):  # noqa: N802 - http.server's name
        type(self).requests.append(self.path)
        base = f"http://127.0.0.1:{self.server.server_address[1]}"
        if self.path.startswith("/w/api.php?"):
            body = (FIXTURES / "commons_washer_seal.json").read_text().replace(
                "https://upload.wikimedia.org", base).encode()
        else:
            buf = io.BytesIO()
            Image.new("RGB", (64, 64), (90, 90, 100)).save(buf, "PNG")
            body = buf.getvalue()
        self.send_response(200)
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        self.wfile.write(body)

    def log_message(self, *args):
        pass


@pytest.fixture(scope="module")
def commons():
    srv = http.server.ThreadingHTTPServer(("127.0.0.1", 0), _Commons)
    threading.Thread(target=srv.serve_forever, daemon=True).start()
    yield f"http://127.0.0.1:{srv.server_address[1]}"
    srv.shutdown()
    srv.server_close()


@pytest.fixture(scope="module")
def server(serve, tmp_path_factory, learning_cache, commons):
    """A server whose KB shares the run's learning cache, so each image goes through the
    network once; its Wikimedia Commons is the local ``commons`` (used only when a client
    asks for it: the web is off by default)."""
    data = tmp_path_factory.mktemp("learn-server") / "data"
    data.mkdir()
    (learning_cache / "learning").mkdir(exist_ok=True)
    (data / "learning").symlink_to(learning_cache / "learning")
    return serve(data_dir=data, env={"HOMEKB_COMMONS_URL": commons, "HOMEKB_WEB_IMAGES": ""})


@pytest.fixture()
def client(server):
    with server.client(timeout=60) as c:
        yield c


class LearnStream:
    """A Learn call driven message by message, as another language's client would."""

    def __init__(self, channel, timeout=300):
        self._out: queue.Queue = queue.Queue()
        self.call = learn_pb2_grpc.LearnStub(channel).Learn(iter(self._out.get, None), timeout=timeout)

    def teach(self, **kw):
        self._out.put(lp.LearnTurn(teach=lp.Teach(**kw)))

    def answer(self, text=None):
        self._out.put(lp.LearnTurn(answer=cmd.Answer(text=text) if text is not None else cmd.Answer()))

    def close(self):
        self._out.put(None)

    def until(self, kind):
        """The events up to and including the first of ``kind``."""
        seen = []
        for event in self.call:
            seen.append(event)
            if event.WhichOneof("event") == kind:
                return seen
        raise AssertionError(f"the stream ended without a {kind}: {[e.WhichOneof('event') for e in seen]}")


def kb_state(client):
    return {g.graph: g.triples for g in client.graphs()}


def test_a_full_learn_over_the_stream(client):
    stream = LearnStream(client.channel)
    stream.teach(name="wrench", image=WRENCH.read_bytes(), image_name="wrench.png",
                 where="on the sideboard", images_per_query=3, ask=lp.ASK_ALWAYS)
    before_question = stream.until("question")
    kinds = [e.WhichOneof("event") for e in before_question]
    stages = [e.progress.stage for e in before_question if e.HasField("progress")]
    assert stages[0] == "senses" and "search" in stages and "scores" in stages
    assert kinds.index("senses") < kinds.index("question")
    senses = next(e.senses for e in before_question if e.HasField("senses"))
    assert senses.word == "wrench" and senses.ranked[0].synset == "wrench.n.03"
    assert all(s.images > 0 and s.HasField("score") for s in senses.ranked)
    assert senses.images_per_query == 3 and senses.backbone == "efficientnet-lite2"
    question = before_question[-1].question
    assert question.label == "confirm" and "spanner" in question.text   # ASK_ALWAYS confirms
    stream.answer("yes")
    rest = stream.until("learned")
    learned = rest[-1].learned
    stream.close()
    assert [e.progress.stage for e in rest if e.HasField("progress")][-1] == "update"
    assert learned.sense == "wrench.n.03" and learned.decided_by == "user"
    assert [(x.question, x.answer) for x in learned.dialog] == [(question.text, "yes")]
    u = learned.update
    assert u.word_class.label == "wrench" and u.instance.iri and u.triples_asserted > 0
    assert [c.entity.label for c in u.classes_created][0] == "wrench"
    assert u.place.name == "sideboard" and u.location_property.endswith("isOn")
    assert learned.message.startswith("I saved the wrench, on the sideboard")
    # the server's KB knows it at once: the command grammar finds the spanner
    found = client.say("Find the spanner")
    assert found.ok and found.plan[-1].target.name == "sideboard"
    assert client.check() == []


def test_the_client_learns_and_answers(client):
    asked, stages = [], []
    out = client.learn("wrench", WRENCH, where="on the desk", images_per_query=3, ask="always",
                       user=lambda q: asked.append(q.text) or "yes",
                       on_progress=lambda p: stages.append(p.stage))
    assert out.sense == "wrench.n.03" and len(asked) == 1
    assert out.senses.ranked[0].synset == "wrench.n.03"
    assert out.learned.update.place.name == "desk" and stages[-1] == "update"
    assert out.senses.features_computed + out.senses.features_cached > 0
    assert out.to_json()["update"]["place"]["name"] == "desk"


def test_the_client_chooses_a_web_image_source(client):
    """``web`` crosses the stream: the server searches Wikimedia Commons (here a local one)
    for that learn only; without it, the server's own setting (off) holds."""
    _Commons.requests.clear()
    plain = client.learn("wrench", WRENCH, images_per_query=2, ask="never")
    assert plain.sense and _Commons.requests == []
    out = client.learn("wrench", WRENCH, images_per_query=2, ask="never", web="commons")
    searched = [unquote_plus(p) for p in _Commons.requests if p.startswith("/w/api.php")]
    assert out.sense and searched and all("gsrsearch=filetype:bitmap wrench" in p for p in searched)
    assert any(p.startswith("/wikipedia/commons/thumb/") for p in _Commons.requests)  # pictures fetched
    with pytest.raises(errors.InvalidArgument, match="unknown web image source 'google'"):
        client.learn("wrench", WRENCH, web="google")


def test_an_oversized_image_is_refused_naming_the_limit(client):
    before = kb_state(client)
    with pytest.raises(errors.InvalidArgument, match=r"4,150,000 bytes; at most 4,128,768 bytes"):
        client.learn("wrench", b"\x89PNG" + b"\0" * (4_150_000 - 4))
    with pytest.raises(ServiceError) as info:   # over the 4 MiB message limit: grpc refuses it
        client.learn("wrench", b"\0" * 5_000_000)
    assert info.value.status == grpc.StatusCode.RESOURCE_EXHAUSTED and "4194304" in str(info.value)
    assert kb_state(client) == before


def test_bad_input_is_refused_before_anything_is_stored(client, tmp_path):
    before = kb_state(client)
    notes = tmp_path / "notes.jpg"
    notes.write_text("not a picture at all")
    with pytest.raises(errors.InvalidArgument, match=r"not an image file .*: notes\.jpg$"):
        client.learn("wrench", notes)
    with pytest.raises(errors.InvalidArgument, match="not an image file"):
        stream = LearnStream(client.channel)
        stream.teach(name="wrench", image=b"not a picture", image_name="notes.jpg")
        try:
            stream.until("learned")
        except grpc.RpcError as exc:
            assert exc.code() == grpc.StatusCode.INVALID_ARGUMENT
            assert exc.details().endswith(": notes.jpg") and "homekb-learn-" not in exc.details()
            raise errors.InvalidArgument(exc.details()) from None
    with pytest.raises(errors.InvalidArgument, match="the image is empty"):
        client.learn("wrench", b"")
    with pytest.raises(errors.NotFound, match="blorfing"):
        client.learn("blorfing", WRENCH)
    with pytest.raises(errors.NotFound, match="moon"):
        client.learn("wrench", WRENCH, where="on the moon")
    with pytest.raises(errors.InvalidArgument, match="images_per_query is 500"):
        client.learn("wrench", WRENCH, images_per_query=500)
    assert kb_state(client) == before


@pytest.mark.parametrize("when", ["at the question", "during the analysis"])
def test_a_cancelled_learn_leaves_the_kb_unchanged(client, when):
    before = kb_state(client)
    stream = LearnStream(client.channel)
    stream.teach(name="wrench", image=WRENCH.read_bytes(), image_name="wrench.png",
                 where="on the armchair", images_per_query=3, ask=lp.ASK_ALWAYS)
    stream.until("question" if when == "at the question" else "progress")
    stream.call.cancel()
    with pytest.raises(grpc.RpcError) as info:
        stream.until("learned")
    assert info.value.code() == grpc.StatusCode.CANCELLED
    time.sleep(3)   # what is left of the analysis (all cached) would be done by now
    assert kb_state(client) == before
    found = client.say("Find the wrench", answers=[])
    assert not any(s.target is not None and s.target.name == "armchair" for s in found.plan)
    # and the server goes on learning
    out = client.learn("wrench", WRENCH, images_per_query=3, ask="never")
    assert out.sense == "wrench.n.03"


def test_cli_learn_with_server(server, tmp_path):
    done = run_homekb("learn", "--name", "wrench", "--image", str(WRENCH), "--images", "3",
                      "--ask", "always", "--answer", "yes", "--where", "on the sideboard",
                      "--server", server.address, data_dir=tmp_path / "unused", timeout=300)
    assert done.returncode == 0, done.stderr
    assert "* 3." in done.stdout and "wrench.n.03" in done.stdout
    assert "robot: I saved the wrench, on the sideboard" in done.stdout
    assert "[update]" in done.stderr                      # progress goes to stderr
    as_json = run_homekb("learn", "--name", "wrench", "--image", str(WRENCH), "--images", "3",
                         "--json", "--quiet", "--server", server.address, data_dir=tmp_path / "unused")
    assert as_json.returncode == 0, as_json.stderr
    out = json.loads(as_json.stdout)
    assert out["sense"] == "wrench.n.03" and out["senses"]["ranked"][0]["synset"] == "wrench.n.03"
    assert not (tmp_path / "unused").exists()             # the local KB is never opened
    bad = run_homekb("learn", "--name", "wrench", "--image", "/etc/hostname",
                     "--server", server.address, data_dir=tmp_path / "unused")
    assert bad.returncode == 2 and "not an image file" in bad.stderr and "hostname" in bad.stderr
