"""Controllers of the ship model: the heading autopilot and the rudder schedules of the standard manoeuvres."""
