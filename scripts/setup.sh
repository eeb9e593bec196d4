#!/usr/bin/env bash
# homekb setup: installs everything homekb needs, from Debian packages and PyPI only.
#
#   * Debian: SWI-Prolog (swi-prolog-nox) and WordNet 3.0 (wordnet-base, wordnet-sense-index);
#     for concept learning, openclipart-svg and tuxpaint-stamps-default (captioned images)
#     and librsvg2-bin (rsvg-convert draws the SVG clip-art); for voice, espeak-ng (speaks)
#     and libportaudio2 (a sound device, for --microphone and --speak)
#   * .venv/ with homekb installed editable, with its test extras
#   * .venv/nltk_data/corpora/wordnet/: WordNet 3.0 copied where NLTK reads it
#
# Idempotent: each step is skipped when already done, so a second run takes a second or two.
# Works unattended (CI=true, no stdin). Nothing is downloaded at run time later.
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT="$(pwd)"
VENV="$ROOT/.venv"

say() { printf 'homekb setup: %s\n' "$*"; }
die() { printf 'homekb setup: ERROR: %s\n' "$*" >&2; exit 1; }

# ---------------------------------------------------------------- apt packages
APT_PACKAGES=(swi-prolog-nox wordnet-base wordnet-sense-index)
# Concept learning's offline image corpora (captioned clip-art and stamps) and the SVG
# rasteriser (rsvg-convert) that draws the clip-art for the image network.
APT_PACKAGES+=(openclipart-svg tuxpaint-stamps-default librsvg2-bin)
# Voice (homekb.voice): espeak-ng says the robot's sentences; PortAudio plays and records
# where a sound device exists (files and streams need none).
APT_PACKAGES+=(espeak-ng libportaudio2)
# The tests' OWL oracle, HermiT (through owlready2), runs in Java: a JRE where none is.
command -v java >/dev/null 2>&1 || APT_PACKAGES+=(default-jre-headless)

missing=()
for pkg in "${APT_PACKAGES[@]}"; do
    status="$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)"
    [[ "$status" == "install ok installed" ]] || missing+=("$pkg")
done

