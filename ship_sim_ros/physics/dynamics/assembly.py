"""Assembly of the wave-induced model of Koskinen (2012, eq. 8): the force models and the mass matrix.

    (M + A∞) ν̇ = F_FK+restoring + F_gravity + F_memory + F_diffraction + F_roll damping (+ manoeuvring, below)

Viscous roll damping follows the ship's roll-damping specification (Ikeda, Himeno & Tanaka 1978, at the run's
speed and at the roll natural frequency ``ω_φ = sqrt(m g GM / (I44 + A44∞))``; or decay-test coefficients; or
a fraction of critical damping, ``B44 = 2ζ sqrt(C44 (I44 + A44∞))``; ``roll_damping.force``). The Ikeda wave part
is left out, since the memory force carries the radiation damping.

The hull mesh's pressure integrator is built once per model and shared by the hydrostatics (equilibrium, GM)
and the Froude-Krylov force. The strip-theory section tables are cached on disk in ``cache_dir`` when the caller
gives one (``None``: no disk cache).

Radiation: the zero-speed strip-theory coefficients give the retardation functions and A∞ (Ogilvie's relation,
the median over the frequency grid); A∞ joins the rigid-body mass matrix. The forward-speed terms of Salvesen,
Tuck & Faltinsen enter :class:`MemoryForce` as the Munk moments of the radiated fluid's momentum, acting on the
wave-frequency motion (its docstring, and docs/radiation.md).

The ship's radiation source (``ship.radiation``) may instead be a 3D database (the panel method of Capytaine,
computed or read from its file; ``hydrodynamics.database``): its zero-speed A(ω), B(ω) then give the kernels and
A∞ in the same way, with the same forward-speed moments, and its diffraction force (the excitation less its
Froude-Krylov part, interpolated in frequency and heading) drives :class:`DiffractionForce`. The nonlinear
Froude-Krylov and restoring forces are the pressure integration whatever the source.

**The unified model** (Koskinen 2012, §4.3.3, eq. 13) adds the manoeuvring model's hull and rudder forces (MMG,
Yasukawa & Yoshimura 2015; ``manoeuvring.hull_forces``, ``manoeuvring.rudder``) in sway, roll and yaw, and with free
surge the hull resistance and the propeller thrust. The models (:data:`MODELS`):

* ``3dof``: heave, roll and pitch free; surge held at the ship's speed, sway and yaw held (the thesis's
  wave-induced model); no manoeuvring forces;
* ``5dof``: surge held, everything else free, with the hull and rudder forces (the thesis's unified model). The
  propeller gives no force (surge is held) but its slipstream feeds the rudder, at the self-propulsion
  revolutions of the run's speed unless the ship file fixes them;
* ``6dof``: surge free too, with the hull resistance ``R'_0`` and the propeller thrust.

**One manoeuvring model in calm water.** The MMG model (hull derivatives and added masses m_x, m_y, J_z) was
identified as a whole in steady and slowly varying motion, so the unified model keeps it as the low-frequency
limit, and strip theory adds only what departs from that limit at wave frequencies. Nothing is counted twice:

* **added mass**, sway and yaw (with their coupling): the mass matrix holds ``M + A_MMG + A∞ − A(0)``, with
  ``A(0) = A∞ − ∫ τ K dτ`` the zero-frequency added mass of the memory model itself
  (:attr:`MemoryForce.zero_frequency_added_mass`). A motion slow compared with the kernels meets
  ``M + A_MMG`` (the memory contributes ``A(0) − A∞``); a wave-frequency motion meets ``M + A_MMG + A(ω) − A(0)``
  and strip theory's damping ``B(ω)``. Surge carries the MMG ``m_x`` (strip theory has none); roll and its
  couplings, which the MMG model lacks, keep strip theory's ``A∞`` and memory. (The thesis, §4.3.3.1, puts
  strip theory's values in the mass matrix instead: that pairs the captive-test derivatives with added masses
  they were not identified with, and turned the KVLCC2's 35° turn 12 % tighter.) Without radiation the mass matrix
  holds ``M + A_MMG``.
* **steady speed terms**: the derivatives ``Y'_v, Y'_r, N'_v, N'_r`` were measured in steady motion, so they hold
  the ideal-fluid lateral Munk moment ``U A22(0) v`` and its yaw-rate counterpart. The memory force's yaw speed
  moment is taken less its zero-frequency value (:class:`MemoryForce`), so a steady drift or turn meets only the
  manoeuvring forces.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy.optimize import brentq

from ..common.kinematics import VELOCITY, initial_state
from ..geometry.wetted_surface import WettedSurfaceIntegrator
from ..hydrodynamics.database import (
    DatabaseDiffractionTransfer,
    HydrodynamicDatabase,
    database_retardation,
    radiation_database,
)
from ..hydrodynamics.diffraction import DiffractionForce, ship_diffraction_transfer
from ..hydrodynamics.froude_krylov import FroudeKrylovRestoring
from ..hydrodynamics.radiation import MemoryForce, RetardationFunctions, retardation_functions
from ..hydrodynamics.strip_theory import StripTheory
from ..manoeuvring.hull_forces import HullManoeuvringForce
from ..manoeuvring.propeller import PropellerForce
from ..manoeuvring.rudder import RudderActuator, RudderForce
from ..roll_damping.force import RollDampingForce, roll_damping_from_specification
from ..sea.waves import WaveField
from ..vessel.hydrostatics import Equilibrium, HydrostaticModel
from ..vessel.ship import Ship, wave_drift_needs_haskind
from .frequency_response import FREQUENCY_RESPONSE_DOFS
from .rigid_body import ForceModel, Gravity, ShipDynamics, dof_indices
from .wave_drift import DriftModel, DriftTable, WaveDriftForce, drift_table, wave_load_models

__all__ = ["MODELS", "ModelDefinition", "ModelOptions", "ManoeuvringForces", "WaveInducedModel", "build_model",
           "build_wave_induced_model", "manoeuvring_forces", "self_propulsion_revolutions", "wave_frequency_corner",
           "zero_speed_retardation"]


@dataclass(frozen=True)
class ModelDefinition:
    """One of the equation-of-motion models: which DOFs are held, whether the manoeuvring forces act."""

    blocked: tuple[str, ...]
    manoeuvring: bool
    free_surge: bool

    @property
    def blocked_dofs(self) -> list[int]:
        return dof_indices(self.blocked)


MODELS: dict[str, ModelDefinition] = {
    "3dof": ModelDefinition(("surge", "sway", "yaw"), manoeuvring=False, free_surge=False),
    "5dof": ModelDefinition(("surge",), manoeuvring=True, free_surge=False),
    "6dof": ModelDefinition((), manoeuvring=True, free_surge=True),
}
"""The models of ``ship-sim`` and of scenarios, by name (module docstring)."""

WAVE_FREQUENCY_CORNER_FRACTION = 0.05
"""The corner of the speed moments' wave-frequency filter as a fraction of the lowest strip-theory frequency."""


