"""The namespaces are spelled once on each side, and the two sides agree: homekb.api.vocab
for Python, kb_prefix/2 in prolog/kb_store.pl for SWI-Prolog (which registers them)."""

from __future__ import annotations

import json
import shutil
import subprocess

import pytest

from homekb.api.vocab import HOME_NS, HW_NS, KNOWROB_NS, PREFIXES
from homekb.paths import PROLOG_DIR

#: prefixes kb_prefix/2 registers that Python never spells: skos, for the REPL's
#: skos:altLabel (Python writes that one term as a full IRI)
PROLOG_ONLY = {"skos"}

# Fixed Prolog text: it reads no input, so nothing here becomes Prolog code.
_DUMP = r"""
use_module(library(http/json)), use_module(kb_store),
findall(P-I, kb_prefix(P, I), Own),
findall(P-I, rdf_db:rdf_current_prefix(P, I), Registered),
maplist([P-I, J]>>(J = _{prefix: P, iri: I}), Own, OwnJ),
maplist([P-I, J]>>(J = _{prefix: P, iri: I}), Registered, RegJ),
json_write_dict(current_output, _{own: OwnJ, registered: RegJ}, [width(0)]), nl
"""


@pytest.fixture(scope="module")
def prolog_prefixes() -> dict[str, dict[str, str]]:
    swipl = shutil.which("swipl")
    if swipl is None:
        pytest.fail("swipl is not installed (scripts/setup.sh installs it)")
    out = subprocess.run([swipl, "-q", "-g", _DUMP.strip(), "-t", "halt"], cwd=PROLOG_DIR,
                         capture_output=True, text=True, timeout=120, check=True)
    data = json.loads(out.stdout)
    return {k: {d["prefix"]: d["iri"] for d in data[k]} for k in ("own", "registered")}


def test_every_prefix_python_spells_is_the_one_prolog_registers(prolog_prefixes):
    registered = prolog_prefixes["registered"]
    assert {p: registered.get(p) for p in PREFIXES} == dict(PREFIXES)


def test_every_prefix_kb_store_declares_is_spelled_the_same_in_vocab(prolog_prefixes):
    own = prolog_prefixes["own"]
    assert {p: PREFIXES[p] for p in own if p in PREFIXES} == {p: i for p, i in own.items() if p in PREFIXES}
    assert set(own) - set(PREFIXES) <= PROLOG_ONLY
    assert (own["home"], own["hw"], own["knowrob"]) == (HOME_NS, HW_NS, KNOWROB_NS)
