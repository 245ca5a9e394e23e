"""Potential-flow loads: Lewis-form sections, strip theory, radiation memory, diffraction, and the nonlinear
Froude-Krylov and restoring force."""
