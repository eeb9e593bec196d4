"""Differential test: our consistency check and types against HermiT's, on generated states.

Every state the KB can reach is a generated house plus writes that the KB accepted. Here
Hypothesis generates two write batches over the home ontology and a house generated from
a seed: class memberships, object and data values (right and wrong datatypes), and small
TBox additions (disjointness, subclass, equivalence, domain, range, functional, inverse).
For each batch:

* the KB must accept it exactly when HermiT finds the state plus the batch consistent and
  coherent (every named class satisfiable: we refuse a write that leaves a class that can
  have no instances, a stricter rule than consistency, on purpose); our check runs before
  the write is acknowledged, so a refused batch leaves the state as it was;
* after the last batch, every named individual must have the same named types in both.

HermiT gets the unique-names assumption our reasoner makes (``hermit_oracle``). Examples
per run: ``HOMEKB_DIFF_EXAMPLES`` (default 100, so 200 states; scripts/test_slow.sh runs 500,
1,000 states). A
counter-example Hypothesis finds is kept below as an ``@example`` regression. Shrinking a
counter-example costs minutes here, so it runs only with ``HOMEKB_DIFF_SHRINK=1``.
"""

from __future__ import annotations

import os
import random
from collections.abc import Iterator

import pytest
import rdflib
from hypothesis import HealthCheck, Phase, example, given, settings
from hypothesis import strategies as st
from rdflib.namespace import OWL, RDF, RDFS, XSD

from homekb.api import errors
from homekb.api.types import LiteralValue
from homekb.paths import ONTOLOGY_DIR

from hermit_oracle import JAVA, HermitOracle, individuals

if JAVA is None and os.environ.get("HOMEKB_REQUIRE_ORACLE"):
    raise RuntimeError("HermiT needs Java and there is no `java` on the PATH: run scripts/setup.sh")
pytestmark = pytest.mark.skipif(JAVA is None, reason="HermiT needs Java: no `java` on the PATH")

HOME = rdflib.Namespace("https://w3id.org/homekb/ontology#")
KR = rdflib.Namespace("http://knowrob.org/kb/knowrob.owl#")
HW = rdflib.Namespace("https://w3id.org/homekb/world#")
EXAMPLES = int(os.environ.get("HOMEKB_DIFF_EXAMPLES", "100"))
GRAPH = "differential"

OBJECT_PROPERTIES = [HOME.isOn, HOME.isInside, HOME.inRoom, HOME.locatedIn, HOME.connects,
                     KR.storedAtPlace, HOME.storagePlaceFor, HOME.hasDefaultLocation]
NEW = [HW.extra_1, HW.extra_2]
NEW_PROPERTY = HOME.diffRelated


def _ontology() -> rdflib.Graph:
    g = rdflib.Graph()
    for path in sorted(ONTOLOGY_DIR.glob("*.ttl")):
        g.parse(path, format="turtle")
    return g


ONTOLOGY = _ontology()


def _named_subclasses(top: rdflib.URIRef) -> list[rdflib.URIRef]:
    return sorted(c for c in ONTOLOGY.transitive_subjects(RDFS.subClassOf, top)
                  if isinstance(c, rdflib.URIRef) and c != top)


CLASSES = sorted(c for c in ONTOLOGY.subjects(RDF.type, OWL.Class) if isinstance(c, rdflib.URIRef))
ROOMS = _named_subclasses(HOME.Room)
FURNITURE = _named_subclasses(HOME.Furniture)
OBJECTS = sorted(set(_named_subclasses(KR.HumanScaleObject)) - set(FURNITURE))


def generated_house(seed: int) -> list[tuple]:
    """A small house of its own: rooms, furniture in them, objects on or in the furniture."""
    rnd = random.Random(seed)
    triples = []
    rooms = [HW[f"room_{i}"] for i in range(rnd.randint(2, 3))]
    for r in rooms:
        triples.append((r, RDF.type, rnd.choice(ROOMS)))
    furniture = [HW[f"furniture_{i}"] for i in range(4)]
    for f in furniture:
        triples += [(f, RDF.type, rnd.choice(FURNITURE)), (f, HOME.inRoom, rnd.choice(rooms))]
    for i in range(5):
        o = HW[f"object_{i}"]
        triples += [(o, RDF.type, rnd.choice(OBJECTS)),
                    (o, rnd.choice([HOME.isOn, HOME.isInside]), rnd.choice(furniture))]
    return triples