@dataclass(frozen=True)
class ModelOptions:
    """Which force models to include. ``wave_drift``: the mean wave loads of the ship file's ``wave_drift`` method
    (:mod:`.wave_drift`; nothing when the ship file says ``none``)."""

    radiation: bool = True
    diffraction: bool = True
    roll_damping: bool = True
    wave_drift: bool = True


@dataclass
class ManoeuvringForces:
    """The MMG force models of one run: hull, propeller and rudder, and the revolutions the screws turn at."""

    hull: HullManoeuvringForce
    propeller: PropellerForce
    rudder: RudderForce
    revolutions: float


@dataclass
class WaveInducedModel:
    """The assembled model: dynamics, and the pieces a caller may want to inspect or log."""

    dynamics: ShipDynamics
    equilibrium: Equilibrium
    strip: StripTheory | None = None
    retardation: RetardationFunctions | None = None
    manoeuvring: ManoeuvringForces | None = None
    database: HydrodynamicDatabase | None = None
    drift: DriftTable | None = None
    """The mean wave loads' table of the wave drift force model (``None``: no such force model)."""
    drift_model: DriftModel | None = None
    """The first-order model behind the drift table (``None`` when the ship file's ``wave_drift`` is ``none``)."""
    extra: dict = field(default_factory=dict)

    @property
    def rudder(self) -> RudderForce | None:
        """The rudder force model (its ``command`` steers the ship), or ``None`` without manoeuvring forces."""
        return None if self.manoeuvring is None else self.manoeuvring.rudder


