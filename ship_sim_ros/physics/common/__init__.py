"""Shared definitions of the physics: physical constants, the state layout and rigid-body kinematics, vector helpers."""
