"""Manoeuvring forces: the MMG hull forces, the propeller and the rudder with its steering gear."""
