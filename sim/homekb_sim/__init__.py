"""homekb_sim: the pybullet robot client (house builder, robot, navigation, perception,
executor, episode runner). Not built yet: see sim/README.md."""
