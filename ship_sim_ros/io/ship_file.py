"""Ship definition files (YAML), validated on load into :class:`ship_sim_ros.physics.vessel.ship.Ship`.

Layout (every length in m, hull frame: x from the AP, z from the keel)::

    name: box_barge
    water_density_kg_m3: 1025          # optional, default sea water
    principal_particulars: {length_m, breadth_m, draught_m, depth_m}
    mass:
      displacement_t: 3075             # or mass_kg
      lcg_m: 50.0                      # from the AP
      tcg_m: 0.0                       # optional, + to port
      kg_m: 3.0
      radii_of_gyration_m: {roll: 3.5, pitch: 25.0, yaw: 25.0}
    hull:
      generator: box | wigley | offsets | parametric
      sections: 41                     # optional
      ...                              # generator-specific keys, see _build_hull
    appendages:                        # optional
      rudders: [{span_m, chord_m, x_m, y_m, z_m}]
      propellers: [{diameter_m, x_m, y_m, z_m}]
      bilge_keels: [{length_m, breadth_m, x_start_m}]
    roll_damping:                      # optional, viscous roll damping in the time domain
      mode: ikeda_equivalent | ikeda_quadratic | coefficients | critical_fraction
      amplitude_range_deg: [2, 25]     # ikeda_quadratic: the fit range
      b1_Nms_per_rad: ..., b2_Nms2_per_rad2: ...   # coefficients (linear and quadratic, from a decay test)
      fraction: 0.1                    # critical_fraction: B44 = 2 fraction sqrt(C44 (I44 + A44))
    manoeuvring:                       # optional, the MMG model of the 5dof and 6dof models (see _read_manoeuvring)
      source: "Yasukawa & Yoshimura (2015)"
      hull: {coefficients: {R0, X_vv, ..., m_x, m_y, J_z}}   # captive data, MMG non-dimensional, or
      hull: {kijima: {resistance_R0: 0.013}}                  # Kijima et al. (1990) regression
      lateral_force_height_m: -2.0     # optional, z of the lateral hull force above G (default: half draught)
      propeller: {k0, k1, k2, thrust_deduction, wake_fraction, x_P, revolutions_rps (optional), ...}
      rudder: {epsilon, kappa, gamma_plus, gamma_minus, l_R, t_R, a_H, x_H, lift_gradient (optional),
               max_angle_deg, max_rate_deg_s}
    sections: lewis | close_fit        # optional, strip theory's sections (default lewis: B, T, σ only)
    diffraction: relative_motion | haskind  # optional, strip theory's diffraction (default: the thesis's)
    wave_drift: none | near_field | far_field | hybrid  # optional, the mean wave loads the time domain adds
                                       # (physics.dynamics.wave_drift; default none: the thesis's model)
    radiation:                         # optional, the source of the radiation and diffraction coefficients
      source: strip_theory | capytaine | file   # default strip_theory; capytaine needs the bem extra
      file: ships/box_barge.nc         # file: a Capytaine NetCDF database (relative to this file or config/)
      memory: convolution | state_space  # optional, the time domain's radiation memory (default convolution)
      memory_fit_error: 0.01           # optional, state_space: the stated fit error of A(ω), B(ω), in (0, 0.5]
    reference: {gm_m: 1.27, ...}       # optional published values, used by tests and reports
    notes: free text                   # optional

Keys and their plausible ranges (a value outside is a :class:`~ship_sim_ros.io.config.ConfigError` naming the
file and the key). They admit tank models (a 3 m Wigley hull) and the largest ships, and reject unit slips
(mm for m, t for kg) and values no ship could have; L, B, T, D are the principal particulars:

===============================  ================================================================================
key                              range, and why
===============================  ================================================================================
``water_density_kg_m3``          950..1250: warm fresh water (996 at 30 °C) to Dead Sea brine (1240)
``principal_particulars``        ``length_m`` 0.5..500 m (a tank model to the largest ship built, 458 m);
                                 ``breadth_m`` with 1 <= L/B <= 30; ``draught_m`` with 0.5 <= B/T <= 20 and
                                 T < D; ``depth_m`` <= L/2. Wider than any ship or model in the literature
``mass.displacement_t``          (or ``mass_kg``) within 10 % of the hull's displacement at ``draught_m`` (the
                                 ship floats near its design draught, which the MMG scales L·d assume)
``mass.lcg_m``                   0.3 L..0.7 L: G over the hull's middle, as LCB of every ship form is
``mass.tcg_m``                   within ±B/2, and listing the ship by no more than 15°: atan(TCG/GM) <= 15°
``mass.kg_m``                    > 0 and below the metacentre: GM = KB + BM − KG > 0 at ``draught_m``, upright
                                 (a negative GM lolls the ship, which no model here represents)
``mass.radii_of_gyration_m``     ``roll`` 0.2 B..0.6 B (0.35-0.45 B is usual), ``pitch`` and ``yaw``
                                 0.15 L..0.5 L (0.25 L is usual; L/2 puts all the mass at the ends)
``hull``                         ``sections`` 3..400; Wigley ``c1, c2, c3`` -1..2 (Journée's forms: 0..1);
                                 parametric exponents 0 < n <= 50; the hull built must have length L (±1 %)
                                 and a breadth no larger than B (+1 %). An ``offsets`` table is in the hull
                                 frame, so its stations must reach the AP (x = 0) and the FP (x = L), ±1 % of
                                 L, and may overhang them, the whole span at most 10 % longer than L (a
                                 transom aft of the AP, a bulb forward of the FP: the KCS table spans
                                 −6..237 m for Lpp 230 m). ``length_m`` stays the Lpp, which sets the
                                 Froude number and the MMG and non-dimensional scales
``appendages.rudders``           span and chord > 0, aspect ratio span/chord 0.5..6, total area 1/200..1/10 of
                                 L·T (rules ask about 1/60); centre x from −0.05 L (hung behind the transom) to
                                 L, |y| <= B/2, the blade from the keel line (less 5 % of the span) to the depth,
                                 its centre below the waterline (``draught_m``)
``appendages.propellers``        diameter > 0, hub x from −0.05 L to L, the disc inside ±B/2 and below the
                                 depth, the hub below the waterline, and the disc reaching below the keel line
                                 by no more than 5 % of the diameter (:data:`KEEL_LINE_TOLERANCE`): real
                                 propellers keep a tip clearance above the baseline
``appendages.bilge_keels``       length > 0 and ending within L, breadth 0 < b <= 0.05 B (real ones are
                                 1-3 % of B), start 0..L
``manoeuvring.hull``             captive coefficients within ±10 (Y&Y 2015's largest is 1.6), R0, m_x, m_y and
                                 J_z >= 0; Kijima ``resistance_R0`` 0..0.2
``manoeuvring.lateral_force_height_m``  between the keel and the waterline: −KG..T − KG
``manoeuvring.propeller``        K_T(J) = k0 + k1 J + k2 J², 0 < k0 <= 1, k1 and k2 within ±1;
                                 ``thrust_deduction`` 0..0.5 and ``wake_fraction`` 0..0.7 (full single-screw
                                 ships reach about 0.5); ``x_P`` −0.55..0.5; ``revolutions_rps`` 0 < n <= 100
                                 (full scale 1-3, models 10-30); C1, C2 0..10; ``exponential_coefficient`` 0..20
``manoeuvring.rudder``           ``lift_gradient`` 0 < f_α <= 2π (thin-aerofoil limit), ``epsilon`` 0 < ε <= 3,
                                 ``kappa``, ``gamma_plus``, ``gamma_minus`` 0..2, ``l_R`` −2..2, ``t_R`` 0..1,
                                 ``a_H`` 0..1.5, ``x_H`` −1..1, ``max_angle_deg`` 0 < δ <= 90,
                                 ``max_rate_deg_s`` 0 < rate <= 60 (Froude-scaled models turn 5-20 °/s)
``radiation.memory_fit_error``   0 < ε <= 0.5: the relative error of the state-space memory's fit of A(ω) and
                                 B(ω); above half the fit no longer describes them
===============================  ================================================================================
"""

