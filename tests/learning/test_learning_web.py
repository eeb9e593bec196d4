"""The web image sources (Openverse, Wikimedia Commons) on answers in their documented
formats, served from 127.0.0.1.

Nothing is fetched from the internet: a local HTTP server replays the fixture files
(tests/learning/fixtures, written from the API's documented format) with the API's address
replaced by its own, and serves pictures drawn here as the thumbnails.
"""

from __future__ import annotations

import http.server
import io
import json
import threading
from pathlib import Path

import pytest
from PIL import Image

from homekb.api import errors
from homekb.learning.learner import Learner, default_source
from homekb.learning.features import ColourHistogram
from homekb.learning.sources import ImageQuery, MultiSource
from homekb.learning.web import (COMMONS_URL, OPENVERSE_URL, CommonsSource, OpenverseSource, WebError,
                                 parse_commons, parse_openverse, web_source)

FIXTURES = Path(__file__).parent / "fixtures"


def _png(colour) -> bytes:
    buf = io.BytesIO()
    Image.new("RGB", (64, 64), colour).save(buf, "PNG")
    return buf.getvalue()


class _Replay(http.server.BaseHTTPRequestHandler):
    """Answers /v1/images/?q=... from a fixture; /v1/images/<id>/thumb/ with a picture."""

    answers: dict[str, str] = {}
    commons: dict[str, str] = {"washer seal": "commons_washer_seal.json", "washer busy": "commons_ratelimited.json"}
    requests: list[str] = []

    def do_GET(self):  # noqa: N802 - http.server's name
        type(self).requests.append(self.path)
        base = f"http://127.0.0.1:{self.server.server_address[1]}"
        if self.path.startswith("/v1/images/?"):
            from urllib.parse import parse_qs, urlsplit
            q = parse_qs(urlsplit(self.path).query).get("q", [""])[0]
            name = self.answers.get(q)
            if name is None:
                body, status = b'{"result_count": 0, "page_count": 0, "results": []}', 200
            else:
                body = (FIXTURES / name).read_text().replace(OPENVERSE_URL, base).encode()
                status = 429 if "throttled" in name else 200
        elif self.path.startswith("/w/api.php?"):         # Wikimedia Commons
            from urllib.parse import parse_qs, urlsplit
            q = parse_qs(urlsplit(self.path).query).get("gsrsearch", [""])[0].removeprefix("filetype:bitmap ")
            name = self.commons.get(q, "commons_nothing.json")
            body, status = (FIXTURES / name).read_text().replace(COMMONS_URL, base).replace(
                "https://upload.wikimedia.org", base).encode(), 200
        elif self.path.startswith("/wikipedia/commons/thumb/"):
            body, status = _png((200, 40, 40) if "Rubber" in self.path else (40, 40, 200)), 200
        elif self.path.endswith("/thumb/"):
            if self.path.startswith("/v1/images/0d6b"):   # one picture is missing upstream
                body, status = b"not found", 404
            else:
                body, status = _png((200, 40, 40) if "4bc4" in self.path else (40, 40, 200)), 200
        else:
            body, status = b"no such page", 404
        self.send_response(status)
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        self.wfile.write(body)

    def log_message(self, *args):
        pass


@pytest.fixture(scope="module")
def replay():
    _Replay.answers = {"washer seal": "openverse_washer_seal.json", "washer busy": "openverse_throttled.json"}
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), _Replay)
    t = threading.Thread(target=server.serve_forever, daemon=True)
    t.start()
    yield f"http://127.0.0.1:{server.server_address[1]}"
    server.shutdown()
    server.server_close()


def test_the_answer_format_is_parsed():
    images = parse_openverse((FIXTURES / "openverse_washer_seal.json").read_bytes())
    assert [i.title for i in images] == ["Rubber washer seal", "Steel washers", "O-ring and washer kit"]
    assert images[0].image_url.endswith("/4bc43a04-ef46-4544-a0c1-63c63f56e276/thumb/")
    assert images[0].caption == "Rubber washer seal; washer; seal; rubber"
    with pytest.raises(WebError, match="without a list of results: Request was throttled"):
        parse_openverse((FIXTURES / "openverse_throttled.json").read_bytes())
    with pytest.raises(WebError, match="not JSON"):
        parse_openverse(b"<html>gateway timeout</html>")


def test_a_search_downloads_the_pictures_once(replay, tmp_path):
    src = OpenverseSource(tmp_path / "web", base_url=replay)
    q = ImageQuery("washer", "seal", "seal.n.08", ("seal",))
    _Replay.requests.clear()
    r = src.search(q, 10)
    assert [h.caption.split(";")[0] for h in r.hits] == ["Rubber washer seal", "Steel washers"]
    assert all(h.source == "openverse" and h.tier == "exact" and Path(h.path).is_file() for h in r.hits)
    assert "1 picture(s) could not be fetched" in r.note and "HTTP 404" in r.note
    assert any("page_size=10" in p for p in _Replay.requests)
    # asked again: the answer and the pictures come from disk (only the missing one is retried)
    _Replay.requests.clear()
    again = src.search(q, 10)
    assert [h.path for h in again.hits] == [h.path for h in r.hits]
    assert _Replay.requests == ["/v1/images/0d6b7a3e-2f41-4f7c-9e85-7c0a1b2c3d44/thumb/"]


