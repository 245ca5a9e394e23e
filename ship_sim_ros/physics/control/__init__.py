"""Controllers of the ship model: the heading autopilot."""