from __future__ import annotations

import math
from pathlib import Path

from ..physics.common.constants import GRAVITY, RHO_SEAWATER
from ..physics.geometry.hull import (
    WIGLEY_FORMS,
    Hull,
    ParametricHullParameters,
    box_hull,
    offsets_hull,
    parametric_hull,
    read_offsets_csv,
    wigley_hull,
)
from ..physics.manoeuvring.hull_forces import kijima_hull_coefficients
from ..physics.manoeuvring.rudder import fujii_lift_gradient
from ..physics.vessel.hydrostatics import upright_hydrostatics
from ..physics.vessel.manoeuvring_data import MMGHullCoefficients, PropellerParameters, RudderParameters
from ..physics.vessel.ship import (
    DEFAULT_MEMORY_FIT_ERROR,
    DIFFRACTION_METHODS,
    RADIATION_MEMORY_MODELS,
    RADIATION_SOURCES,
    ROLL_DAMPING_MODES,
    SECTION_MAPPINGS,
    WAVE_DRIFT_METHODS,
    BilgeKeel,
    ManoeuvringParameters,
    MassProperties,
    Propeller,
    RadiationSpecification,
    RollDampingSpecification,
    Rudder,
    Ship,
    wave_drift_needs_haskind,
)
from .config import ConfigError, ConfigNode, load_yaml, resolve_config_path

