"""Where the project's data files live.

homekb is installed editable from its checkout, so the Prolog rules, grammars and
knowledge files are found relative to this file. ``HOMEKB_HOME`` overrides the
checkout root (for an installation that keeps those folders elsewhere).
"""

from __future__ import annotations

import os
from pathlib import Path

ROOT = Path(os.environ.get("HOMEKB_HOME", Path(__file__).resolve().parents[2]))
PROLOG_DIR = ROOT / "prolog"
GRAMMAR_DIR = ROOT / "grammar"
KB_DIR = ROOT / "kb"
ONTOLOGY_DIR = KB_DIR / "ontology"
WORLDS_DIR = KB_DIR / "worlds"
DEFAULT_WORLD = WORLDS_DIR / "thesis_house.yaml"
NLTK_DATA_DIR = ROOT / ".venv" / "nltk_data"

# Captioned pictures from Debian packages (openclipart-svg, tuxpaint-stamps-default)
OPENCLIPART_DIR = Path("/usr/share/openclipart/svg")
TUXPAINT_DIR = Path("/usr/share/tuxpaint/stamps")


def default_data_dir() -> Path:
    """The KB's data directory when none is given: ``$HOMEKB_DATA`` or ``~/.local/share/homekb``."""
    env = os.environ.get("HOMEKB_DATA")
    if env:
        return Path(env)
    base = os.environ.get("XDG_DATA_HOME") or str(Path.home() / ".local" / "share")
    return Path(base) / "homekb"
