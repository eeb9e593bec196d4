"""homekb_sim: the pybullet robot client -- house builder, robot, navigation, perception,
executor and episode runner (sim/README.md). It knows geometry and physics, not ontology:
everything it asks the knowledge base goes through ``homekb_sim.reasoner.Reasoner``."""
