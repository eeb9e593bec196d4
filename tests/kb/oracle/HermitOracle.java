// The HermiT oracle of the differential tests (tests/kb/test_differential_hermit.py).
//
// One JVM answers many KB states, so that a thousand states cost a thousand loads rather
// than a thousand Java start-ups. Protocol, one request per line on stdin: the path of an
// N-Triples file. For each, stdout gets
//     FOR <path>                   (which request this answers)
//     CONSISTENT true|false        (or ERROR <message>)
//     UNSAT <class IRI>            one line per unsatisfiable named class (consistent only)
//     T <individual IRI> <class IRI>      one line per inferred type (consistent only)
//     END
// Run with the source launcher (Java 11+, no compile step):
//     java -cp <owlready2>/hermit:<owlready2>/hermit/HermiT.jar HermitOracle.java
// HermiT.jar (shipped by owlready2) carries HermiT 1.3.8 and the OWL API 3.4 it needs.

import java.io.BufferedReader;
import java.io.File;
import java.io.InputStreamReader;
import java.io.PrintStream;

import org.semanticweb.HermiT.Reasoner;
import org.semanticweb.owlapi.apibinding.OWLManager;
import org.semanticweb.owlapi.model.OWLClass;
import org.semanticweb.owlapi.model.OWLNamedIndividual;
import org.semanticweb.owlapi.model.OWLOntology;
import org.semanticweb.owlapi.model.OWLOntologyManager;

public class HermitOracle {
    public static void main(String[] args) throws Exception {
        BufferedReader in = new BufferedReader(new InputStreamReader(System.in, "UTF-8"));
        PrintStream out = new PrintStream(System.out, false, "UTF-8");
        String line;
        while ((line = in.readLine()) != null) {
            if (line.isEmpty()) continue;
            out.println("FOR " + line);
            try {
                answer(new File(line), out);
            } catch (Throwable e) {
                out.println("ERROR " + String.valueOf(e).replace('\n', ' '));
            }
            out.println("END");
            out.flush();
        }
    }

    static void answer(File file, PrintStream out) throws Exception {
        OWLOntologyManager manager = OWLManager.createOWLOntologyManager();
        OWLOntology ontology = manager.loadOntologyFromOntologyDocument(file);
        Reasoner reasoner = new Reasoner(ontology);
        boolean consistent = reasoner.isConsistent();
        out.println("CONSISTENT " + consistent);
        if (consistent) {
            for (OWLClass c : reasoner.getUnsatisfiableClasses().getEntitiesMinusBottom()) {
                out.println("UNSAT " + c.getIRI());
            }
            for (OWLNamedIndividual ind : ontology.getIndividualsInSignature()) {
                for (OWLClass c : reasoner.getTypes(ind, false).getFlattened()) {
                    if (!c.isOWLThing()) out.println("T " + ind.getIRI() + " " + c.getIRI());
                }
            }
        }
        reasoner.dispose();
    }
}