__all__ = ["load_ship", "HULL_GENERATORS"]

HULL_GENERATORS = ("box", "wigley", "offsets", "parametric")

# Plausible ranges; the module docstring gives the reasons.
WATER_DENSITY_RANGE = (950.0, 1250.0)
"""Water density [kg/m³]: warm fresh water to Dead Sea brine."""
LENGTH_RANGE_M = (0.5, 500.0)
"""Ship length [m]: a tank model to the largest ship built."""
MAX_LENGTH_BREADTH = 30.0
"""The largest L/B (the smallest is 1)."""
BREADTH_DRAUGHT_RANGE = (0.5, 20.0)
"""B/T from a deep narrow model to a shallow barge."""
DISPLACEMENT_TOLERANCE = 0.10
"""How far the mass may differ from the hull's displacement at ``draught_m`` (a fraction of it)."""
LCG_RANGE = (0.3, 0.7)
"""LCG from the AP, in units of L."""
MAX_LIST_DEG = 15.0
"""The largest static list atan(TCG/GM) a TCG may give [deg]."""
ROLL_RADIUS_RANGE = (0.2, 0.6)
"""The roll radius of gyration, in units of B."""
PITCH_YAW_RADIUS_RANGE = (0.15, 0.5)
"""The pitch and yaw radii of gyration, in units of L."""
LENGTH_TOLERANCE = 0.01
"""How far the generated hull's length may differ from L, and its breadth exceed B (a fraction)."""
MAX_OFFSETS_OVERHANG = 0.10
"""How much longer than L the span of an offsets table's stations may be, overhangs aft and forward of the
perpendiculars together (a fraction of L)."""
AFT_OVERHANG = 0.05
"""How far aft of the AP a rudder or propeller may lie, in units of L (behind a transom)."""
KEEL_LINE_TOLERANCE = 0.05
"""How far a rudder blade (in units of its span) or a propeller disc (of its diameter) may reach below the keel."""
RUDDER_ASPECT_RANGE = (0.5, 6.0)
"""Rudder aspect ratio span/chord."""
RUDDER_AREA_RANGE = (1.0 / 200.0, 1.0 / 10.0)
"""Total rudder area in units of L·T."""
MAX_BILGE_KEEL_BREADTH = 0.05
"""Bilge keel breadth, in units of B."""
MAX_HULL_COEFFICIENT = 10.0
"""The largest magnitude of a non-dimensional MMG hull coefficient."""
MAX_HULL_EXPONENT = 50.0
"""The largest exponent of the parametric hull's waterline and sections (50 is already a box)."""


class _Envelope:
    """The hull envelope L × B × D (x from the AP, y to port, z from the keel) that appendages must keep to."""

    def __init__(self, length: float, breadth: float, draught: float, depth: float) -> None:
        self.length, self.breadth, self.draught, self.depth = length, breadth, draught, depth

    def _check_x(self, node: ConfigNode, x: float) -> None:
        low = -AFT_OVERHANG * self.length
        node.check(low <= x <= self.length, "x_m", f"a position along the hull, {low:g}..{self.length:g} m from the "
                   "AP", x)

    def check_rudder(self, node: ConfigNode, rudder: Rudder) -> None:
        """Aspect ratio, and the blade inside the envelope with its centre of area under water."""
        aspect = rudder.span / rudder.chord
        node.check(RUDDER_ASPECT_RANGE[0] <= aspect <= RUDDER_ASPECT_RANGE[1], "span_m",
                   f"an aspect ratio span/chord of {RUDDER_ASPECT_RANGE[0]:g}..{RUDDER_ASPECT_RANGE[1]:g} "
                   f"(chord {rudder.chord:g} m)", rudder.span)
        self._check_x(node, rudder.x)
        half = 0.5 * self.breadth
        node.check(abs(rudder.y) <= half, "y_m", f"a position within the breadth, |y| <= {half:g} m", rudder.y)
        low = 0.5 * rudder.span - KEEL_LINE_TOLERANCE * rudder.span
        high = min(self.depth - 0.5 * rudder.span, self.draught)
        node.check(low <= rudder.z <= high, "z_m",
                   f"a blade centre {low:.4g}..{high:.4g} m above the keel (the blade of span {rudder.span:g} m above "
                   f"the keel line, less {KEEL_LINE_TOLERANCE:.0%} of it, below the depth, its centre under the "
                   "waterline)", rudder.z)

    def check_propeller(self, node: ConfigNode, propeller: Propeller) -> None:
        """The disc inside the envelope (to the keel line, less the tolerance), its hub under water."""
        radius = 0.5 * propeller.diameter
        self._check_x(node, propeller.x)
        half = 0.5 * self.breadth - radius
        node.check(abs(propeller.y) <= half, "y_m",
                   f"a disc within the breadth, |y| <= B/2 - D/2 = {half:g} m", propeller.y)
        low = radius - KEEL_LINE_TOLERANCE * propeller.diameter
        high = min(self.depth - radius, self.draught)
        node.check(low <= propeller.z <= high, "z_m",
                   f"a hub {low:.4g}..{high:.4g} m above the keel (the disc of diameter {propeller.diameter:g} m "
                   f"reaching at most {KEEL_LINE_TOLERANCE:.0%} of it below the keel line, below the depth, the hub "
                   "under the waterline)", propeller.z)


