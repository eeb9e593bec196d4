"""Loading the real KnowRob ontology beside ours, and DL queries over it.

``knowrob-2016-11-24.owl`` (RDF/XML, about 5,000 triples, 951 classes) lives outside the
checkout, in ``../shared/ontologies/``; without it these tests skip. The classes the
thesis names keep their KnowRob IRIs in our ontology, so the two must merge: KnowRob's
hierarchy above knowrob:Cup (Container, Artifact, ...) becomes ours, our home:Mug
(owl:equivalentClass knowrob:DrinkingMug) becomes a KnowRob drinking vessel, and the
thesis house's mug an instance of KnowRob's ContainerArtifact.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from homekb.paths import ROOT

KNOWROB_OWL = Path(ROOT).parent / "shared" / "ontologies" / "knowrob-2016-11-24.owl"
pytestmark = pytest.mark.skipif(not KNOWROB_OWL.is_file(),
                                reason=f"KnowRob ontology not found at {KNOWROB_OWL}")

KR = "http://knowrob.org/kb/knowrob.owl#"
HOME = "https://w3id.org/homekb/ontology#"
HW = "https://w3id.org/homekb/world#"
GRAPH = f"import:{KNOWROB_OWL.name}"


def iris(entities) -> set[str]:
    return {e.iri for e in entities}


@pytest.fixture(scope="module")
def answers(tmp_path_factory: pytest.TempPathFactory) -> dict:
    """One KB session: questions before the import, after it, and after dropping it."""
    from homekb.kb.knowledge import KnowledgeBase

    a: dict = {}
    with KnowledgeBase(tmp_path_factory.mktemp("kb")) as kb:
        a["cup_supers_before"] = iris(kb.ask("knowrob:Cup", kind="superclasses").results)
        a["mug_before"] = iris(kb.get_all_classes_of_individual("hw:mug"))
        a["first_import"] = kb.import_file(KNOWROB_OWL)
        a["import"] = kb.import_file(KNOWROB_OWL)           # again: replaces, not adds
        a["graphs"] = {g.graph: g.triples for g in kb.graphs()}
        a["cup_supers"] = iris(kb.ask("knowrob:Cup", kind="superclasses").results)
        a["cup_supers_direct"] = iris(kb.ask("knowrob:Cup", kind="superclasses", direct=True).results)
        a["cup_supers_t21"] = iris(kb.get_super_classes_of_class_expression(f"<{KR}Cup>"))
        a["dv_subs"] = iris(kb.ask("knowrob:DrinkingVessel", kind="subclasses").results)
        a["dv_subs_direct"] = iris(kb.ask("knowrob:DrinkingVessel", kind="subclasses", direct=True).results)
        a["dv_instances"] = iris(kb.ask("knowrob:DrinkingVessel").results)
        a["container_instances"] = iris(kb.ask("knowrob:ContainerArtifact").results)
        a["mug_after"] = iris(kb.get_all_classes_of_individual("hw:mug"))
        a["mug_is_container"] = kb.individual_belongs_to_class("hw:mug", "knowrob:ContainerArtifact")
        a["mug_equivalents"] = iris(kb.ask("home:Mug", kind="equivalent").results)
        a["individuals"] = iris(kb.get_individuals_of_class("owl:Thing"))
        a["classes"] = iris(kb.get_sub_classes_of_class_expression("owl:Thing"))
        kb.drop_graph(GRAPH)
        a["graphs_dropped"] = {g.graph for g in kb.graphs()}
        a["cup_supers_dropped"] = iris(kb.ask("knowrob:Cup", kind="superclasses").results)
    return a


def test_import_loads_the_file_into_its_own_graph(answers: dict) -> None:
    info = answers["import"]
    assert info.graph == GRAPH
    assert info.triples > 4000
    assert answers["first_import"].triples == info.triples
    assert answers["graphs"][GRAPH] == info.triples
    assert {"ontology", "world"} <= set(answers["graphs"])


def test_subclasses_of_drinking_vessel(answers: dict) -> None:
    subs = answers["dv_subs"]
    # KnowRob's own: Cup, DrinkingBottle, DrinkingCan, DrinkingGlass under DrinkingVessel,
    # DrinkingMug under Cup; and ours, equivalent to two of them.
    assert {KR + "Cup", KR + "DrinkingMug", KR + "DrinkingGlass", KR + "DrinkingBottle",
            KR + "DrinkingCan", HOME + "Mug", HOME + "Glass"} <= subs
    assert KR + "DrinkingVessel" not in subs
    assert KR + "FoodVessel" not in subs
    direct = answers["dv_subs_direct"]
    assert {KR + "Cup", KR + "DrinkingBottle", KR + "DrinkingCan", KR + "DrinkingGlass"} <= direct
    assert KR + "DrinkingMug" not in direct and HOME + "Mug" not in direct  # below Cup


def test_superclasses_of_cup(answers: dict) -> None:
    supers = answers["cup_supers"]
    # Only knowrob.owl says these: they are not in our ontology.
    knowrob_only = {KR + "Container", KR + "ContainerArtifact", KR + "Artifact",
                    KR + "SpatialThing-Localized", KR + "InanimateObject"}
    assert knowrob_only <= supers
    assert not knowrob_only & answers["cup_supers_before"]
    assert {KR + "DrinkingVessel", KR + "FoodVessel", KR + "HumanScaleObject",
            KR + "SpatialThing"} <= supers
    assert answers["cup_supers_before"] <= supers     # ours still hold
    assert KR + "Cup" not in supers and KR + "DrinkingMug" not in supers
    assert answers["cup_supers_direct"] == {KR + "DrinkingVessel"}
    assert answers["cup_supers_t21"] == supers


def test_house_objects_get_knowrob_classes(answers: dict) -> None:
    assert {HW + "mug", HW + "glass"} <= answers["dv_instances"]
    assert HW + "mug" in answers["container_instances"]
    assert HW + "apple" not in answers["container_instances"]
    assert answers["mug_is_container"] is True
    assert KR + "ContainerArtifact" in answers["mug_after"]
    assert KR + "ContainerArtifact" not in answers["mug_before"]
    assert answers["mug_before"] <= answers["mug_after"]
    assert {HOME + "Mug", KR + "DrinkingMug"} <= answers["mug_equivalents"]


def test_classes_do_not_become_individuals(answers: dict) -> None:
    # knowrob.owl declares owl:Class and rdf:Property as classes (`owl:Class a owl:Class`):
    # that must not make every class an instance of owl:Class, so an individual. Classes
    # the file itself also declares owl:NamedIndividual (OWL 2 punning) are individuals too,
    # except reserved vocabulary: the file's `owl:Thing a owl:NamedIndividual` (line 13051)
    # is not OWL 2 DL, and the OWL API (Protégé, HermiT) drops it.
    import rdflib
    from rdflib.namespace import OWL, RDF

    g = rdflib.Graph()
    g.parse(KNOWROB_OWL, format="xml")
    punned = {str(s) for s in g.subjects(RDF.type, OWL.NamedIndividual)}
    individuals, classes = answers["individuals"], answers["classes"]
    assert {HW + "mug", HW + "kitchen"} <= individuals
    assert KR + "Cup" in classes and HOME + "Mug" in classes
    both = sorted((individuals & classes) - punned)
    assert not both, f"{len(both)} classes listed as individuals, e.g. {both[:8]}"
    reserved = sorted(i for i in individuals if i.startswith(str(OWL)) or i.startswith(str(RDF)))
    assert not reserved, f"OWL/RDF vocabulary listed as individuals: {reserved}"


def test_dropping_the_import_removes_its_knowledge(answers: dict) -> None:
    assert GRAPH not in answers["graphs_dropped"]
    assert answers["cup_supers_dropped"] == answers["cup_supers_before"]
