"""Web image searches behind ImageSource: Openverse and Wikimedia Commons (no key).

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

Wikimedia Commons (``--web commons``) is the second: its MediaWiki API searches the File
namespace (``action=query&generator=search&gsrnamespace=6``) and gives each file's
thumbnail address and description (``prop=imageinfo``, ``iiurlwidth``,
``iiprop=url|extmetadata``). ``$HOMEKB_OPENVERSE_URL`` / ``$HOMEKB_COMMONS_URL`` point a
source at another address (a mirror; the tests' local server).
"""

from __future__ import annotations

import hashlib
import html
import json
import os
import re
import urllib.error
import urllib.parse
import urllib.request
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path

from homekb.api import errors
from homekb.learning.sources import ImageHit, ImageQuery, SearchResult, as_query

__all__ = ["OpenverseSource", "CommonsSource", "OPENVERSE_URL", "COMMONS_URL", "WEB_SOURCES", "WEB_ENV",
           "WebError", "parse_openverse", "parse_commons", "WebImage", "web_source"]

OPENVERSE_URL = "https://api.openverse.org"
COMMONS_URL = "https://commons.wikimedia.org"
WEB_ENV = "HOMEKB_WEB_IMAGES"
WEB_SOURCES = ("openverse", "commons")
THUMB_WIDTH = 320      # Commons draws thumbnails this wide (the learner's SVG size too)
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


_TAGS = re.compile(r"<[^>]*>")


def _plain(value: object) -> str:
    """An extmetadata value as plain text (Commons gives HTML)."""
    return " ".join(html.unescape(_TAGS.sub(" ", str(value or ""))).split())


def parse_commons(data: bytes) -> list[WebImage]:
    """The files of a Commons API answer (``generator=search``, ``prop=imageinfo``), in
    the search's order. Raises WebError, saying what is wrong, for an error answer or JSON
    of another shape; an answer with no ``query`` (nothing found) is no images."""
    try:
        doc = json.loads(data.decode("utf-8"))
    except (UnicodeDecodeError, ValueError) as exc:
        raise WebError(f"Wikimedia Commons answered with something that is not JSON ({exc})") from None
    if not isinstance(doc, dict):
        raise WebError("Wikimedia Commons answered without a query result")
    if "error" in doc:
        err = doc["error"] if isinstance(doc["error"], dict) else {}
        raise WebError(f"Wikimedia Commons: {str(err.get('code', 'error'))[:50]}: {str(err.get('info', ''))[:200]}")
    query = doc.get("query")
    if query is None:
        return []        # MediaWiki leaves "query" out when the search finds nothing
    pages = query.get("pages") if isinstance(query, dict) else None
    if isinstance(pages, dict):
        pages = list(pages.values())
    if not isinstance(pages, list):
        raise WebError("Wikimedia Commons answered without a list of pages")
    out = []
    for page in sorted((p for p in pages if isinstance(p, dict)), key=lambda p: p.get("index", 0)):
        infos = page.get("imageinfo")
        info = infos[0] if isinstance(infos, list) and infos and isinstance(infos[0], dict) else None
        if info is None:
            continue
        url = info.get("thumburl") or info.get("url")
        if not isinstance(url, str) or not url:
            continue
        meta = info.get("extmetadata") if isinstance(info.get("extmetadata"), dict) else {}

        def field_(name: str) -> str:
            v = meta.get(name)
            return _plain(v.get("value")) if isinstance(v, dict) else ""

        title = str(page.get("title") or "")
        title = title.split(":", 1)[1] if title.startswith("File:") else title
        title = title.rsplit(".", 1)[0].replace("_", " ")
        words = [field_("ObjectName"), field_("ImageDescription")[:200]]
        tags = tuple(t for t in [w for w in words if w and w != title] + field_("Categories").split("|") if t)
        out.append(WebImage(str(page.get("pageid") or url), url, title, tags))
    return out


class _WebSearch:
    """A web image search as an ImageSource, answers and pictures kept in ``cache_dir``.

    ``base_url``: the API (tests point it at a local server); ``fetch(url, limit)``: how
    bytes are got (default: urllib with a timeout). Subclasses say how a query becomes an
    address (``_url``) and how the answer is read (``parse``).
    """

    default_url = ""
    default_name = ""

    def __init__(self, cache_dir: str | Path, base_url: str | None = None,
                 fetch: Fetch | None = None, name: str | None = None) -> None:
        self.cache = Path(cache_dir)
        self.base_url = (base_url or self.default_url).rstrip("/")
        self.fetch = fetch or _fetch
        self.name = name or self.default_name

    def _url(self, text: str, n: int) -> str:
        raise NotImplementedError

    def parse(self, data: bytes) -> list[WebImage]:
        raise NotImplementedError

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
            images = self.parse(answer.read_bytes())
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


class OpenverseSource(_WebSearch):
    """Openverse (``GET /v1/images/?q=...&page_size=N``), openly licensed images."""

    default_url = OPENVERSE_URL
    default_name = "openverse"

    def _url(self, text: str, n: int) -> str:
        q = urllib.parse.urlencode({"q": text, "page_size": min(max(n, 1), MAX_PAGE)})
        return f"{self.base_url}/v1/images/?{q}"

    def parse(self, data: bytes) -> list[WebImage]:
        return parse_openverse(data)


class CommonsSource(_WebSearch):
    """Wikimedia Commons through its MediaWiki API: files found by a full-text search of
    their pages (title, description, categories), with a thumbnail ``THUMB_WIDTH`` wide."""

    default_url = COMMONS_URL
    default_name = "commons"

    def _url(self, text: str, n: int) -> str:
        q = urllib.parse.urlencode({
            "action": "query", "format": "json", "formatversion": "2", "generator": "search",
            "gsrsearch": f"filetype:bitmap {text}", "gsrnamespace": "6", "gsrlimit": min(max(n, 1), MAX_PAGE),
            "prop": "imageinfo", "iiprop": "url|extmetadata", "iiurlwidth": THUMB_WIDTH,
            "iiextmetadatafilter": "ObjectName|ImageDescription|Categories"})
        return f"{self.base_url}/w/api.php?{q}"

    def parse(self, data: bytes) -> list[WebImage]:
        return parse_commons(data)


_SOURCES: dict[str, tuple[type[_WebSearch], str]] = {
    "openverse": (OpenverseSource, "HOMEKB_OPENVERSE_URL"),
    "commons": (CommonsSource, "HOMEKB_COMMONS_URL"),
}


def web_source(name: str | None, cache_dir: str | Path) -> _WebSearch | None:
    """The web source called ``name`` (None or "" or "off": none), at its address or the
    one ``$HOMEKB_OPENVERSE_URL`` / ``$HOMEKB_COMMONS_URL`` gives; answers kept in
    ``cache_dir/<name>``."""
    if not name or name == "off":
        return None
    if name not in _SOURCES:
        raise errors.InvalidArgument(f"unknown web image source {name!r}; one of {', '.join(WEB_SOURCES)} or off")
    cls, env = _SOURCES[name]
    return cls(Path(cache_dir) / name, base_url=os.environ.get(env) or None)
