"""The vocabulary every layer shares: the namespaces, their prefixes, the KB's graph names,
the environment variables the client, the server and the CLI read.

Spelled once here; the Prolog side gets the same prefixes from ``prolog/kb_store.pl``,
and a test checks the two agree.
"""

from __future__ import annotations

HOME_NS = "https://w3id.org/homekb/ontology#"    # the project's own terms (home:)
HW_NS = "https://w3id.org/homekb/world#"         # the individuals of a house world (hw:)
KNOWROB_NS = "http://knowrob.org/kb/knowrob.owl#"  # KnowRob's classes and properties (knowrob:)

#: prefix -> namespace, as the KB, the CLI and the REPL write names
PREFIXES = {
    "home": HOME_NS,
    "hw": HW_NS,
    "knowrob": KNOWROB_NS,
    "owl": "http://www.w3.org/2002/07/owl#",
    "xsd": "http://www.w3.org/2001/XMLSchema#",
    "rdfs": "http://www.w3.org/2000/01/rdf-schema#",
    "rdf": "http://www.w3.org/1999/02/22-rdf-syntax-ns#",
}

ONTOLOGY_GRAPH = "ontology"          # kb/ontology/*.ttl
WORLD_GRAPH = "world"                # the house world file
OBSERVATIONS_GRAPH = "observations"  # what the robot saw and was told

SERVER_ENV = "HOMEKB_SERVER"  # the server a client talks to (HOST:PORT)
TOKEN_ENV = "HOMEKB_TOKEN"    # the bearer token a client sends and a remote server requires


def short_iri(iri: str) -> str:
    """``home:Mug`` for a term of a known namespace, ``<iri>`` for any other."""
    for prefix, ns in PREFIXES.items():
        if iri.startswith(ns):
            return f"{prefix}:{iri[len(ns):]}"
    return f"<{iri}>"
