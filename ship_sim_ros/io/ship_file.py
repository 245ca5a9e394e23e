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
    reference: {gm_m: 1.27, ...}       # optional published values, used by tests and reports
    notes: free text                   # optional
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
from ..physics.manoeuvring.hull_forces import MMGHullCoefficients, kijima_hull_coefficients
from ..physics.manoeuvring.propeller import PropellerParameters
from ..physics.manoeuvring.rudder import RudderParameters, fujii_lift_gradient
from ..physics.vessel.ship import BilgeKeel, ManoeuvringParameters, MassProperties, Propeller, Rudder, Ship
from .config import ConfigError, ConfigNode, load_yaml, resolve_config_path

__all__ = ["load_ship", "HULL_GENERATORS", "ROLL_DAMPING_MODES"]

HULL_GENERATORS = ("box", "wigley", "offsets", "parametric")
ROLL_DAMPING_MODES = ("ikeda_equivalent", "ikeda_quadratic", "coefficients", "critical_fraction")


def _read_roll_damping(node: ConfigNode) -> dict:
    """The validated ``roll_damping`` block, as the plain mapping that the model builder reads."""
    mode = node.string("mode", choices=ROLL_DAMPING_MODES)
    out: dict = {"mode": mode}
    if mode == "ikeda_quadratic":
        values = node.sequence("amplitude_range_deg", [2.0, 25.0])
        numbers = len(values) == 2 and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values)
        if not (numbers and 0 < values[0] < values[1] < 90):
            raise node.error("amplitude_range_deg", "[low, high] in degrees with 0 < low < high < 90", values)
        out["amplitude_range_deg"] = (float(values[0]), float(values[1]))
    elif mode == "coefficients":
        out["b1_Nms_per_rad"] = node.number("b1_Nms_per_rad", minimum=0.0)
        out["b2_Nms2_per_rad2"] = node.number("b2_Nms2_per_rad2", 0.0, minimum=0.0)
    elif mode == "critical_fraction":
        out["fraction"] = node.number("fraction", 0.1, minimum=0.0, maximum=1.0)
    node.finish()
    return out


MMG_HULL_KEYS = tuple(MMGHullCoefficients.__dataclass_fields__)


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
        values = {key: coefficients_node.number(key) for key in MMG_HULL_KEYS if coefficients_node.has(key)}
        coefficients_node.finish()
        hull = MMGHullCoefficients(**values)
    else:
        kijima = hull_node.mapping("kijima")
        volume = mass.mass / rho
        block = volume / (length * breadth * draught)
        hull = kijima_hull_coefficients(length, breadth, draught, block, volume,
                                        resistance=kijima.number("resistance_R0", minimum=0.0))
        kijima.finish()
    hull_node.finish()
    lateral_height = node.number("lateral_force_height_m", 0.5 * draught - mass.kg)

    prop = node.mapping("propeller")
    diameter = _same_for_all(node, "propeller", propellers, "diameter")
    revolutions = prop.number("revolutions_rps", None, positive=True) if prop.has("revolutions_rps") else None
    propeller = PropellerParameters(
        diameter=diameter, k0=prop.number("k0"), k1=prop.number("k1"), k2=prop.number("k2"),
        thrust_deduction=prop.number("thrust_deduction", minimum=0.0, maximum=0.9),
        wake_fraction=prop.number("wake_fraction", minimum=0.0, maximum=0.9),
        x_P=prop.number("x_P", (propellers[0].x - 0.5 * length) / length, minimum=-1.0, maximum=1.0),
        wake_model=prop.string("wake_model", "mmg", choices=("mmg", "exponential")),
        C1=prop.number("C1", 2.0, minimum=0.0), C2_plus=prop.number("C2_plus", 1.6, minimum=0.0),
        C2_minus=prop.number("C2_minus", 1.1, minimum=0.0),
        exponential_coefficient=prop.number("exponential_coefficient", 4.0, minimum=0.0))
    prop.finish()

    rud = node.mapping("rudder")
    span = _same_for_all(node, "rudder", rudders, "span")
    chord = _same_for_all(node, "rudder", rudders, "chord")
    x_rudder = _same_for_all(node, "rudder", rudders, "x")
    z_rudder = _same_for_all(node, "rudder", rudders, "z")
    rudder = RudderParameters(
        area=span * chord, span=span, x_R=(x_rudder - 0.5 * length) / length,
        lift_gradient=rud.number("lift_gradient", fujii_lift_gradient(span / chord), positive=True),
        epsilon=rud.number("epsilon", positive=True), kappa=rud.number("kappa", minimum=0.0),
        gamma_plus=rud.number("gamma_plus", minimum=0.0), gamma_minus=rud.number("gamma_minus", minimum=0.0),
        l_R=rud.number("l_R"), t_R=rud.number("t_R", minimum=0.0, maximum=1.0), a_H=rud.number("a_H", minimum=0.0),
        x_H=rud.number("x_H", minimum=-1.0, maximum=1.0), height=z_rudder - mass.kg,
        lateral_offsets=tuple(r.y - mass.tcg for r in rudders))
    max_angle = math.radians(rud.number("max_angle_deg", 35.0, positive=True, maximum=90.0))
    max_rate = math.radians(rud.number("max_rate_deg_s", 2.32, positive=True))
    rud.finish()
    node.finish()
    return ManoeuvringParameters(hull=hull, propeller=propeller, rudder=rudder, revolutions=revolutions,
                                 max_rudder_angle=max_angle, max_rudder_rate=max_rate,
                                 lateral_force_height=lateral_height, source=source)


