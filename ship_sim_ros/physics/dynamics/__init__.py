"""The equations of motion: the rigid body with its RK4 integrator, and the assembly of a model's force models."""