def self_propulsion_revolutions(hull: HullManoeuvringForce, propeller: PropellerForce, rudder: RudderForce,
                                speed: float, bracket: tuple[float, float] = (1e-3, 1e3)) -> float:
    """Revolutions [1/s] at which resistance, thrust and rudder drag balance on a straight course at ``speed``.

    Solves ``X_H(U) + (1 − t_P) Σ ρ n² D⁴ K_T(J) + X_R(δ = 0) = 0`` for n (Brent's method), the hull including
    its resistance ``R'_0``: the self-propulsion point at which free-running tests are run (SIMMAN 2008). The
    propeller's revolutions are left at the solution.
    """
    state = initial_state(speed=speed)
    with_resistance = HullManoeuvringForce(hull.coefficients, hull.length, hull.draught, hull.x_g, hull.rho,
                                           include_resistance=True)
    resistance = with_resistance.force(state, 0.0)[0]

    def surplus(n: float) -> float:
        propeller.revolutions = n
        return resistance + propeller.force(state, 0.0)[0] + rudder.force(state, 0.0)[0]

    if speed <= 0.0 or surplus(bracket[1]) <= 0.0:
        raise ValueError(f"no self-propulsion point at {speed:.3f} m/s within {bracket} rps")
    revolutions = float(brentq(surplus, *bracket, xtol=1e-12))
    propeller.revolutions = revolutions
    return revolutions


def manoeuvring_forces(ship: Ship, speed: float, free_surge: bool, actuator: RudderActuator | None = None
                       ) -> ManoeuvringForces:
    """The hull, propeller and rudder force models of the ship file's ``manoeuvring`` block at ``speed``."""
    mmg = ship.manoeuvring
    if mmg is None:
        raise ValueError(f"ship '{ship.name}' has no manoeuvring block: the 5dof and 6dof models need one")
    x_g = ship.midship_to_g
    hull = HullManoeuvringForce(mmg.hull, ship.length, ship.draught, x_g, ship.rho,
                                lateral_force_height=mmg.lateral_force_height, include_resistance=free_surge)
    g = ship.centre_of_gravity
    positions = [(p.x - g[0], p.y - g[1], p.z - g[2]) for p in ship.propellers]
    propeller = PropellerForce(mmg.propeller, ship.length, x_g, ship.rho, positions=positions)
    actuator = actuator or RudderActuator(mmg.max_rudder_angle, mmg.max_rudder_rate)
    rudder = RudderForce(mmg.rudder, actuator, propeller, ship.length, x_g, ship.rho,
                         hull_force_height=mmg.lateral_force_height)
    if mmg.revolutions is not None:
        propeller.revolutions = revolutions = mmg.revolutions
    elif speed <= 0.0:
        revolutions = 0.0  # at rest the screws stand still: no slipstream over the rudder
    else:
        revolutions = self_propulsion_revolutions(hull, propeller, rudder, speed)
    return ManoeuvringForces(hull, propeller, rudder, revolutions)