def _check_floating(node: ConfigNode, mass_key: str, hull: Hull, *, mass: float, tcg: float, kg: float, rho: float,
                    draught: float) -> None:
    """The mass floats the hull near ``draught``, upright stable (GM > 0) and with a small list.

    Hydrostatics of the hull upright at the design draught (:func:`upright_hydrostatics`): the displacement
    ``ρ ∇(T)`` within :data:`DISPLACEMENT_TOLERANCE` of the mass, ``GM = KB + BM − KG > 0``, and the list of the
    TCG, ``atan(TCG/GM)``, at most :data:`MAX_LIST_DEG`.
    """
    upright = upright_hydrostatics(hull, draught, rho, kg)
    displaced = upright.displacement_t * 1000.0
    scale = 1e-3 if mass_key == "displacement_t" else 1.0
    node.check(math.isfinite(displaced) and abs(mass - displaced) <= DISPLACEMENT_TOLERANCE * displaced, mass_key,
               f"a mass within {DISPLACEMENT_TOLERANCE:.0%} of the hull's displacement at draught_m "
               f"({displaced * scale:.6g})", mass * scale)
    gm = upright.GMt_m
    node.check(gm > 0.0, "kg_m", f"a KG below the metacentre, KM = KB + BM = {upright.KB_m + upright.BMt_m:.4g} m "
               "at draught_m (GM > 0)", kg)
    largest = gm * math.tan(math.radians(MAX_LIST_DEG))
    node.check(abs(tcg) <= largest, "tcg_m",
               f"a TCG listing the ship by at most {MAX_LIST_DEG:g} deg, |TCG| <= GM tan {MAX_LIST_DEG:g} deg = "
               f"{largest:.4g} m", tcg)


def _read_roll_damping(node: ConfigNode) -> RollDampingSpecification:
    """The validated ``roll_damping`` block as the typed specification (amplitudes from degrees to radians)."""
    mode = node.string("mode", choices=ROLL_DAMPING_MODES)
    if mode == "ikeda_quadratic":
        values = node.sequence("amplitude_range_deg", [2.0, 25.0])
        numbers = len(values) == 2 and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values)
        if not (numbers and 0 < values[0] < values[1] < 90):
            raise node.error("amplitude_range_deg", "[low, high] in degrees with 0 < low < high < 90", values)
        spec = RollDampingSpecification(mode, amplitude_range=(math.radians(float(values[0])),
                                                               math.radians(float(values[1]))))
    elif mode == "coefficients":
        spec = RollDampingSpecification(mode, b1=node.number("b1_Nms_per_rad", minimum=0.0),
                                        b2=node.number("b2_Nms2_per_rad2", 0.0, minimum=0.0))
    elif mode == "critical_fraction":
        spec = RollDampingSpecification(mode, fraction=node.number("fraction", 0.1, minimum=0.0, maximum=1.0))
    else:
        spec = RollDampingSpecification(mode)
    node.finish()
    return spec


MMG_HULL_KEYS = tuple(MMGHullCoefficients.__dataclass_fields__)
NON_NEGATIVE_HULL_KEYS = ("R0", "m_x", "m_y", "J_z")
"""The MMG hull coefficients that cannot be negative: the resistance and the added masses."""


