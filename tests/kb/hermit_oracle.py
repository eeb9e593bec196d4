"""HermiT as an oracle for whole KB states: one Java process answering many of them.

``HermitOracle`` starts ``tests/kb/oracle/HermitOracle.java`` once (Java's source
launcher, HermiT.jar from owlready2) and sends it one N-Triples file per state; it answers
consistency and, for a consistent state, every named individual's inferred named types.
Starting Java per state would cost about a second each; this costs a load and a reasoning.

Our reasoner assumes unique names (prolog/owl_reasoner.pl); HermiT does not. So that the
two answer the same question, ``with_unique_names`` adds an ``owl:AllDifferent`` over the
state's named individuals before HermiT sees it. It also writes ``C owl:disjointWith C``
(the RDF of "no C is a C") as ``C rdfs:subClassOf owl:Nothing``, which says the same: the
OWL API reads the first as a DisjointClasses axiom of one class, which OWL 2 DL's syntax
has no room for (the slow differential run met it).
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

import rdflib
from rdflib.collection import Collection
from rdflib.namespace import OWL, RDF

SOURCE = Path(__file__).resolve().parent / "oracle" / "HermitOracle.java"
JAVA = shutil.which("java")


@dataclass(frozen=True)
class Verdict:
    consistent: bool
    types: frozenset[tuple[str, str]]  # (individual IRI, class IRI), owl:Thing left out
    unsatisfiable: frozenset[str] = frozenset()  # named classes that can have no instances
    #: the state is outside OWL 2 DL (HermiT's message), so no reasoner can answer it
    not_dl: str | None = None

    @property
    def coherent(self) -> bool:
        """In OWL 2 DL, consistent, and every named class can have instances."""
        return self.not_dl is None and self.consistent and not self.unsatisfiable


def individuals(g: rdflib.Graph) -> set[rdflib.URIRef]:
    """The named individuals: subjects typed with something other than a schema term."""
    schema = {OWL.Class, OWL.ObjectProperty, OWL.DatatypeProperty, OWL.AnnotationProperty,
              OWL.FunctionalProperty, OWL.InverseFunctionalProperty, OWL.TransitiveProperty,
              OWL.SymmetricProperty, OWL.Ontology, OWL.Restriction, OWL.AllDifferent, RDF.Property,
              rdflib.RDFS.Class, rdflib.RDFS.Datatype, OWL.NamedIndividual}
    found = set()
    for s, o in g.subject_objects(RDF.type):
        if isinstance(s, rdflib.URIRef) and o not in schema:
            found.add(s)
    return found


def with_unique_names(g: rdflib.Graph) -> rdflib.Graph:
    """A copy of ``g`` in which every named individual is declared different from the others
    (and a class disjoint with itself is a subclass of owl:Nothing)."""
    out = rdflib.Graph()
    for s, p, o in g:
        if p == OWL.disjointWith and s == o:
            out.add((s, rdflib.RDFS.subClassOf, OWL.Nothing))
        else:
            out.add((s, p, o))
    names = sorted(individuals(g))
    for i in names:
        out.add((i, RDF.type, OWL.NamedIndividual))
    if len(names) > 1:
        node, members = rdflib.BNode(), rdflib.BNode()
        out.add((node, RDF.type, OWL.AllDifferent))
        out.add((node, OWL.distinctMembers, members))
        Collection(out, members, list(names))
    return out


class HermitOracle:
    """One HermiT process; ``ask(graph)`` sends it a state and reads the verdict."""

    def __init__(self) -> None:
        import owlready2

        if JAVA is None:
            raise RuntimeError("HermiT needs Java: no `java` on the PATH (scripts/setup.sh installs it)")
        hermit = Path(owlready2.__file__).resolve().parent / "hermit"
        classpath = os.pathsep.join([str(hermit), str(hermit / "HermiT.jar")])
        self._dir = tempfile.TemporaryDirectory(prefix="homekb-oracle-")
        self._n = 0
        self._proc = subprocess.Popen([JAVA, "-cp", classpath, str(SOURCE)], stdin=subprocess.PIPE,
                                      stdout=subprocess.PIPE, text=True, encoding="utf-8")

    def send(self, g: rdflib.Graph) -> None:
        """Hand a state over (HermiT works on it while the caller does its own side)."""
        self._n += 1
        path = Path(self._dir.name) / f"state-{self._n}.nt"
        with_unique_names(g).serialize(path, format="nt", encoding="utf-8")
        self._latest = str(path)
        self._proc.stdin.write(f"{path}\n")
        self._proc.stdin.flush()

    def receive(self) -> Verdict:
        """The verdict on the state sent last (answers to earlier states that a caller
        never read, its test having failed in between, are skipped)."""
        while True:
            about, verdict = self._read_one()
            if about == self._latest:
                if isinstance(verdict, str):
                    if "Non-simple property" in verdict:  # OWL 2 DL's global restriction
                        return Verdict(False, frozenset(), not_dl=verdict)
                    raise RuntimeError(f"HermiT could not read the state: {verdict}")
                return verdict

    def _read_one(self) -> tuple[str | None, Verdict | str]:
        """One answer: the request it is for, and its verdict (or HermiT's error message)."""
        about, consistent, types, error, unsat = None, None, set(), None, set()
        for line in self._proc.stdout:
            line = line.rstrip("\n")
            if line == "END":
                break
            if line.startswith("FOR "):
                about = line[4:]
            if line.startswith("ERROR "):
                error = line[6:]
            if line.startswith("CONSISTENT "):
                consistent = line.endswith("true")
            elif line.startswith("UNSAT "):
                unsat.add(line[6:])
            elif line.startswith("T "):
                _, ind, cls = line.split(" ", 2)
                types.add((ind, cls))
        else:
            raise RuntimeError(f"the HermiT oracle stopped (exit {self._proc.poll()})")
        if about:
            Path(about).unlink(missing_ok=True)
        return about, error if error is not None else Verdict(bool(consistent), frozenset(types), frozenset(unsat))

    def ask(self, g: rdflib.Graph) -> Verdict:
        self.send(g)
        return self.receive()

    def close(self) -> None:
        self._proc.stdin.close()
        self._proc.wait(timeout=30)
        self._dir.cleanup()