def zero_speed_retardation(strip: StripTheory) -> RetardationFunctions:
    """Retardation functions and A∞ from the zero-speed strip-theory coefficients (a Kramers-Kronig pair).

    The forward-speed terms of Salvesen, Tuck & Faltinsen enter :class:`MemoryForce` as the Munk moments of the
    radiated fluid's momentum (``forward_speed``), not as kernels: their ``U/ω²`` parts have none.
    """
    added_mass, damping = strip.coefficients(strip.omega, 0.0)
    return retardation_functions(strip.omega, added_mass, damping)


def wave_frequency_corner(source: StripTheory | HydrodynamicDatabase) -> float:
    """Corner of the wave-frequency filter of the speed moments: :data:`WAVE_FREQUENCY_CORNER_FRACTION` of the
    lowest tabulated frequency of strip theory or of a database (below the grid the coefficients, and the linear
    method, are undefined)."""
    return WAVE_FREQUENCY_CORNER_FRACTION * float(source.omega[0])


_MANOEUVRING_BLOCK = np.ix_([1, 5], [1, 5])
"""Sway and yaw: the DOFs whose zero-frequency added mass is the manoeuvring model's."""


def roll_natural_frequency(ship: Ship, roll_inertia: float, equilibrium: Equilibrium,
                           hydrostatics: HydrostaticModel | None = None) -> float:
    """``ω_φ = sqrt(m g GM / (I44 + A44))`` with GM from the pressure-integrated restoring moment (of
    ``hydrostatics``, the ship's calm-water model, built here when not given)."""
    gm = (hydrostatics or HydrostaticModel(ship)).metacentric_height(equilibrium)
    if gm <= 0:
        raise ValueError(f"ship '{ship.name}' has GM {gm:.3f} m <= 0: no roll natural frequency for its roll damping")
    return float(np.sqrt(ship.mass.mass * ship.gravity * gm / roll_inertia))


def roll_damping_force(ship: Ship, equilibrium: Equilibrium, speed: float, roll_inertia: float,
                       hydrostatics: HydrostaticModel | None = None) -> RollDampingForce:
    """The viscous roll damping force model of the ship's roll-damping specification at ``speed``, with the roll
    natural frequency (:func:`roll_natural_frequency`) for the modes that need it."""
    if ship.roll_damping is None:
        raise ValueError(f"ship '{ship.name}' has no roll damping specification")
    return roll_damping_from_specification(
        ship.roll_damping, ship, speed=speed, roll_inertia=roll_inertia,
        roll_frequency=lambda: roll_natural_frequency(ship, roll_inertia, equilibrium, hydrostatics))


DRIFT_FREQUENCIES = 16
"""Frequencies of an irregular sea's drift table, uniform over the components' range."""

DRIFT_SPEED_FRACTIONS = (0.25, 0.5, 0.75, 1.0)
"""The speeds of a free-surge model's drift table, as fractions of the run's speed (a ship slows down in waves)."""


def drift_frequencies(waves) -> np.ndarray:
    """The wave frequencies of the drift table of a sea: a regular wave's own, or :data:`DRIFT_FREQUENCIES` over the
    range of an irregular sea's components."""
    omega = np.unique(np.asarray(waves.omega, float))
    if omega.size <= 2:
        return omega
    return np.linspace(omega[0], omega[-1], min(DRIFT_FREQUENCIES, omega.size))


def drift_speeds(speed: float, free_surge: bool) -> np.ndarray:
    """The speeds of the drift table: the run's (surge held), or :data:`DRIFT_SPEED_FRACTIONS` of it (free surge)."""
    if not free_surge or speed <= 0.0:
        return np.array([float(speed)])
    return float(speed) * np.asarray(DRIFT_SPEED_FRACTIONS)