def test_a_failing_web_loses_nothing(replay, tmp_path):
    throttled = OpenverseSource(tmp_path / "web", base_url=replay).search(ImageQuery.plain("washer busy"), 5)
    assert throttled.hits == [] and "HTTP 429" in throttled.note
    down = OpenverseSource(tmp_path / "web2", base_url="http://127.0.0.1:9").search(ImageQuery.plain("washer seal"), 5)
    assert down.hits == [] and down.note
    assert OpenverseSource(tmp_path / "w3", base_url="file:///etc").search("washer", 3).note.startswith("not a web address")


def test_web_is_off_by_default_and_joins_the_offline_sources(replay, tmp_path, monkeypatch):
    monkeypatch.delenv("HOMEKB_WEB_IMAGES", raising=False)
    assert not isinstance(default_source(tmp_path), MultiSource)
    assert web_source(None, tmp_path) is None and web_source("off", tmp_path) is None
    with pytest.raises(errors.InvalidArgument, match="unknown web image source 'google'"):
        web_source("google", tmp_path)
    monkeypatch.setenv("HOMEKB_WEB_IMAGES", "openverse")
    both = default_source(tmp_path)
    assert isinstance(both, MultiSource) and [s.name for s in both.sources] == ["captions", "openverse"]


def test_learning_uses_the_web_pictures(replay, tmp_path):
    """A red rubber washer: the web's red picture is the seal sense's evidence."""
    shown = tmp_path / "red_washer.png"
    Image.new("RGB", (64, 64), (205, 45, 40)).save(shown)
    web = OpenverseSource(tmp_path / "web", base_url=replay)
    learner = Learner(None, data_dir=tmp_path, source=web, backbone=ColourHistogram(), classifier=False)
    a = learner.analyse("washer", shown)
    seal = next(s for s in a.scores if s.sense.synset == "washer.n.02")
    assert seal.images == 2 and {h.source for h in seal.hits} == {"openverse"}
    assert json.loads(json.dumps(a.to_json()))["senses"][1]["images"] == 2


def test_the_commons_answer_format_is_parsed():
    images = parse_commons((FIXTURES / "commons_washer_seal.json").read_bytes())
    # the search's order (index), a page with no file skipped, HTML taken out of descriptions
    assert [i.title for i in images] == ["Rubber washer seal (red)", "Steel flat washers M8"]
    assert images[0].image_url.endswith("320px-Rubber_washer_seal_%28red%29.png")
    assert images[1].caption == ("Steel flat washers M8; Flat steel washers, size M8 & M10.; "
                                 "Washers (hardware); Steel fasteners")
    assert parse_commons((FIXTURES / "commons_nothing.json").read_bytes()) == []
    with pytest.raises(WebError, match="ratelimited: You've exceeded your rate limit"):
        parse_commons((FIXTURES / "commons_ratelimited.json").read_bytes())
    with pytest.raises(WebError, match="not JSON"):
        parse_commons(b"<html>503</html>")
    with pytest.raises(WebError, match="without a list of pages"):
        parse_commons(b'{"query": {"pages": 7}}')


def test_commons_is_a_second_web_source(replay, tmp_path, monkeypatch):
    src = CommonsSource(tmp_path / "web", base_url=replay)
    _Replay.requests.clear()
    r = src.search(ImageQuery("washer", "seal", "seal.n.08", ("seal",)), 10)
    assert [h.caption.split(";")[0] for h in r.hits] == ["Rubber washer seal (red)", "Steel flat washers M8"]
    assert all(h.source == "commons" and Path(h.path).is_file() for h in r.hits) and not r.note
    asked = [p for p in _Replay.requests if p.startswith("/w/api.php")]
    assert len(asked) == 1 and "gsrnamespace=6" in asked[0] and "iiurlwidth=320" in asked[0]
    busy = src.search(ImageQuery.plain("washer busy"), 5)
    assert busy.hits == [] and "ratelimited" in busy.note
    assert src.search(ImageQuery.plain("washer zzz"), 5).hits == []
    # chosen by name, at the address the environment gives, off by default
    monkeypatch.setenv("HOMEKB_COMMONS_URL", replay)
    chosen = web_source("commons", tmp_path / "w")
    assert isinstance(chosen, CommonsSource) and chosen.base_url == replay
    monkeypatch.setenv("HOMEKB_WEB_IMAGES", "commons")
    assert [s.name for s in default_source(tmp_path).sources] == ["captions", "commons"]