def _same_for_all(node: ConfigNode, key: str, items: list, attribute: str) -> float:
    values = {getattr(item, attribute) for item in items}
    if len(values) != 1:
        raise node.error(key, f"appendages with one common {attribute} (the MMG data is shared)", sorted(values))
    return values.pop()


def _read_manoeuvring(node: ConfigNode, *, length: float, breadth: float, draught: float, mass: MassProperties,
                      rho: float, rudders: list[Rudder], propellers: list[Propeller]) -> ManoeuvringParameters:
    """The validated ``manoeuvring`` block: MMG hull, propeller and rudder data (Yasukawa & Yoshimura 2015).

    Geometry comes from ``appendages``: the rudder area A_R = span x chord, the span H_R, x'_R = (x − L/2)/L,
    the rudder height above G and the lateral offsets of twin rudders; the propeller diameter. The
    non-dimensional coefficients follow Y&Y's MMG frame and scales (``physics.manoeuvring``).
    """
    source = node.string("source", "")
    if not rudders:
        raise node.error("rudders", "at least one rudder under appendages.rudders (the MMG rudder model needs it)",
                         "none")
    if not propellers:
        raise node.error("propellers", "at least one propeller under appendages.propellers", "none")
    hull_node = node.mapping("hull")
    kind = hull_node.exactly_one("coefficients", "kijima")
    if kind == "coefficients":
        coefficients_node = hull_node.mapping("coefficients")
        values = {key: coefficients_node.number(key, minimum=0.0 if key in NON_NEGATIVE_HULL_KEYS
                                                else -MAX_HULL_COEFFICIENT, maximum=MAX_HULL_COEFFICIENT)
                  for key in MMG_HULL_KEYS if coefficients_node.has(key)}
        coefficients_node.finish()
        hull = MMGHullCoefficients(**values)
    else:
        kijima = hull_node.mapping("kijima")
        volume = mass.mass / rho
        block = volume / (length * breadth * draught)
        hull = kijima_hull_coefficients(length, breadth, draught, block, volume,
                                        resistance=kijima.number("resistance_R0", minimum=0.0, maximum=0.2))
        kijima.finish()
    hull_node.finish()
    lateral_height = node.number("lateral_force_height_m", 0.5 * draught - mass.kg, minimum=-mass.kg,
                                 maximum=draught - mass.kg)

    prop = node.mapping("propeller")
    diameter = _same_for_all(node, "propeller", propellers, "diameter")
    revolutions = prop.number("revolutions_rps", None, positive=True, maximum=100.0) \
        if prop.has("revolutions_rps") else None
    propeller = PropellerParameters(
        diameter=diameter, k0=prop.number("k0", positive=True, maximum=1.0),
        k1=prop.number("k1", minimum=-1.0, maximum=1.0), k2=prop.number("k2", minimum=-1.0, maximum=1.0),
        thrust_deduction=prop.number("thrust_deduction", minimum=0.0, maximum=0.5),
        wake_fraction=prop.number("wake_fraction", minimum=0.0, maximum=0.7),
        x_P=prop.number("x_P", (propellers[0].x - 0.5 * length) / length, minimum=-0.5 - AFT_OVERHANG, maximum=0.5),
        wake_model=prop.string("wake_model", "mmg", choices=("mmg", "exponential")),
        C1=prop.number("C1", 2.0, minimum=0.0, maximum=10.0),
        C2_plus=prop.number("C2_plus", 1.6, minimum=0.0, maximum=10.0),
        C2_minus=prop.number("C2_minus", 1.1, minimum=0.0, maximum=10.0),
        exponential_coefficient=prop.number("exponential_coefficient", 4.0, minimum=0.0, maximum=20.0))
    prop.finish()

    rud = node.mapping("rudder")
    span = _same_for_all(node, "rudder", rudders, "span")
    chord = _same_for_all(node, "rudder", rudders, "chord")
    x_rudder = _same_for_all(node, "rudder", rudders, "x")
    z_rudder = _same_for_all(node, "rudder", rudders, "z")
    rudder = RudderParameters(
        area=span * chord, span=span, x_R=(x_rudder - 0.5 * length) / length,
        lift_gradient=rud.number("lift_gradient", fujii_lift_gradient(span / chord), positive=True,
                                 maximum=2.0 * math.pi),
        epsilon=rud.number("epsilon", positive=True, maximum=3.0), kappa=rud.number("kappa", minimum=0.0, maximum=2.0),
        gamma_plus=rud.number("gamma_plus", minimum=0.0, maximum=2.0),
        gamma_minus=rud.number("gamma_minus", minimum=0.0, maximum=2.0),
        l_R=rud.number("l_R", minimum=-2.0, maximum=2.0), t_R=rud.number("t_R", minimum=0.0, maximum=1.0),
        a_H=rud.number("a_H", minimum=0.0, maximum=1.5),
        x_H=rud.number("x_H", minimum=-1.0, maximum=1.0), height=z_rudder - mass.kg,
        lateral_offsets=tuple(r.y - mass.tcg for r in rudders))
    max_angle = math.radians(rud.number("max_angle_deg", 35.0, positive=True, maximum=90.0))
    max_rate = math.radians(rud.number("max_rate_deg_s", 2.32, positive=True, maximum=60.0))
    rud.finish()
    node.finish()
    return ManoeuvringParameters(hull=hull, propeller=propeller, rudder=rudder, revolutions=revolutions,
                                 max_rudder_angle=max_angle, max_rudder_rate=max_rate,
                                 lateral_force_height=lateral_height, source=source)


