"""A web image search behind ImageSource: Openverse (openly licensed images, no key).

The thesis queried Google Images; a robot with internet can ask Openverse
(``GET /v1/images/?q=washer+seal&page_size=N``, anonymous requests allowed), which
returns JSON: ``results`` with each image's ``id``, ``title``, ``url``, ``thumbnail``
and ``tags`` (``name``). The learner needs files, so each hit's thumbnail is downloaded
into the data directory (size-checked; ``images.py`` checks it is an image when it is
read) and both the JSON answer and the pictures are kept there: a query asked again,
or a learning repeated, is answered from disk with no network at all.

Off by default: offline stays the default (``learner.default_source``); it is switched
on with ``homekb learn --web openverse`` or ``HOMEKB_WEB_IMAGES=openverse``. A network
failure is no failure of the learning: the query finds nothing from the web, says why in
``SearchResult.note``, and the offline sources answer. The tests replay responses from
fixture files through a local HTTP server on 127.0.0.1 (tests/learning/fixtures/).
"""

from __future__ import annotations

import hashlib
import json
import os
import urllib.error
import urllib.parse
import urllib.request
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path

from homekb.api import errors
from homekb.learning.sources import ImageHit, ImageQuery, SearchResult, as_query

__all__ = ["OpenverseSource", "OPENVERSE_URL", "WEB_SOURCES", "WEB_ENV", "WebError",
           "parse_openverse", "WebImage", "web_source"]

OPENVERSE_URL = "https://api.openverse.org"
WEB_ENV = "HOMEKB_WEB_IMAGES"
WEB_SOURCES = ("openverse",)
MAX_JSON_BYTES = 2 * 1024 * 1024
MAX_IMAGE_BYTES = 5 * 1024 * 1024
MAX_PAGE = 50          # Openverse's page_size limit for anonymous requests
USER_AGENT = "homekb-learning/1 (home robot concept learning)"

Fetch = Callable[[str, int], bytes]


class WebError(errors.KBError):
    """The web source answered with something unusable (bad JSON, too large, an error)."""

    code = "unavailable"


@dataclass(frozen=True)
class WebImage:
    """One result of a web search: where its picture is, and the words that came with it."""

    id: str
    image_url: str
    title: str
    tags: tuple[str, ...]

    @property
    def caption(self) -> str:
        return "; ".join([self.title] + list(self.tags))


def _fetch(url: str, limit: int, timeout: float = 10.0) -> bytes:
    """GET ``url`` (http or https only), at most ``limit`` bytes."""
    if urllib.parse.urlsplit(url).scheme not in ("http", "https"):
        raise WebError(f"not a web address: {url[:200]}")
    req = urllib.request.Request(url, headers={"User-Agent": USER_AGENT, "Accept": "*/*"})
    try:
        with urllib.request.urlopen(req, timeout=timeout) as resp:   # noqa: S310 - scheme checked
            data = resp.read(limit + 1)
    except urllib.error.HTTPError as exc:
        raise WebError(f"{url[:200]}: HTTP {exc.code}") from None
    except (urllib.error.URLError, OSError) as exc:
        raise WebError(f"{url[:200]}: {getattr(exc, 'reason', exc)}") from None
    if len(data) > limit:
        raise WebError(f"{url[:200]}: more than {limit} bytes")
    return data


def parse_openverse(data: bytes) -> list[WebImage]:
    """The images of an Openverse ``/v1/images/`` answer. Raises WebError, saying what is
    wrong, for anything else (an error page, JSON of another shape)."""
    try:
        doc = json.loads(data.decode("utf-8"))
    except (UnicodeDecodeError, ValueError) as exc:
        raise WebError(f"Openverse answered with something that is not JSON ({exc})") from None
    if not isinstance(doc, dict) or not isinstance(doc.get("results"), list):
        detail = doc.get("detail") if isinstance(doc, dict) else None
        raise WebError("Openverse answered without a list of results"
                       + (f": {str(detail)[:200]}" if detail else ""))
    out = []
    for r in doc["results"]:
        if not isinstance(r, dict):
            continue
        url = r.get("thumbnail") or r.get("url")
        if not isinstance(url, str) or not url:
            continue
        tags = tuple(str(t["name"]) for t in r.get("tags") or () if isinstance(t, dict) and t.get("name"))
        out.append(WebImage(str(r.get("id") or url), url, str(r.get("title") or ""), tags))
    return out


class OpenverseSource:
    """Openverse image search as an ImageSource, answers and pictures kept in ``cache_dir``.

    ``base_url``: the API (tests point it at a local server); ``fetch(url, limit)``: how
    bytes are got (default: urllib with a timeout).
    """

    def __init__(self, cache_dir: str | Path, base_url: str = OPENVERSE_URL,
                 fetch: Fetch | None = None, name: str = "openverse") -> None:
        self.cache = Path(cache_dir)
        self.base_url = base_url.rstrip("/")
        self.fetch = fetch or _fetch
        self.name = name

    def _url(self, text: str, n: int) -> str:
        q = urllib.parse.urlencode({"q": text, "page_size": min(max(n, 1), MAX_PAGE)})
        return f"{self.base_url}/v1/images/?{q}"

    def _cached(self, url: str, limit: int, suffix: str) -> Path:
        key = hashlib.sha256(url.encode()).hexdigest()
        path = self.cache / key[:2] / f"{key}{suffix}"
        if not path.exists():
            data = self.fetch(url, limit)
            path.parent.mkdir(parents=True, exist_ok=True)
            tmp = path.with_name(f".{key}.{os.getpid()}.tmp")
            tmp.write_bytes(data)
            os.replace(tmp, path)
        return path

    def search(self, query: ImageQuery | str, n: int, *, exclude: Iterable[str] = ()) -> SearchResult:
        """Up to ``n`` images for the query's words ("washer seal"); tier "exact": the
        search engine matched them. A failure leaves the result empty, with a note."""
        q = as_query(query)
        exclude = set(exclude)
        result = SearchResult(q)
        text = q.text.strip()
        if not text:
            return result
        try:
            answer = self._cached(self._url(text, n), MAX_JSON_BYTES, ".json")
            images = parse_openverse(answer.read_bytes())
        except WebError as exc:
            result.note = str(exc)
            return result
        failed = []
        for im in images:
            if len(result.hits) >= n:
                break
            try:
                path = str(self._cached(im.image_url, MAX_IMAGE_BYTES, ".img"))
            except WebError as exc:
                failed.append(str(exc))
                continue
            if path in exclude:
                continue
            result.hits.append(ImageHit(path, im.caption, self.name, "exact"))
            result.tiers["exact"] = result.tiers.get("exact", 0) + 1
        if failed:
            result.note = f"{len(failed)} picture(s) could not be fetched: {failed[0]}"
        return result


def web_source(name: str | None, cache_dir: str | Path) -> OpenverseSource | None:
    """The web source called ``name`` (None or "" or "off": none)."""
    if not name or name == "off":
        return None
    if name == "openverse":
        return OpenverseSource(cache_dir)
    raise errors.InvalidArgument(f"unknown web image source {name!r}; one of {', '.join(WEB_SOURCES)} or off")