HOUSE = generated_house(int(os.environ.get("HOMEKB_DIFF_HOUSE_SEED", "7")))
HOUSE_INDIVIDUALS = sorted({t[0] for t in HOUSE})

# ---------------------------------------------------------------- the writes

individual = st.sampled_from(HOUSE_INDIVIDUALS + NEW)
a_class = st.sampled_from(CLASSES)
data_value = st.one_of(
    st.tuples(st.just(HOME.graspable), st.sampled_from([True, False, "yes"])),
    # no wrong-typed value for an xsd:double property: HermiT 1.3.8 accepts "far" or 3 there
    # (it finds a string value of an xsd:boolean property inconsistent, as OWL 2 says, but
    # not of an xsd:double one); we refuse both (tests/kb/test_kb_writes.py)
    st.tuples(st.sampled_from([HOME.poseX, HOME.width]), st.sampled_from([1.5, -2.0, 0.25])),
    st.tuples(st.just(HOME.colour), st.sampled_from(["red", "blue", 3])),
)
abox = st.one_of(
    st.tuples(individual, st.just(RDF.type), a_class),
    st.tuples(individual, st.sampled_from(OBJECT_PROPERTIES + [NEW_PROPERTY]), individual),
    st.builds(lambda i, pv: (i, pv[0], pv[1]), individual, data_value),
)
tbox = st.one_of(
    st.tuples(a_class, st.sampled_from([OWL.disjointWith, RDFS.subClassOf, OWL.equivalentClass]), a_class),
    st.tuples(st.sampled_from(OBJECT_PROPERTIES + [NEW_PROPERTY]), st.sampled_from([RDFS.domain, RDFS.range]),
              a_class),
    st.tuples(st.sampled_from(OBJECT_PROPERTIES + [NEW_PROPERTY]), st.just(RDF.type),
              st.just(OWL.FunctionalProperty)),
    st.tuples(st.just(NEW_PROPERTY), st.just(OWL.inverseOf), st.sampled_from(OBJECT_PROPERTIES)),
)
batch = st.lists(st.one_of(abox, abox, tbox), min_size=1, max_size=4)


def _rdf(t: tuple) -> tuple:
    s, p, o = t
    if isinstance(o, bool):
        o = rdflib.Literal(o)
    elif isinstance(o, float):
        o = rdflib.Literal(o, datatype=XSD.double)
    elif isinstance(o, int):
        o = rdflib.Literal(o, datatype=XSD.integer)
    elif isinstance(o, str) and not isinstance(o, rdflib.URIRef):
        o = rdflib.Literal(o)
    return s, p, o


def _fact(t: tuple) -> tuple:
    """A triple as the facade takes it: <IRI> names, Python or typed literal values."""
    s, p, o = _rdf(t)
    if isinstance(o, rdflib.Literal):
        value = LiteralValue(str(o), str(o.datatype or XSD.string))
    else:
        value = f"<{o}>"
    return f"<{s}>", f"<{p}>", value


def _state(extra: list[tuple]) -> rdflib.Graph:
    g = rdflib.Graph()
    for t in ONTOLOGY:
        g.add(t)
    g.add((NEW_PROPERTY, RDF.type, OWL.ObjectProperty))
    for t in HOUSE + extra:
        g.add(_rdf(t))
    return g


# ---------------------------------------------------------------- fixtures

@pytest.fixture(scope="module")
def oracle() -> Iterator[HermitOracle]:
    o = HermitOracle()
    yield o
    o.close()


@pytest.fixture(scope="module")
def kb(tmp_path_factory):
    from homekb.kb.knowledge import KnowledgeBase

    with KnowledgeBase(tmp_path_factory.mktemp("diff"), world=None) as kb:
        kb.assert_triples([_fact((NEW_PROPERTY, RDF.type, OWL.ObjectProperty))] + [_fact(t) for t in HOUSE],
                          graph="house")
        yield kb


def _our_types(kb, names) -> set[tuple[str, str]]:
    out = set()
    for i in names:
        out |= {(str(i), e.iri) for e in kb.get_all_classes_of_individual(f"<{i}>") if e.iri != str(OWL.Thing)}
    return out


def _show(ts) -> str:
    return "\n    ".join(f"{s.n3()} {p.n3()} {_rdf((s, p, o))[2].n3()}" for s, p, o in ts)


# ---------------------------------------------------------------- the test

def test_the_base_agrees(kb, oracle):
    verdict = oracle.ask(_state([]))
    assert verdict.consistent
    assert _our_types(kb, HOUSE_INDIVIDUALS) == {t for t in verdict.types if rdflib.URIRef(t[0]) in HOUSE_INDIVIDUALS}