def linearised_damping(models: list[ForceModel], equilibrium: Equilibrium, speed: float,
                       memory: MemoryForce | None = None, step: float = 1e-4) -> np.ndarray:
    """(6, 6) ``−∂F/∂ν`` of the memoryless velocity-dependent force models (viscous roll damping, manoeuvring hull,
    rudder and propeller forces) on the straight course at ``speed``, by central differences; with the run's memory
    force, its yaw speed moment's zero-frequency part ``+U A(0)_2·`` that the manoeuvring derivatives hold
    (:class:`MemoryForce`), which strip theory's ``U``-terms of the linear method count again. This is the linear
    part of the time domain that the frequency domain's motion (:mod:`.wave_drift`) must share."""
    kinds = (RollDampingForce, HullManoeuvringForce, RudderForce, PropellerForce)
    chosen = [m for m in models if isinstance(m, kinds)]
    base = initial_state(equilibrium, speed=speed)
    damping = np.zeros((6, 6))
    for j in range(6):
        loads = []
        for sign in (1.0, -1.0):
            state = base.copy()
            state[VELOCITY + j] += sign * step
            loads.append(sum((copy.deepcopy(m).force(state, 0.0) for m in chosen), np.zeros(6)))
        damping[:, j] = -(loads[0] - loads[1]) / (2.0 * step)
    damping[0, :] = damping[:, 0] = 0.0  # surge is held in the frequency domain
    if memory is not None and memory.forward_speed:
        a0 = memory.zero_frequency_added_mass
        damping[5, 1:] += -memory.forward_speed * a0[1, 1:]
    return damping


def build_model(ship: Ship, waves, speed: float, dt: float, model: str = "3dof", options: ModelOptions | None = None,
                extra_models: list[ForceModel] = (), equilibrium: Equilibrium | None = None,
                cache_dir: str | Path | None = None) -> WaveInducedModel:
    """Force models and mass matrix of one of :data:`MODELS` for one run (fixed step ``dt``); ``cache_dir``: the
    strip-theory section tables' disk cache (``None``: none)."""
    if model not in MODELS:
        raise ValueError(f"model must be one of {', '.join(MODELS)}, found '{model}'")
    definition = MODELS[model]
    return build_wave_induced_model(ship, waves, speed, dt, definition.blocked_dofs, options, extra_models,
                                    equilibrium, manoeuvring=definition.manoeuvring,
                                    free_surge=definition.free_surge, cache_dir=cache_dir)