def _read_radiation(node: ConfigNode, path: Path) -> RadiationSpecification:
    """The ``radiation`` block: the source, and for ``file`` the Capytaine NetCDF database, read here."""
    source = node.string("source", "strip_theory", choices=RADIATION_SOURCES)
    file_value = node.string("file") if source == "file" else None
    memory = node.string("memory", "convolution", choices=RADIATION_MEMORY_MODELS)
    fit_error = node.number("memory_fit_error", DEFAULT_MEMORY_FIT_ERROR, positive=True, maximum=0.5)
    node.finish()
    if source == "capytaine":
        from ..physics.hydrodynamics.panel_method import require_capytaine

        try:
            require_capytaine()
        except RuntimeError as exc:
            raise node.error("source", "an installed Capytaine for the capytaine source", str(exc)) from None
    database = None
    if source == "file":
        from .bem_database import read_bem_database

        database_path = resolve_config_path(file_value, path)
        if not database_path.is_file():
            raise node.error("file", "the path of an existing Capytaine NetCDF database", file_value)
        database = read_bem_database(database_path)
    return RadiationSpecification(source, file_value, database, memory, fit_error)


def _check_offsets_span(node: ConfigNode, hull: Hull, length: float) -> None:
    """An offsets table's stations reach the AP (x = 0) and the FP (x = ``length``), each within
    :data:`LENGTH_TOLERANCE` of L, and overhang them by at most :data:`MAX_OFFSETS_OVERHANG` of L in all."""
    aft, fore = float(hull.stations[0]), float(hull.stations[-1])
    slack = LENGTH_TOLERANCE * length
    found = f"<stations from x = {aft:.6g} to {fore:.6g} m>"
    node.check(aft <= slack and fore >= length - slack, "file",
               f"offsets reaching the AP (x = 0) and the FP (x = length_m = {length:g} m), ±{LENGTH_TOLERANCE:.0%} "
               "of length_m (x is measured forward from the AP)", found)
    longest = (1.0 + MAX_OFFSETS_OVERHANG) * length
    node.check(hull.length <= longest, "file",
               f"offsets spanning at most {1.0 + MAX_OFFSETS_OVERHANG:g} length_m = {longest:g} m (overhangs beyond "
               "the perpendiculars included)", f"<stations spanning {hull.length:.6g} m, x = {aft:.6g}..{fore:.6g}>")


