//! The simulated world: robots, motors, collisions, sensors, scoring.
