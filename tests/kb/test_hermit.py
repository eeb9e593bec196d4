"""Our OWL inferences against HermiT's, on the home ontology plus the thesis house.

KnowRob's users report inferences it misses that Protégé (HermiT) makes,
so we compare ours with HermiT on the whole home knowledge:

* class memberships: every named individual × every named class, both ways through
  the facade (``get_all_classes_of_individual`` per individual, and the DL query
  ``ask(<class>)`` per class);
* subclass pairs: every named class × every named class (``get_super_classes_of_class_expression``
  plus the equivalent classes, against owlready2's ``ancestors()`` after HermiT).

The sets must be equal. Our reasoner departs from OWL on purpose in two documented
ways (prolog/owl_reasoner.pl): unique names, and ``max`` / ``exactly`` counting the
stated values (closed world). Those only change answers when the knowledge uses
max / exactly cardinalities, functional or inverse-functional object properties,
owl:sameAs or owl:differentFrom; a failure message says which of them the data uses,
so a difference can be told from a bug. Today it uses none, so any difference is a bug.

HermiT runs in Java through owlready2 (which ships it); without ``java`` on the PATH
the tests skip. owl:Thing is left out of both sides (HermiT does not list it).
"""

from __future__ import annotations

import os
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path

import pytest
import rdflib
from rdflib.namespace import OWL, RDF

from homekb.paths import DEFAULT_WORLD, ONTOLOGY_DIR

JAVA = shutil.which("java")
# scripts/test.sh (CI) sets HOMEKB_REQUIRE_ORACLE: there a missing oracle fails, never skips
if JAVA is None and os.environ.get("HOMEKB_REQUIRE_ORACLE"):
    raise RuntimeError("HermiT needs Java and there is no `java` on the PATH: run scripts/setup.sh "
                       "(it installs default-jre-headless)")
pytestmark = pytest.mark.skipif(JAVA is None, reason="HermiT needs Java: no `java` on the PATH")


def _owlready2():
    """owlready2, which carries HermiT: required under HOMEKB_REQUIRE_ORACLE, else skipped without."""
    if os.environ.get("HOMEKB_REQUIRE_ORACLE"):
        import owlready2  # noqa: PLC0415 - the oracle must be there (CI)

        return owlready2
    return pytest.importorskip("owlready2")

THING = str(OWL.Thing)
NOTHING = str(OWL.Nothing)
SHORT = {
    "https://w3id.org/homekb/ontology#": "home:",
    "https://w3id.org/homekb/world#": "hw:",
    "http://knowrob.org/kb/knowrob.owl#": "knowrob:",
    "http://www.w3.org/2002/07/owl#": "owl:",
}

Pair = tuple[str, str]


def short(iri: str) -> str:
    for ns, prefix in SHORT.items():
        if iri.startswith(ns):
            return prefix + iri[len(ns):]
    return f"<{iri}>"


#: The thesis house, and two houses whose world files declare classes, categories (with
#: built-in members) and default locations of their own (format v2).
WORLDS = [DEFAULT_WORLD, DEFAULT_WORLD.parent / "family_house.yaml", DEFAULT_WORLD.parent / "small_flat.yaml"]


def home_graph(world: Path = DEFAULT_WORLD) -> rdflib.Graph:
    """The home ontology and a house, as the KB loads them (by default the thesis house)."""
    from homekb.world import default_class_resolver, load_world, world_turtle

    g = rdflib.Graph()
    for path in sorted(ONTOLOGY_DIR.glob("*.ttl")):
        g.parse(path, format="turtle")
    g.parse(data=world_turtle(load_world(world, default_class_resolver())), format="turtle")
    return g


def departure_constructs(g: rdflib.Graph) -> list[str]:
    """The constructs in ``g`` under which our documented semantics (unique names,
    closed-world max) may answer differently from HermiT."""
    found = []
    for p in (OWL.maxCardinality, OWL.maxQualifiedCardinality, OWL.cardinality,
              OWL.qualifiedCardinality, OWL.sameAs, OWL.differentFrom):
        if (None, p, None) in g:
            found.append(short(str(p)))
    for p in g.subjects(RDF.type, OWL.FunctionalProperty):
        if (p, RDF.type, OWL.ObjectProperty) in g:
            found.append(f"functional object property {short(str(p))}")
    for p in g.subjects(RDF.type, OWL.InverseFunctionalProperty):
        found.append(f"inverse-functional property {short(str(p))}")
    if (None, RDF.type, OWL.AllDifferent) in g:
        found.append("owl:AllDifferent")
    return found


@dataclass
class Inferences:
    individuals: set[str]
    classes: set[str]
    memberships: set[Pair]          # (individual, class)
    subclass_pairs: set[Pair]       # (class, strict or equivalent superclass)
    memberships_by_class: set[Pair] | None = None


@pytest.fixture(scope="module", params=WORLDS, ids=lambda p: p.stem)
def world_file(request: pytest.FixtureRequest) -> Path:
    return request.param


@pytest.fixture(scope="module")
def graph(world_file: Path) -> rdflib.Graph:
    return home_graph(world_file)