def _build_hull(node: ConfigNode, length: float, breadth: float, draught: float, depth: float) -> Hull:
    generator = node.string("generator", choices=HULL_GENERATORS)
    sections = node.integer("sections", 41, minimum=3, maximum=400)
    if generator == "box":
        hull = box_hull(length, breadth, depth, n_sections=sections)
    elif generator == "wigley":
        form = node.integer("journee_form", 0, minimum=0, maximum=4)
        coefficients = WIGLEY_FORMS[form] if form else {}
        c1 = node.number("c1", coefficients.get("c1", 0.0), minimum=-1.0, maximum=2.0)
        c2 = node.number("c2", coefficients.get("c2", 0.0), minimum=-1.0, maximum=2.0)
        c3 = node.number("c3", coefficients.get("c3", 0.0), minimum=-1.0, maximum=2.0)
        hull = wigley_hull(length, breadth, draught, depth, c1, c2, c3, n_sections=sections,
                           n_points=node.integer("points", 16, minimum=4, maximum=200))
    elif generator == "offsets":
        value = node.string("file")
        path = resolve_config_path(value, node.file)
        points = node.integer("points", 24, minimum=4, maximum=400)
        try:
            stations, ys, zs = read_offsets_csv(path)
            hull = offsets_hull(stations, ys, zs, n_points=points)
        except (OSError, ValueError) as exc:
            raise node.error("file", "a readable offsets CSV (columns x_m, z_m, half_breadth_m)",
                             f"<{exc}>") from None
    else:
        defaults = ParametricHullParameters(length, breadth, draught, depth)
        params = ParametricHullParameters(
            length=length, breadth=breadth, draught=draught, depth=depth,
            run_end=node.number("run_end", defaults.run_end, minimum=0.01, maximum=0.99),
            entrance_start=node.number("entrance_start", defaults.entrance_start, minimum=0.01, maximum=0.99),
            entrance_exponent=node.number("entrance_exponent", defaults.entrance_exponent, positive=True,
                                          maximum=MAX_HULL_EXPONENT),
            run_exponent=node.number("run_exponent", defaults.run_exponent, positive=True, maximum=MAX_HULL_EXPONENT),
            transom_fraction=node.number("transom_fraction", defaults.transom_fraction, minimum=0.0, maximum=1.0),
            transom_immersion=node.number("transom_immersion", defaults.transom_immersion, minimum=0.0,
                                          maximum=1.0),
            midship_exponent=node.number("midship_exponent", defaults.midship_exponent, minimum=1.0,
                                         maximum=MAX_HULL_EXPONENT),
            end_exponent=node.number("end_exponent", defaults.end_exponent, minimum=1.0, maximum=MAX_HULL_EXPONENT),
        )
        if params.run_end > params.entrance_start:
            raise node.error("run_end", f"a value <= entrance_start ({params.entrance_start})", params.run_end)
        hull = parametric_hull(params, n_sections=sections)
    node.finish()
    if generator == "offsets":
        _check_offsets_span(node, hull, length)
    else:
        node.check(abs(hull.length - length) <= LENGTH_TOLERANCE * length, "generator",
                   f"a hull of length_m {length:g} m (±{LENGTH_TOLERANCE:.0%})", f"<a hull {hull.length:.6g} m long>")
    node.check(hull.max_breadth <= (1.0 + LENGTH_TOLERANCE) * breadth, "generator",
               f"a hull no broader than breadth_m {breadth:g} m (+{LENGTH_TOLERANCE:.0%})",
               f"<a hull {hull.max_breadth:.6g} m broad>")
    return hull