def build_wave_induced_model(ship: Ship, waves, speed: float, dt: float, blocked_dofs: list[int],
                             options: ModelOptions | None = None, extra_models: list[ForceModel] = (),
                             equilibrium: Equilibrium | None = None, manoeuvring: bool = False,
                             free_surge: bool = False, cache_dir: str | Path | None = None) -> WaveInducedModel:
    """Force models and mass matrix for one run (fixed step ``dt``) with any DOFs held.

    ``manoeuvring`` adds the MMG hull and rudder forces (and, with ``free_surge``, the resistance and the
    propeller); see the module docstring for the added mass and the steady speed terms. ``cache_dir`` is the
    disk cache of the strip-theory section tables and of a computed panel database (``None``: none).
    """
    options = options or ModelOptions()
    surface = WettedSurfaceIntegrator(ship.body_mesh())
    hydrostatics = HydrostaticModel(ship, integrator=surface)
    eq = equilibrium or hydrostatics.equilibrium()
    models: list[ForceModel] = [FroudeKrylovRestoring(surface, waves, ship.rho),
                                Gravity(ship.mass.mass, ship.gravity)]
    mass = ship.mass.mass_matrix()
    strip = retardation = database = None
    if options.radiation or options.diffraction:
        database = radiation_database(ship, eq, cache_dir)
        if database is None:
            strip = StripTheory(ship, equilibrium=eq, cache_dir=cache_dir)
    if options.radiation:
        retardation = zero_speed_retardation(strip) if database is None else database_retardation(database)
        memory = MemoryForce(retardation, dt, forward_speed=speed, equilibrium_pitch=eq.pitch,
                             corner=wave_frequency_corner(strip if database is None else database),
                             memory=ship.radiation.memory, fit_error=ship.radiation.memory_fit_error)
        models.append(memory)
        mass = mass + retardation.added_mass_infinity
    transfer = None
    if options.diffraction:
        transfer = DatabaseDiffractionTransfer(database) if database is not None else ship_diffraction_transfer(strip)
        if waves.n_components:
            models.append(DiffractionForce(transfer, waves))
    if options.roll_damping and ship.roll_damping is not None:
        roll_inertia = mass[3, 3]  # rigid body plus A44∞ when radiation is on
        models.append(roll_damping_force(ship, eq, speed, roll_inertia, hydrostatics))
    mmg = None
    if manoeuvring:
        mmg = manoeuvring_forces(ship, speed, free_surge)
        models += [mmg.hull, mmg.rudder] + ([mmg.propeller] if free_surge else [])
        hull_added = mmg.hull.added_mass_matrix()
        if options.radiation:
            # Zero frequency: the MMG added masses; above it, strip theory's A(ω) − A(0) (module docstring).
            mass[0, 0] += hull_added[0, 0]
            mass[_MANOEUVRING_BLOCK] += (hull_added[_MANOEUVRING_BLOCK]
                                         - memory.zero_frequency_added_mass[_MANOEUVRING_BLOCK])
        else:
            mass = mass + hull_added
    drift_model = drift = None
    if options.wave_drift and ship.wave_drift != "none":
        if wave_drift_needs_haskind(ship.wave_drift, ship.diffraction_method, ship.radiation.source):
            raise ValueError(f"wave drift {ship.wave_drift} needs diffraction 'haskind' (it integrates the sections' "
                             f"own diffraction flows), found {ship.diffraction_method!r}")
        free = tuple(d for d in FREQUENCY_RESPONSE_DOFS["5dof" if manoeuvring else "3dof"] if d not in blocked_dofs)
        drift_model = _drift_model(ship, eq, speed, dt, free, models, mass, strip, database, retardation,
                                   memory if options.radiation else None, transfer, cache_dir)
        if waves.n_components:
            drift = drift_table(drift_model, drift_frequencies(waves), drift_speeds(speed, free_surge),
                                cache_dir=cache_dir)
    models.extend(extra_models)
    if drift is not None:
        models.append(WaveDriftForce(drift, waves))
    dynamics = ShipDynamics(mass, ship.mass.mass, ship.mass.mass_matrix()[3:, 3:], models, blocked_dofs=blocked_dofs)
    return WaveInducedModel(dynamics, eq, strip, retardation, mmg, database=database, drift=drift,
                            drift_model=drift_model)


def _drift_model(ship: Ship, equilibrium: Equilibrium, speed: float, dt: float, free_dofs: tuple[int, ...],
                 models: list[ForceModel], mass: np.ndarray, strip: StripTheory | None,
                 database: HydrodynamicDatabase | None, retardation: RetardationFunctions | None,
                 memory: MemoryForce | None, transfer, cache_dir: str | Path | None) -> DriftModel:
    """What the drift table needs of a run's model (:class:`.wave_drift.DriftModel`): its wave-load force models
    (with the diffraction force even where the run's sea is calm: a table built for another sea needs it), the
    added mass of its mass matrix, and the linearised roll damping and manoeuvring forces."""
    added_mass = mass - ship.mass.mass_matrix()
    a_inf = retardation.added_mass_infinity if retardation is not None else np.zeros((6, 6))
    wave_models = wave_load_models(models)
    if transfer is not None and not any(isinstance(m, DiffractionForce) for m in wave_models):
        wave_models.append(DiffractionForce(transfer, WaveField.calm(g=ship.gravity)))
    return DriftModel(ship, equilibrium, speed, dt, free_dofs,
                      strip or StripTheory(ship, equilibrium=equilibrium, cache_dir=cache_dir), database,
                      wave_models, added_mass, added_mass - a_inf,
                      linearised_damping(models, equilibrium, speed, memory), ship.wave_drift, transfer)