def _build_hull(node: ConfigNode, length: float, breadth: float, draught: float, depth: float) -> Hull:
    generator = node.string("generator", choices=HULL_GENERATORS)
    sections = node.integer("sections", 41, minimum=3, maximum=400)
    if generator == "box":
        hull = box_hull(length, breadth, depth, n_sections=sections)
    elif generator == "wigley":
        form = node.integer("journee_form", 0, minimum=0, maximum=4)
        coefficients = WIGLEY_FORMS[form] if form else {}
        c1 = node.number("c1", coefficients.get("c1", 0.0))
        c2 = node.number("c2", coefficients.get("c2", 0.0))
        c3 = node.number("c3", coefficients.get("c3", 0.0))
        hull = wigley_hull(length, breadth, draught, depth, c1, c2, c3, n_sections=sections,
                           n_points=node.integer("points", 16, minimum=4, maximum=200))
    elif generator == "offsets":
        value = node.string("file")
        path = resolve_config_path(value, node.file)
        try:
            stations, ys, zs = read_offsets_csv(path)
        except (OSError, ValueError) as exc:
            raise node.error("file", "a readable offsets CSV (columns x_m, z_m, half_breadth_m)",
                             f"<{exc}>") from None
        hull = offsets_hull(stations, ys, zs, n_points=node.integer("points", 24, minimum=4, maximum=400))
    else:
        defaults = ParametricHullParameters(length, breadth, draught, depth)
        params = ParametricHullParameters(
            length=length, breadth=breadth, draught=draught, depth=depth,
            run_end=node.number("run_end", defaults.run_end, minimum=0.01, maximum=0.99),
            entrance_start=node.number("entrance_start", defaults.entrance_start, minimum=0.01, maximum=0.99),
            entrance_exponent=node.number("entrance_exponent", defaults.entrance_exponent, positive=True),
            run_exponent=node.number("run_exponent", defaults.run_exponent, positive=True),
            transom_fraction=node.number("transom_fraction", defaults.transom_fraction, minimum=0.0, maximum=1.0),
            transom_immersion=node.number("transom_immersion", defaults.transom_immersion, minimum=0.0,
                                          maximum=1.0),
            midship_exponent=node.number("midship_exponent", defaults.midship_exponent, minimum=1.0),
            end_exponent=node.number("end_exponent", defaults.end_exponent, minimum=1.0),
        )
        if params.run_end > params.entrance_start:
            raise node.error("run_end", f"a value <= entrance_start ({params.entrance_start})", params.run_end)
        hull = parametric_hull(params, n_sections=sections)
    node.finish()
    return hull


def load_ship(path: str | Path) -> Ship:
    """Load and validate a ship file; errors are :class:`ConfigError` with one line naming file and key."""
    path = resolve_config_path(str(path))
    root = load_yaml(path)
    name = root.string("name")
    root.string("notes", "")
    rho = root.number("water_density_kg_m3", RHO_SEAWATER, positive=True)

    pp = root.mapping("principal_particulars")
    length = pp.number("length_m", positive=True)
    breadth = pp.number("breadth_m", positive=True)
    draught = pp.number("draught_m", positive=True)
    depth = pp.number("depth_m", positive=True)
    pp.finish()
    if draught >= depth:
        raise ConfigError(path, "principal_particulars.draught_m", f"a draught below the depth ({depth} m)",
                          draught)

    mass_node = root.mapping("mass")
    mass_key = mass_node.exactly_one("displacement_t", "mass_kg")
    mass = mass_node.number(mass_key, positive=True) * (1000.0 if mass_key == "displacement_t" else 1.0)
    lcg = mass_node.number("lcg_m", minimum=0.0, maximum=length)
    tcg = mass_node.number("tcg_m", 0.0, minimum=-0.5 * breadth, maximum=0.5 * breadth)
    kg = mass_node.number("kg_m", positive=True)
    radii = mass_node.mapping("radii_of_gyration_m")
    k = (radii.number("roll", positive=True), radii.number("pitch", positive=True), radii.number("yaw", positive=True))
    radii.finish()
    mass_node.finish()

    hull = _build_hull(root.mapping("hull"), length, breadth, draught, depth)

    appendages = root.mapping("appendages", {})
    rudders = []
    for item in appendages.mappings("rudders"):
        rudders.append(Rudder(item.number("span_m", positive=True), item.number("chord_m", positive=True),
                              item.number("x_m"), item.number("y_m", 0.0), item.number("z_m")))
        item.finish()
    propellers = []
    for item in appendages.mappings("propellers"):
        propellers.append(Propeller(item.number("diameter_m", positive=True), item.number("x_m"),
                                    item.number("y_m", 0.0), item.number("z_m")))
        item.finish()
    bilge_keels = []
    for item in appendages.mappings("bilge_keels"):
        bilge_keels.append(BilgeKeel(item.number("length_m", positive=True), item.number("breadth_m", positive=True),
                                     item.number("x_start_m", minimum=0.0, maximum=length)))
        item.finish()
    appendages.finish()

    roll_damping = _read_roll_damping(root.mapping("roll_damping")) if root.has("roll_damping") else None
    mass_properties = MassProperties(mass, lcg, tcg, kg, k)
    manoeuvring = None
    if root.has("manoeuvring"):
        manoeuvring = _read_manoeuvring(root.mapping("manoeuvring"), length=length, breadth=breadth,
                                        draught=draught, mass=mass_properties, rho=rho, rudders=rudders,
                                        propellers=propellers)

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
                roll_damping=roll_damping, manoeuvring=manoeuvring)