def load_ship(path: str | Path) -> Ship:
    """Load and validate a ship file; errors are :class:`ConfigError` with one line naming file and key."""
    path = resolve_config_path(str(path))
    root = load_yaml(path)
    name = root.string("name")
    root.string("notes", "")
    rho = root.number("water_density_kg_m3", RHO_SEAWATER, minimum=WATER_DENSITY_RANGE[0],
                      maximum=WATER_DENSITY_RANGE[1])

    pp = root.mapping("principal_particulars")
    length = pp.number("length_m", positive=True, minimum=LENGTH_RANGE_M[0], maximum=LENGTH_RANGE_M[1])
    breadth = pp.number("breadth_m", positive=True)
    pp.check(1.0 <= length / breadth <= MAX_LENGTH_BREADTH, "breadth_m",
             f"a breadth with 1 <= L/B <= {MAX_LENGTH_BREADTH:g} (L = {length:g} m)", breadth)
    draught = pp.number("draught_m", positive=True)
    pp.check(BREADTH_DRAUGHT_RANGE[0] <= breadth / draught <= BREADTH_DRAUGHT_RANGE[1], "draught_m",
             f"a draught with {BREADTH_DRAUGHT_RANGE[0]:g} <= B/T <= {BREADTH_DRAUGHT_RANGE[1]:g} "
             f"(B = {breadth:g} m)", draught)
    depth = pp.number("depth_m", positive=True, maximum=0.5 * length)
    pp.finish()
    if draught >= depth:
        raise ConfigError(path, "principal_particulars.draught_m", f"a draught below the depth ({depth} m)",
                          draught)

    mass_node = root.mapping("mass")
    mass_key = mass_node.exactly_one("displacement_t", "mass_kg")
    mass = mass_node.number(mass_key, positive=True) * (1000.0 if mass_key == "displacement_t" else 1.0)
    lcg = mass_node.number("lcg_m", minimum=LCG_RANGE[0] * length, maximum=LCG_RANGE[1] * length)
    tcg = mass_node.number("tcg_m", 0.0, minimum=-0.5 * breadth, maximum=0.5 * breadth)
    kg = mass_node.number("kg_m", positive=True)
    radii = mass_node.mapping("radii_of_gyration_m")
    k = (radii.number("roll", minimum=ROLL_RADIUS_RANGE[0] * breadth, maximum=ROLL_RADIUS_RANGE[1] * breadth),
         radii.number("pitch", minimum=PITCH_YAW_RADIUS_RANGE[0] * length,
                      maximum=PITCH_YAW_RADIUS_RANGE[1] * length),
         radii.number("yaw", minimum=PITCH_YAW_RADIUS_RANGE[0] * length, maximum=PITCH_YAW_RADIUS_RANGE[1] * length))
    radii.finish()
    mass_node.finish()

    hull = _build_hull(root.mapping("hull"), length, breadth, draught, depth)
    _check_floating(mass_node, mass_key, hull, mass=mass, tcg=tcg, kg=kg, rho=rho, draught=draught)

    appendages = root.mapping("appendages", {})
    envelope = _Envelope(length, breadth, draught, depth)
    rudders = []
    for item in appendages.mappings("rudders"):
        rudders.append(Rudder(item.number("span_m", positive=True), item.number("chord_m", positive=True),
                              item.number("x_m"), item.number("y_m", 0.0), item.number("z_m")))
        envelope.check_rudder(item, rudders[-1])
        item.finish()
    area = sum(r.span * r.chord for r in rudders) / (length * draught)
    appendages.check(not rudders or RUDDER_AREA_RANGE[0] <= area <= RUDDER_AREA_RANGE[1], "rudders",
                     f"a total rudder area of {RUDDER_AREA_RANGE[0]:g}..{RUDDER_AREA_RANGE[1]:g} of L·T "
                     f"({length * draught:.4g} m²)", f"<{area:.3g} of L·T>")
    propellers = []
    for item in appendages.mappings("propellers"):
        propellers.append(Propeller(item.number("diameter_m", positive=True), item.number("x_m"),
                                    item.number("y_m", 0.0), item.number("z_m")))
        envelope.check_propeller(item, propellers[-1])
        item.finish()
    bilge_keels = []
    for item in appendages.mappings("bilge_keels"):
        bilge_keels.append(BilgeKeel(item.number("length_m", positive=True),
                                     item.number("breadth_m", positive=True, maximum=MAX_BILGE_KEEL_BREADTH * breadth),
                                     item.number("x_start_m", minimum=0.0, maximum=length)))
        keel = bilge_keels[-1]
        item.check(keel.x_start + keel.length <= length * (1.0 + LENGTH_TOLERANCE), "length_m",
                   f"a bilge keel ending within the hull length, x_start_m + length_m <= {length:g} m", keel.length)
        item.finish()
    appendages.finish()

    roll_damping = _read_roll_damping(root.mapping("roll_damping")) if root.has("roll_damping") else None
    mass_properties = MassProperties(mass, lcg, tcg, kg, k)
    manoeuvring = None
    if root.has("manoeuvring"):
        manoeuvring = _read_manoeuvring(root.mapping("manoeuvring"), length=length, breadth=breadth,
                                        draught=draught, mass=mass_properties, rho=rho, rudders=rudders,
                                        propellers=propellers)

    section_mapping = root.string("sections", "lewis", choices=SECTION_MAPPINGS)
    diffraction_method = root.string("diffraction", "relative_motion", choices=DIFFRACTION_METHODS)
    wave_drift = root.string("wave_drift", "none", choices=WAVE_DRIFT_METHODS)
    radiation = _read_radiation(root.mapping("radiation"), path) if root.has("radiation") else RadiationSpecification()
    if wave_drift_needs_haskind(wave_drift, diffraction_method, radiation.source):
        raise root.error("wave_drift", f"far_field or none with diffraction: {diffraction_method} (the {wave_drift} "
                         "method integrates the sections' own diffraction flows: set diffraction: haskind)", wave_drift)
    reference_node = root.mapping("reference", {})
    reference = {}
    for key in reference_node.data:
        if key == "source":
            reference_node.string("source")
            continue
        reference[key] = reference_node.number(key)
    reference_node.finish()
    root.finish()

    return Ship(name=name, hull=hull, mass=mass_properties, rho=rho, length=length,
                breadth=breadth, draught=draught, depth=depth, rudders=tuple(rudders),
                propellers=tuple(propellers), bilge_keels=tuple(bilge_keels), reference=reference, gravity=GRAVITY,
                roll_damping=roll_damping, manoeuvring=manoeuvring, section_mapping=section_mapping,
                diffraction_method=diffraction_method, radiation=radiation, wave_drift=wave_drift)
