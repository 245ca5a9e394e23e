"""The ship: hull, mass properties, appendages, water density, roll-damping choice and manoeuvring data.

This is the physics-side description; ``ship_sim_ros.io.ship_file.load_ship`` builds it from a validated YAML file.
Positions are in the hull frame (x from the aft perpendicular, z from the keel; docs/conventions.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..common.constants import GRAVITY
from ..geometry.hull import Hull, TriangleMesh
from .manoeuvring_data import (
    DEFAULT_MAX_RUDDER_ANGLE,
    DEFAULT_MAX_RUDDER_RATE,
    MMGHullCoefficients,
    PropellerParameters,
    RudderParameters,
)

__all__ = ["MassProperties", "Rudder", "Propeller", "BilgeKeel", "ROLL_DAMPING_MODES", "RollDampingSpecification",
           "ManoeuvringParameters", "SECTION_MAPPINGS", "DIFFRACTION_METHODS", "WAVE_DRIFT_METHODS",
           "wave_drift_needs_haskind", "RADIATION_SOURCES", "RADIATION_MEMORY_MODELS", "DEFAULT_MEMORY_FIT_ERROR",
           "RadiationSpecification", "Ship"]


@dataclass(frozen=True)
class MassProperties:
    """Rigid-body mass and inertia (Koskinen 2012, eq. 2: the mass matrix at G).

    Attributes:
        mass: [kg].
        lcg: longitudinal centre of gravity from the AP [m].
        tcg: transverse centre of gravity, positive to port [m].
        kg: vertical centre of gravity above the keel [m].
        radii_of_gyration: (k_xx, k_yy, k_zz) about G [m].
    """

    mass: float
    lcg: float
    tcg: float
    kg: float
    radii_of_gyration: tuple[float, float, float]

    def mass_matrix(self) -> np.ndarray:
        """The 6×6 rigid-body mass matrix at G, ``diag(m, m, m, m k_xx², m k_yy², m k_zz²)``."""
        k = np.asarray(self.radii_of_gyration, float)
        return np.diag(np.concatenate([np.full(3, self.mass), self.mass * k**2]))


@dataclass(frozen=True)
class Rudder:
    """A movable rudder: span and chord [m], and the centre of its area in the hull frame [m]."""

    span: float
    chord: float
    x: float
    y: float
    z: float

    @property
    def area(self) -> float:
        return self.span * self.chord


@dataclass(frozen=True)
class Propeller:
    """A propeller: diameter [m] and hub position in the hull frame [m]."""

    diameter: float
    x: float
    y: float
    z: float


@dataclass(frozen=True)
class BilgeKeel:
    """A bilge keel pair: length and breadth [m], and its longitudinal extent start (from AP) [m]."""

    length: float
    breadth: float
    x_start: float


ROLL_DAMPING_MODES = ("ikeda_equivalent", "ikeda_quadratic", "coefficients", "critical_fraction")
"""The viscous roll-damping models a ship may choose (:class:`RollDampingSpecification`)."""


@dataclass(frozen=True)
class RollDampingSpecification:
    """Which viscous roll damping acts on the ship in the time domain, and its data.

    ``ship_sim_ros.physics.roll_damping.force.roll_damping_from_specification`` turns it into the force model.

    Modes (:data:`ROLL_DAMPING_MODES`):
        ``"ikeda_equivalent"``: Ikeda's components (Ikeda, Himeno & Tanaka 1978) at the run's speed and the roll
            natural frequency, as an amplitude-dependent equivalent linear damping ``K = −B_eq(φ_a) p``;
        ``"ikeda_quadratic"``: the same curve fitted as ``K = −(B1 p + B2 p|p|)`` over ``amplitude_range``;
        ``"coefficients"``: ``K = −(B1 p + B2 p|p|)`` with the given ``b1``, ``b2`` (from a decay test, say);
        ``"critical_fraction"``: ``B44 = 2 ζ sqrt(C44 (I44 + A44))`` with ``ζ = fraction``, linear.

    Attributes:
        mode: one of :data:`ROLL_DAMPING_MODES`.
        amplitude_range: (low, high) roll amplitudes of the quadratic fit [rad] (``"ikeda_quadratic"``).
        b1: linear coefficient B1 [N m s/rad] (``"coefficients"``).
        b2: quadratic coefficient B2 [N m s²/rad²] (``"coefficients"``).
        fraction: ζ, the fraction of critical damping (``"critical_fraction"``).
    """

    mode: str
    amplitude_range: tuple[float, float] = (math.radians(2.0), math.radians(25.0))
    b1: float = 0.0
    b2: float = 0.0
    fraction: float = 0.1

    def __post_init__(self) -> None:
        if self.mode not in ROLL_DAMPING_MODES:
            raise ValueError(f"roll damping mode must be one of {', '.join(ROLL_DAMPING_MODES)}, found {self.mode!r}")
        low, high = self.amplitude_range
        if not 0.0 < low < high < 0.5 * math.pi:
            raise ValueError(f"roll damping amplitude range must satisfy 0 < low < high < pi/2, found {low}, {high}")
        if not (self.b1 >= 0.0 and self.b2 >= 0.0 and 0.0 <= self.fraction <= 1.0):
            raise ValueError(f"roll damping needs b1, b2 >= 0 and 0 <= fraction <= 1, found {self.b1}, {self.b2}, "
                             f"{self.fraction}")


@dataclass(frozen=True)
class ManoeuvringParameters:
    """The MMG manoeuvring model of a ship (Yasukawa & Yoshimura 2015), as the ship file gives it.

    Attributes:
        hull: non-dimensional hull coefficients and added masses (captive-test data or Kijima's regression).
        propeller: open-water curve, wake and thrust deduction, shared by every screw (diameter from the ship's
            propellers).
        rudder: rudder and hull-rudder interaction data, shared by every rudder (area, span, x_R, height and
            lateral offsets from the ship's rudders).
        revolutions: propeller revolutions [1/s]; ``None``: the self-propulsion point at the run's speed.
        max_rudder_angle: steering-gear saturation [rad].
        max_rudder_rate: steering-gear rate [rad/s] (``None``: instantaneous).
        lateral_force_height: z above G of the centre of the lateral hull force [m] (Koskinen 2012, Fig. 8).
        source: where the coefficients come from.
    """

    hull: MMGHullCoefficients
    propeller: PropellerParameters
    rudder: RudderParameters
    revolutions: float | None = None
    max_rudder_angle: float = DEFAULT_MAX_RUDDER_ANGLE
    max_rudder_rate: float | None = DEFAULT_MAX_RUDDER_RATE
    lateral_force_height: float = 0.0
    source: str = ""


SECTION_MAPPINGS = ("lewis", "close_fit")
"""How strip theory maps the ship's sections: Lewis forms (B, T, σ) or the close-fit mapping of the offsets."""
DIFFRACTION_METHODS = ("relative_motion", "haskind")
"""Strip theory's diffraction: the relative-motion form of the thesis (Koskinen 2012, §4.1.2) or Salvesen, Tuck &
Faltinsen's through the Haskind relation (``physics.hydrodynamics.diffraction``)."""
WAVE_DRIFT_METHODS = ("none", "near_field", "far_field", "hybrid")
"""The mean wave loads the time domain adds to its own second-order mean (``physics.dynamics.wave_drift``): none
(the thesis), or the frequency-domain method whose mean it then carries
(``physics.hydrodynamics.mean_wave_loads``)."""


def wave_drift_needs_haskind(wave_drift: str, diffraction_method: str, radiation_source: str) -> bool:
    """Whether a combination is inconsistent: the near field (alone or in the hybrid) integrates the pressure of the
    sections' own 2D diffraction flows, so the strip-theory motions it takes must answer that diffraction (Haskind's
    form), not the relative-motion form's (with which the barge's beam-sea drift force came out negative)."""
    return (wave_drift in ("near_field", "hybrid") and diffraction_method != "haskind"
            and radiation_source == "strip_theory")


RADIATION_SOURCES = ("strip_theory", "capytaine", "file")
"""Where the radiation and diffraction coefficients come from (:class:`RadiationSpecification`)."""

RADIATION_MEMORY_MODELS = ("convolution", "state_space")
"""How the time domain takes the radiation memory: Cummins' convolution of the retardation functions, or their
fitted state-space model (``physics.hydrodynamics.radiation_state_space``)."""

DEFAULT_MEMORY_FIT_ERROR = 0.01
"""The state-space memory's stated fit error of A(ω) and B(ω) (``radiation_state_space``, eq. 3) by default."""


@dataclass(frozen=True)
class RadiationSpecification:
    """The source of the radiation coefficients (A(ω), B(ω), A∞) and of the diffraction force.

    Sources (:data:`RADIATION_SOURCES`; ``physics.hydrodynamics.database`` turns them into a database):
        ``"strip_theory"``: Salvesen, Tuck & Faltinsen (1970) on the ship's sections (the default);
        ``"capytaine"``: the 3D panel method of the hull at zero speed, computed (and cached) when a model is built
            (the optional ``bem`` extra);
        ``"file"``: a Capytaine NetCDF database, read by ``io.ship_file`` into ``database``.

    Attributes:
        source: one of :data:`RADIATION_SOURCES`.
        memory: the time domain's memory model, one of :data:`RADIATION_MEMORY_MODELS` (default the convolution).
        memory_fit_error: the state-space model's stated fit error ε, in (0, 0.5] (``radiation_state_space``).
        file: the NetCDF file of the ``"file"`` source, as the ship file names it (``None`` otherwise).
        database: a database already at hand (a ``HydrodynamicDatabase`` of ``physics.hydrodynamics.database``:
            the file's content, or a panel result computed elsewhere); ``None``: built from ``source``.
    """

    source: str = "strip_theory"
    file: str | None = None
    database: Any = field(default=None, compare=False, repr=False)
    memory: str = "convolution"
    memory_fit_error: float = DEFAULT_MEMORY_FIT_ERROR

    def __post_init__(self) -> None:
        if self.source not in RADIATION_SOURCES:
            raise ValueError(f"radiation source must be one of {', '.join(RADIATION_SOURCES)}, found {self.source!r}")
        if self.source == "file" and self.file is None and self.database is None:
            raise ValueError("the radiation source 'file' needs a file (or its database)")
        if self.memory not in RADIATION_MEMORY_MODELS:
            raise ValueError(f"radiation memory must be one of {', '.join(RADIATION_MEMORY_MODELS)}, "
                             f"found {self.memory!r}")
        if not 0.0 < self.memory_fit_error <= 0.5:
            raise ValueError(f"radiation memory_fit_error must be in (0, 0.5], found {self.memory_fit_error!r}")


@dataclass(frozen=True)
class Ship:
    """Everything the physics needs to know about one ship."""

    name: str
    hull: Hull
    mass: MassProperties
    rho: float
    length: float
    breadth: float
    draught: float
    depth: float
    rudders: tuple[Rudder, ...] = ()
    propellers: tuple[Propeller, ...] = ()
    bilge_keels: tuple[BilgeKeel, ...] = ()
    reference: dict[str, float] = field(default_factory=dict)
    gravity: float = GRAVITY
    roll_damping: RollDampingSpecification | None = None
    """The viscous roll damping of the time domain (``None``: none; ``physics.roll_damping.force`` builds it)."""
    manoeuvring: ManoeuvringParameters | None = None
    """The MMG hull, propeller and rudder model (``None``: the ship has none, so only the 3dof model runs)."""
    section_mapping: str = "lewis"
    """The sections of strip theory, one of :data:`SECTION_MAPPINGS` (``physics.hydrodynamics.strip_theory``)."""
    diffraction_method: str = "relative_motion"
    """Strip theory's diffraction, one of :data:`DIFFRACTION_METHODS` (a radiation database brings its own)."""
    radiation: RadiationSpecification = field(default_factory=RadiationSpecification)
    """The source of the radiation coefficients and the diffraction force (default: strip theory)."""
    wave_drift: str = "none"
    """The mean wave loads of the time domain, one of :data:`WAVE_DRIFT_METHODS`."""

    def __post_init__(self) -> None:
        if self.section_mapping not in SECTION_MAPPINGS:
            raise ValueError(f"section mapping must be one of {', '.join(SECTION_MAPPINGS)}, "
                             f"found {self.section_mapping!r}")
        if self.diffraction_method not in DIFFRACTION_METHODS:
            raise ValueError(f"diffraction method must be one of {', '.join(DIFFRACTION_METHODS)}, "
                             f"found {self.diffraction_method!r}")
        if self.wave_drift not in WAVE_DRIFT_METHODS:
            raise ValueError(f"wave drift must be one of {', '.join(WAVE_DRIFT_METHODS)}, found {self.wave_drift!r}")


    @property
    def centre_of_gravity(self) -> np.ndarray:
        """G in the hull frame [m]."""
        return np.array([self.mass.lcg, self.mass.tcg, self.mass.kg])

    def body_mesh(self) -> TriangleMesh:
        """The closed hull mesh in the body frame (origin at G)."""
        return self.hull.mesh().translated(-self.centre_of_gravity)

    @property
    def midship_to_g(self) -> float:
        """x_G: G forward of midships [m] (the MMG origin is midships, ``L/2`` from the AP)."""
        return float(self.mass.lcg - 0.5 * self.length)

    def speed_from_froude(self, froude: float) -> float:
        """``U = Fn sqrt(g L)`` [m/s]."""
        return float(froude * np.sqrt(self.gravity * self.length))
