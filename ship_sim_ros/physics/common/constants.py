"""Physical constants shared by every physics module (SI units)."""

GRAVITY = 9.81
"""Acceleration of gravity [m/s²]."""

RHO_SEAWATER = 1025.0
"""Density of sea water [kg/m³] (ITTC 7.5-02-01-03 gives 1025.9 at 15 °C; 1025 is the naval-architecture convention)."""

RHO_FRESHWATER = 1000.0
"""Density of fresh water [kg/m³], used by the Wigley tank models."""