PHASES = (tuple(Phase) if os.environ.get("HOMEKB_DIFF_SHRINK")
          else (Phase.explicit, Phase.reuse, Phase.generate))


@settings(max_examples=EXAMPLES, deadline=None, derandomize=True, database=None, phases=PHASES,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow,
                                 HealthCheck.data_too_large])
@given(first=batch, second=batch)
# counter-examples found so far, kept (each failed before its fix in prolog/):
# a transitive property made functional (outside OWL 2 DL; consistency.pl non_simple_property)
@example(first=[(HOME.locatedIn, RDF.type, OWL.FunctionalProperty)], second=[(HW.extra_1, RDF.type, HOME.Furniture)])
# two properties declared the inverse of a third are one (owl_reasoner.pl subproperty_of)
@example(first=[(HW.room_0, HOME.colour, "blue"), (HW.object_1, HOME.storagePlaceFor, HW.object_1)],
         second=[(NEW_PROPERTY, OWL.inverseOf, HOME.isOn), (HW.object_3, HOME.locatedIn, HW.room_1),
                 (HOME.hasDefaultLocation, RDF.type, OWL.FunctionalProperty),
                 (NEW_PROPERTY, OWL.inverseOf, HOME.storagePlaceFor)])
# ... which leaves 'Cupboard storagePlaceFor some FoodVessel' a value outside the range
# (owl_reasoner.pl class_unsatisfiable, impossible_value)
@example(first=[(NEW_PROPERTY, OWL.inverseOf, HOME.inRoom), (NEW_PROPERTY, OWL.inverseOf, HOME.storagePlaceFor)],
         second=[(HW.extra_1, RDF.type, HOME.Furniture)])
@example(first=[(HW.furniture_0, RDF.type, KR.Apple)], second=[(KR.Ball, RDFS.subClassOf, KR.Apple)])
# a domain on the inverse of storagePlaceFor: 'Cupboard storagePlaceFor some FoodVessel' then
# needs a FoodVessel that is a cabinet (owl_reasoner.pl impossible_value, through an inverse)
@example(first=[(KR.storedAtPlace, RDFS.domain, KR["Cabinet-PieceOfFurniture"]),
                (HW.furniture_2, HOME.inRoom, HW.room_1)], second=[(HW.extra_1, RDF.type, HOME.Furniture)])
# a class disjoint with itself (the oracle's OWL API cannot read it as it is: hermit_oracle.py)
@example(first=[(KR.Apple, OWL.disjointWith, KR.Apple)], second=[(HW.extra_1, RDF.type, KR.Apple)])
@example(first=[(HW.object_3, HOME.hasDefaultLocation, HW.room_0)],
         second=[(HW.object_3, HOME.hasDefaultLocation, HW.object_3)])
def test_same_consistency_and_types_as_hermit(kb, oracle, first, second):
    kb.drop_graph(GRAPH)
    accepted: list[tuple] = []
    for n, writes in enumerate((first, second), 1):
        oracle.send(_state(accepted + writes))
        try:
            kb.assert_triples([_fact(t) for t in writes], graph=GRAPH)
            ours = True
        except errors.Inconsistent as exc:
            ours, why = False, str(exc)
        theirs = oracle.receive()
        if ours != theirs.coherent:
            hermit_says = (f"outside OWL 2 DL ({theirs.not_dl})" if theirs.not_dl else
                           "inconsistent" if not theirs.consistent else
                           "consistent, with unsatisfiable classes " + ", ".join(sorted(theirs.unsatisfiable))
                           if theirs.unsatisfiable else "consistent and coherent")
            pytest.fail(f"batch {n}: we {'accept' if ours else 'refuse'} it, HermiT finds it "
                        f"{hermit_says}\n  accepted before:\n    "
                        f"{_show(accepted)}\n  batch:\n    {_show(writes)}"
                        + ("" if ours else f"\n  our reason: {why}"), pytrace=False)
        if ours:
            accepted += writes
            final = theirs
    if not accepted:
        return
    names = sorted(individuals(_state(accepted)) & set(HOUSE_INDIVIDUALS + NEW))
    mine = _our_types(kb, names)
    hermits = {t for t in final.types if rdflib.URIRef(t[0]) in names}
    if mine != hermits:
        pytest.fail(f"types differ after\n    {_show(accepted)}\n  only we infer: {sorted(mine - hermits)}\n"
                    f"  only HermiT infers: {sorted(hermits - mine)}", pytrace=False)