if ((${#missing[@]})); then
    say "installing apt packages ${missing[*]} ..."
    SUDO=()
    if [[ "$(id -u)" != 0 ]]; then
        command -v sudo >/dev/null 2>&1 || die "not root and no sudo: install ${missing[*]} by hand"
        SUDO=(sudo)
    fi
    export DEBIAN_FRONTEND=noninteractive
    "${SUDO[@]}" apt-get update -qq </dev/null
    "${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive \
        apt-get install -y -qq -o Dpkg::Use-Pty=0 --no-install-recommends "${missing[@]}" </dev/null
    say "installing apt packages ${missing[*]} ... ok"
else
    say "apt packages ${APT_PACKAGES[*]} ... ok (already installed)"
fi
command -v swipl >/dev/null 2>&1 || die "swipl not on PATH after installing swi-prolog-nox"

# ---------------------------------------------------------------- python venv
PYTHON=""
for cand in python3.11 python3; do
    if command -v "$cand" >/dev/null 2>&1 &&
        "$cand" -c 'import sys; sys.exit(0 if sys.version_info >= (3, 11) else 1)' 2>/dev/null; then
        PYTHON="$(command -v "$cand")"
        break
    fi
done
[[ -n "$PYTHON" ]] || die "Python >= 3.11 not found (tried python3.11, python3)"

venv_ok() {
    [[ -x "$VENV/bin/python" ]] &&
        "$VENV/bin/python" -c 'import sys, pip; sys.exit(0 if sys.version_info >= (3, 11) and sys.prefix != sys.base_prefix else 1)' \
            >/dev/null 2>&1
}

if ! venv_ok; then
    if [[ -e "$VENV" ]]; then
        say "creating .venv (the existing one is broken: recreating) ..."
        rm -rf "$VENV"
    else
        say "creating .venv with $PYTHON ..."
    fi
    "$PYTHON" -m venv "$VENV"
    venv_ok || die "could not create a working virtual environment in $VENV"
    say "creating .venv ... ok"
fi

# ---------------------------------------------------------------- pip install
# Re-run pip only when pyproject.toml (or the checkout's location, or the Python) changed:
# the stamp holds their hash. An existing .venv so gets new dependencies, console scripts
# and entry points (the `homekb.cli` subcommands) as soon as pyproject.toml names them.
STAMP="$VENV/.homekb-installed"
want="$(
    {
        cat pyproject.toml
        printf '%s\n' "$ROOT"
        "$VENV/bin/python" -c 'import sys; print(sys.version)'
    } | sha256sum | cut -d' ' -f1
)"
have="$(cat "$STAMP" 2>/dev/null || true)"

if [[ "$want" != "$have" || ! -x "$VENV/bin/homekb" ]]; then
    say "installing python packages (pip install -e '.[test]') ..."
    rm -f "$STAMP"
    # pip's noise about this machine's local index ("WARNING: Location 'file:///opt/pypi-more/...'
    # is ignored") is dropped; everything else, errors included, is shown, and pip's status kept.
    "$VENV/bin/python" -m pip install --disable-pip-version-check --progress-bar off -q \
        -e '.[test]' </dev/null 2>&1 |
        { grep -v "^WARNING: Location 'file:///opt/pypi" || true; }
    printf '%s\n' "$want" >"$STAMP"
    say "installing python packages ... ok"
else
    say "python packages ... ok (pyproject.toml unchanged)"
fi

# ---------------------------------------------------------------- WordNet for NLTK
# NLTK reads <NLTK_DATA>/corpora/wordnet/ and refuses symlinks and files or folders that
# another account owns or can write, so the Debian files are copied (mode 0644, our owner).
# Debian lacks `lexnames` (WordNet's lexicographer file names), which NLTK needs: it is
# written here from the standard WordNet 3.0 list (man 5 lexnames).
WN_SRC=/usr/share/wordnet
NLTK_DATA="$VENV/nltk_data"
WN_DST="$NLTK_DATA/corpora/wordnet"
WN_DONE="$WN_DST/.homekb-complete"
WN_FILES=(
    cntlist.rev index.sense
    index.adj index.adv index.noun index.verb
    data.adj data.adv data.noun data.verb
    adj.exc adv.exc noun.exc verb.exc
)

write_lexnames() {
    local i=0 name cat
    for name in \
        adj.all adj.pert adv.all noun.Tops noun.act noun.animal noun.artifact \
        noun.attribute noun.body noun.cognition noun.communication noun.event \
        noun.feeling noun.food noun.group noun.location noun.motive noun.object \
        noun.person noun.phenomenon noun.plant noun.possession noun.process \
        noun.quantity noun.relation noun.shape noun.state noun.substance noun.time \
        verb.body verb.change verb.cognition verb.communication verb.competition \
        verb.consumption verb.contact verb.creation verb.emotion verb.motion \
        verb.perception verb.possession verb.social verb.stative verb.weather adj.ppl; do
        case "$name" in
            noun.*) cat=1 ;;
            verb.*) cat=2 ;;
            adj.*) cat=3 ;;
            adv.*) cat=4 ;;
        esac
        printf '%02d\t%s\t%d\n' "$i" "$name" "$cat"
        i=$((i + 1))
    done
}

if [[ ! -f "$WN_DONE" ]]; then
    say "installing WordNet 3.0 for NLTK into .venv/nltk_data ..."
    for f in "${WN_FILES[@]}"; do
        [[ -f "$WN_SRC/$f" ]] || die "$WN_SRC/$f missing (from wordnet-base / wordnet-sense-index)"
    done
    rm -rf "$NLTK_DATA"
    install -d -m 0755 "$NLTK_DATA" "$NLTK_DATA/corpora" "$WN_DST"
    for f in "${WN_FILES[@]}"; do
        install -m 0644 "$WN_SRC/$f" "$WN_DST/$f"
    done
    write_lexnames >"$WN_DST/lexnames"
    chmod 0644 "$WN_DST/lexnames"
    [[ "$(wc -l <"$WN_DST/lexnames")" == 45 ]] || die "lexnames should have 45 lines"
    NLTK_DATA="$NLTK_DATA" "$VENV/bin/python" - <<'EOF' || die "NLTK cannot read WordNet from $WN_DST"
import os, warnings
import nltk
from nltk.corpus.reader.wordnet import WordNetCorpusReader
nltk.data.path.insert(0, os.environ["NLTK_DATA"])
with warnings.catch_warnings():
    warnings.simplefilter("ignore")  # "multilingual functions are not available"
    wn = WordNetCorpusReader(nltk.data.find("corpora/wordnet"), None)
assert wn.get_version() == "3.0", wn.get_version()
assert wn.synsets("dog"), "no synsets for 'dog'"
assert wn.synset("dog.n.01").lexname() == "noun.animal"
EOF
    : >"$WN_DONE"
    chmod 0644 "$WN_DONE"
    say "installing WordNet 3.0 for NLTK ... ok"
else
    say "WordNet for NLTK ... ok (already installed)"
fi

say "done"