@pytest.fixture(scope="module")
def hermit(graph: rdflib.Graph) -> Inferences:
    owlready2 = _owlready2()
    with tempfile.TemporaryDirectory(prefix="homekb-hermit-") as tmp:
        path = Path(tmp) / "house.nt"
        graph.serialize(path, format="nt", encoding="utf-8")
        owlready2.JAVA_EXE = JAVA
        world = owlready2.World()
        world.get_ontology(path.as_uri()).load()
        try:
            owlready2.sync_reasoner_hermit(world, infer_property_values=False, debug=0)
        except owlready2.OwlReadyInconsistentOntologyError:
            pytest.fail("HermiT finds the home ontology plus the house inconsistent")
        individuals = list(world.individuals())
        classes = [c for c in world.classes() if c.iri not in (THING, NOTHING)]
        memberships = {(i.iri, c.iri) for i in individuals for c in i.INDIRECT_is_a
                       if isinstance(c, owlready2.ThingClass) and c.iri != THING}
        pairs = {(c.iri, a.iri) for c in classes for a in c.ancestors()
                 if a is not c and isinstance(a, owlready2.ThingClass) and a.iri != THING}
        unsat = {c.iri for c in world.inconsistent_classes()}
        world.close()
    assert not unsat, f"HermiT finds unsatisfiable classes: {sorted(map(short, unsat))}"
    return Inferences({i.iri for i in individuals}, {c.iri for c in classes}, memberships, pairs)


@pytest.fixture(scope="module")
def ours(hermit: Inferences, world_file: Path, tmp_path_factory: pytest.TempPathFactory) -> Inferences:
    """Everything we infer about the same names, gathered in one open/close of the KB."""
    from homekb.kb.knowledge import KnowledgeBase

    memberships: set[Pair] = set()
    by_class: set[Pair] = set()
    pairs: set[Pair] = set()
    with KnowledgeBase(tmp_path_factory.mktemp("kb"), world=world_file) as kb:
        individuals = {e.iri for e in kb.get_individuals_of_class("owl:Thing")}
        classes = {e.iri for e in kb.get_sub_classes_of_class_expression("owl:Thing")} - {THING, NOTHING}
        for i in sorted(hermit.individuals):
            memberships |= {(i, e.iri) for e in kb.get_all_classes_of_individual(f"<{i}>")
                            if e.iri != THING}
        for c in sorted(hermit.classes):
            by_class |= {(e.iri, c) for e in kb.ask(f"<{c}>", kind="instances").results}
            pairs |= {(c, e.iri) for e in kb.get_super_classes_of_class_expression(f"<{c}>")
                      if e.iri != THING}
            pairs |= {(c, e.iri) for e in kb.ask(f"<{c}>", kind="equivalent").results if e.iri != c}
    return Inferences(individuals, classes, memberships, pairs, by_class)


def diff_report(what: str, left: str, ours: set[Pair], theirs: set[Pair], g: rdflib.Graph) -> str:
    missing = sorted(theirs - ours)
    extra = sorted(ours - theirs)
    lines = [f"{what}: {len(ours)} ours, {len(theirs)} HermiT's; "
             f"{len(missing)} only HermiT infers, {len(extra)} only we infer"]
    for title, rows in (("only HermiT infers", missing), ("only we infer", extra)):
        if rows:
            lines.append(f"  {title} ({left}  ->  class):")
            lines += [f"    {short(a)}  ->  {short(b)}" for a, b in rows]
    deps = departure_constructs(g)
    lines.append("  constructs where our documented semantics (unique names, closed-world max) may "
                 f"differ: {', '.join(deps) if deps else 'none used, so every difference is a bug'}")
    return "\n".join(lines)


def test_hermit_sees_a_nontrivial_house(hermit: Inferences, world_file: Path) -> None:
    # Inferred, not stated: an apple is a graspable object (defined class) and a spatial
    # thing; a cupboard is a Location (defined as Furniture or Room).
    apple = "https://w3id.org/homekb/world#apple"
    assert (apple, "https://w3id.org/homekb/ontology#GraspableObject") in hermit.memberships
    assert (apple, "http://knowrob.org/kb/knowrob.owl#SpatialThing") in hermit.memberships
    assert ("http://knowrob.org/kb/knowrob.owl#Cupboard",
            "https://w3id.org/homekb/ontology#Location") in hermit.subclass_pairs
    big = 50 if world_file == DEFAULT_WORLD else 35  # the small flat has 41 individuals
    assert len(hermit.individuals) > big and len(hermit.classes) > 100


def test_same_individuals_and_classes(hermit: Inferences, ours: Inferences) -> None:
    problems = []
    for what, mine, theirs in (("individuals", ours.individuals, hermit.individuals),
                               ("classes", ours.classes, hermit.classes)):
        if mine != theirs:
            problems.append(f"{what} only we list: {sorted(map(short, mine - theirs))}; "
                            f"only HermiT lists: {sorted(map(short, theirs - mine))}")
    if problems:
        pytest.fail("\n".join(problems), pytrace=False)


def test_class_memberships_equal_hermit(hermit: Inferences, ours: Inferences, graph: rdflib.Graph) -> None:
    """get_all_classes_of_individual, for every individual."""
    if ours.memberships != hermit.memberships:
        pytest.fail(diff_report("class memberships (get_all_classes_of_individual)", "individual",
                                ours.memberships, hermit.memberships, graph), pytrace=False)


def test_class_instances_equal_hermit(hermit: Inferences, ours: Inferences, graph: rdflib.Graph) -> None:
    """The DL query ``ask(<class>)``, for every class: the same memberships, seen from the class."""
    if ours.memberships_by_class != hermit.memberships:
        pytest.fail(diff_report("class memberships (ask(<class>, kind='instances'))", "individual",
                                ours.memberships_by_class or set(), hermit.memberships, graph),
                    pytrace=False)


def test_subclass_pairs_equal_hermit(hermit: Inferences, ours: Inferences, graph: rdflib.Graph) -> None:
    if ours.subclass_pairs != hermit.subclass_pairs:
        pytest.fail(diff_report("subclass pairs (superclasses and equivalents of every class)", "class",
                                ours.subclass_pairs, hermit.subclass_pairs, graph), pytrace=False)
