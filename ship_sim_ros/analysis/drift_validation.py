"""The mean wave loads against references nobody here wrote (``ship-sim validate``, section "Mean wave loads").

1. **KCS added resistance at Fn 0.261 in head waves** (Tokyo 2015 CFD workshop case 2.10, the FORCE Technology
   model tests of Simonsen et al. 2013). The tests' calm-water resistance C_T,0 could not be read (it is in a binary
   workbook only: ``test/data/kcs_added_resistance_measurements.md``), so σ_aw itself is not known. What is known is
   the cycle-mean total resistance coefficient in waves C̄_T,w of each condition
   (``test/data/kcs_mean_resistance_in_waves.csv``), and σ_aw = K (C̄_T,w − C_T,0) with
   ``K = U² S Lpp / (2 g ζa² B²)`` on the model's particulars. A method's σ_aw therefore implies a calm-water
   coefficient per condition, ``C_T,0 = C̄_T,w − σ_aw/K``, which must be one number for all five conditions (one
   model, one speed). The spread of the implied C_T,0 (its range over its mean) is a test of the method's σ_aw(λ)
   that needs no C_T,0. So is the least-squares C_T,0 that brings the tank's σ_aw closest to the method's, with the
   RMS of what is left: a method is consistent with the tank when that C_T,0 is plausible (above the ITTC-1957
   friction line, :data:`ITTC_1957_FRICTION`) and the residual small. The C_T,0 is an unknown of the measurement,
   not a coefficient of any model; the σ_aw against the tank itself stays open (blocked on C_T,0).
2. **Box barge and Wigley I-IV at zero speed against the 3D panel method** (Capytaine; :mod:`..physics.hydrodynamics.
   panel_drift`: the far field from the Kochin functions, and Pinkster's near field on the panels), in beam and head
   seas, with the same free DOFs (heave, roll, pitch) and the same 10 % of critical roll damping; and the limits:
   ``½ ρ g ζa² L`` for the wall-sided barge's side in short beam waves, zero in long waves.
3. **The time domain's mean against the frequency domain's** (:mod:`..physics.dynamics.wave_drift`): the conditions
   of ``test/test_wave_drift.py``, reported with their differences.
4. **The speed loss of the SSPA 2733 ro-ro in head waves** (:data:`RORO_CASE`) without and with the mean wave loads,
   with the force breakdown, against the speed at which the calm-water forces balance the drift table's mean.

No coefficient is fitted to any of these.
"""

from __future__ import annotations

import csv
import dataclasses
import math
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from ..physics.common.kinematics import SURGE_VELOCITY
from ..physics.vessel.ship import RollDampingSpecification, Ship
from .validation import ValidationCheck

__all__ = ["KCS_RESISTANCE_CSV", "KCS_MODEL", "calm_water_coefficient", "kcs_added_resistance", "zero_speed_drift",
           "zero_speed_evidence", "time_domain_consistency", "drift_checks", "drift_report_lines",
           "run_drift_validation"]

KCS_RESISTANCE_CSV = Path(__file__).resolve().parents[2] / "test" / "data" / "kcs_mean_resistance_in_waves.csv"
KCS_MODEL = {"length_m": 6.0702, "breadth_m": 0.8498, "wetted_area_m2": 6.6177, "speed_mps": 2.017, "gravity": 9.81}
"""The FORCE KCS model of case 2.10 (scale 1:37.89; the wetted area without rudder, not confirmed on the workshop's
geometry page: ``test/data/kcs_added_resistance_measurements.md``)."""

ITTC_1957_FRICTION = 0.075 / (math.log10(KCS_MODEL["speed_mps"] * KCS_MODEL["length_m"] / 1.1395e-6) - 2.0) ** 2
"""C_F = 0.075/(log10 Re − 2)² of the model at Re = U L/ν (fresh water at 15 °C, ν 1.1395e-6 m²/s; the workshop's Re
1.074e7): a friction coefficient the total calm-water coefficient exceeds."""

KCS_SIGMA_TOLERANCE = 0.15
"""The target for a method's σ_aw against the tank: an RMS residual within 15 % of the largest σ_aw the tank gives
with the method's best C_T,0 (the 15 % of the heave and pitch TFs' target, :mod:`.kcs_validation`)."""

STRIP_VARIANTS = {
    "lewis": {"section_mapping": "lewis", "diffraction_method": "relative_motion"},
    "lewis_haskind": {"section_mapping": "lewis", "diffraction_method": "haskind"},
    "close_fit": {"section_mapping": "close_fit", "diffraction_method": "relative_motion"},
    "close_fit_haskind": {"section_mapping": "close_fit", "diffraction_method": "haskind"},
}
"""The strip-theory variants of the comparison, as changes to the ship file (``lewis``: the thesis's)."""

ZERO_SPEED_SHIPS = ("box_barge", "wigley_1", "wigley_2", "wigley_3", "wigley_4")
ZERO_SPEED_HEADINGS_DEG = (90.0, 180.0)
ZERO_SPEED_KL = (0.6, 2.0, 4.0, 8.0, 16.0, 30.0, 60.0)
"""Wave numbers times the ship length: from waves six times the length down to a tenth of it."""
FREE_HEAVE_ROLL_PITCH = (2, 3, 4)
ROLL_DAMPING_RATIO = 0.1
CONSISTENCY_CASES = tuple((fn, mu) for fn in (0.0, 0.2) for mu in (180.0, 135.0, 90.0))
CONSISTENCY_OMEGA = 1.2
CONSISTENCY_STEEPNESS = 0.003
CONSISTENCY_TOLERANCE = 0.05


def _variant(ship: Ship, name: str, **changes) -> Ship:
    return dataclasses.replace(ship, **{"wave_drift": "none", **STRIP_VARIANTS[name], **changes})


def _linear_roll_damping(ship: Ship) -> Ship:
    return dataclasses.replace(ship, roll_damping=RollDampingSpecification("critical_fraction",
                                                                           fraction=ROLL_DAMPING_RATIO))


def _load_kcs_resistance(path: Path = KCS_RESISTANCE_CSV) -> list[dict[str, float | str]]:
    with open(path, newline="") as handle:
        rows = list(csv.DictReader(handle))
    m = KCS_MODEL
    out = []
    for r in rows:
        amplitude = float(r["wave_amplitude_model_m"])
        k_factor = m["speed_mps"] ** 2 * m["wetted_area_m2"] * m["length_m"] / (
            2.0 * m["gravity"] * amplitude**2 * m["breadth_m"] ** 2)
        out.append({"case": r["case"], "wave_length_ratio": float(r["wave_length_ratio"]),
                    "mean_ct_in_waves": float(r["mean_ct_in_waves"]), "k_factor": k_factor})
    return out


def calm_water_coefficient(sigma: np.ndarray, k_factor: np.ndarray,
                           mean_ct: np.ndarray) -> tuple[np.ndarray, float, np.ndarray]:
    """What a method's σ_aw says of the tank's unknown calm-water C_T,0 (module docstring): the C_T,0 each condition
    implies, ``C̄_T,w − σ_aw/K``; the one C_T,0 that brings the tank's ``σ_aw = K (C̄_T,w − C_T,0)`` closest to the
    method's (least squares in σ_aw, ``Σ K (K C̄_T,w − σ_aw) / Σ K²``); and the σ_aw residuals left with it."""
    implied = mean_ct - sigma / k_factor
    fitted = float(np.sum(k_factor * (k_factor * mean_ct - sigma)) / np.sum(k_factor**2))
    return implied, fitted, sigma - k_factor * (mean_ct - fitted)


def kcs_added_resistance(config: Path) -> list[dict]:
    """σ_aw of every method at the five conditions, and the calm-water C_T,0 each implies (module docstring)."""
    from ..io.ship_file import load_ship
    from ..physics.dynamics.assembly import build_model
    from ..physics.dynamics.wave_drift import time_domain_mean_loads
    from ..physics.sea.waves import WaveField
    from .drift import frequency_domain_mean_loads, sigma_aw

    base = load_ship(config / "ships" / "kcs.yaml")
    tank = _load_kcs_resistance()
    ratios = np.array([t["wave_length_ratio"] for t in tank])
    omega = np.sqrt(2.0 * math.pi * base.gravity / (ratios * base.length))
    speed = 0.261 * math.sqrt(base.gravity * base.length)
    methods: list[tuple[str, str, np.ndarray]] = []
    for variant in STRIP_VARIANTS:
        ship = _variant(base, variant)
        methods.append(("far_field", variant, frequency_domain_mean_loads(ship, omega, math.pi, speed,
                                                                          "far_field")[:, 0]))
        if ship.diffraction_method == "haskind":
            methods.append(("near_field", variant, frequency_domain_mean_loads(ship, omega, math.pi, speed,
                                                                               "near_field")[:, 0]))
    for variant in ("lewis", "close_fit_haskind"):
        # The unified model's own mean (the thesis's, wave_drift none): its force models along the linear motion.
        ship = _variant(base, variant, wave_drift="far_field")
        model = build_model(ship, WaveField.calm(g=ship.gravity), speed, 0.1, "3dof").drift_model
        response = model.response(omega, math.pi, speed)
        own = np.array([time_domain_mean_loads(model, float(w), math.pi, speed, response, n)[0]
                        for n, w in enumerate(omega)])
        methods.append(("unified model's own", variant, own))
    for source in ("stawave2", "snnm"):
        methods.append((source, "empirical", frequency_domain_mean_loads(base, omega, math.pi, speed, source)[:, 0]))
    default_variant = next((name for name, changes in STRIP_VARIANTS.items()
                            if all(getattr(base, key) == value for key, value in changes.items())), None)
    rows = []
    for method, variant, mean_x in methods:
        sigma = np.asarray(sigma_aw(base, mean_x, 1.0), float)
        implied, fitted, residual = calm_water_coefficient(sigma, np.array([t["k_factor"] for t in tank]),
                                                           np.array([t["mean_ct_in_waves"] for t in tank]))
        tank_sigma = np.array([t["k_factor"] for t in tank]) * (np.array([t["mean_ct_in_waves"] for t in tank])
                                                                 - fitted)
        rows.append({"method": method, "variant": variant, "sigma_aw": sigma.tolist(),
                     "tank_sigma_aw_at_best_ct0": tank_sigma.tolist(),
                     "within_target": bool(np.sqrt(np.mean(residual**2)) <= KCS_SIGMA_TOLERANCE * tank_sigma.max()
                                           and fitted > ITTC_1957_FRICTION),
                     "implied_ct0": implied.tolist(), "implied_ct0_spread": float(np.ptp(implied) / np.mean(implied)),
                     "fitted_ct0": fitted, "sigma_residual": residual.tolist(),
                     "rms_sigma_residual": float(np.sqrt(np.mean(residual**2))),
                     "default": method == base.wave_drift and variant == default_variant})
    return rows


def zero_speed_drift(config: Path) -> list[dict]:
    """The barge's and the Wigley's mean drift force at zero speed: strip theory's near and far fields against the
    panel method's far and near fields, beam and head seas (module docstring)."""
    from ..io.ship_file import load_ship
    from ..physics.hydrodynamics.panel_drift import panel_drift_forces
    from .drift import frequency_domain_mean_loads

    rows = []
    for name in ZERO_SPEED_SHIPS:
        base = load_ship(config / "ships" / f"{name}.yaml")
        panel_ship = _linear_roll_damping(_variant(base, "close_fit_haskind"))
        k = np.asarray(ZERO_SPEED_KL) / base.length
        omega = np.sqrt(base.gravity * k)
        panel = panel_drift_forces(panel_ship, omega, np.radians(ZERO_SPEED_HEADINGS_DEG),
                                   free_dofs=FREE_HEAVE_ROLL_PITCH, roll_damping_ratio=ROLL_DAMPING_RATIO)
        wall = 0.5 * base.rho * base.gravity * base.length
        for variant in ("close_fit_haskind", "lewis_haskind"):
            ship = _linear_roll_damping(_variant(base, variant))
            for h, heading in enumerate(ZERO_SPEED_HEADINGS_DEG):
                mu = math.radians(heading)
                j = 1 if heading == 90.0 else 0
                near = frequency_domain_mean_loads(ship, omega, mu, 0.0, "near_field")[:, j]
                far = frequency_domain_mean_loads(ship, omega, mu, 0.0, "far_field")[:, j]
                for n, w in enumerate(omega):
                    rows.append({"ship": name, "variant": variant, "heading_deg": heading,
                                 "component": "Y" if j == 1 else "X", "kL": float(ZERO_SPEED_KL[n]),
                                 "omega": float(w), "wavelength_ratio": 2.0 * math.pi / (k[n] * base.length),
                                 "strip_near_field": float(near[n] / wall), "strip_far_field": float(far[n] / wall),
                                 "panel_far_field": float(panel.far_field.loads[n, h, j] / wall),
                                 "panel_near_field": float(panel.near_field.loads[n, h, j] / wall),
                                 "panel_energy_residual": float(panel.energy_residual[n, h])})
    return rows


def zero_speed_evidence(zero_speed: list[dict]) -> list[dict]:
    """Per ship, strip-theory variant and method: the RMS difference from the panel far field over both headings
    and all wave lengths, in units of ½ρgζa²L (the evidence for a ship file's defaults)."""
    out = []
    for name in dict.fromkeys(r["ship"] for r in zero_speed):
        for variant in dict.fromkeys(r["variant"] for r in zero_speed):
            rows = [r for r in zero_speed if r["ship"] == name and r["variant"] == variant]
            for method in ("strip_near_field", "strip_far_field"):
                error = np.array([r[method] - r["panel_far_field"] for r in rows])
                out.append({"ship": name, "variant": variant, "method": method.removeprefix("strip_"),
                            "rms_difference": float(np.sqrt(np.mean(error**2))),
                            "max_difference": float(np.abs(error).max())})
    return out


def time_domain_consistency(config: Path) -> list[dict]:
    """The time domain's mean against the near field for the barge of ``test/test_wave_drift.py``."""
    from ..io.ship_file import load_ship
    from .response import regular_wave_response, regular_wave_simulation

    ship = _linear_roll_damping(_variant(load_ship(config / "ships" / "box_barge.yaml"), "close_fit_haskind",
                                         wave_drift="near_field"))
    k = CONSISTENCY_OMEGA**2 / ship.gravity
    amplitude = CONSISTENCY_STEEPNESS / k
    rows = []
    for froude, heading in CONSISTENCY_CASES:
        speed = froude * math.sqrt(ship.gravity * ship.length)
        mu = math.radians(heading)
        response = regular_wave_response(ship, CONSISTENCY_OMEGA, mu, amplitude, speed, model="3dof", dt=0.1,
                                         mean_loads=True, min_periods=10, block_periods=4, tolerance=0.002)
        simulation, _ = regular_wave_simulation(ship, CONSISTENCY_OMEGA, mu, amplitude, speed, model="3dof", dt=0.1)
        table = next(m for m in simulation.dynamics.force_models if m.name == "wave_drift").table
        fd = table.interpolate([CONSISTENCY_OMEGA], [mu], speed, "frequency_domain")[0]
        own = table.interpolate([CONSISTENCY_OMEGA], [mu], speed, "time_domain")[0]
        td = response.mean_load / amplitude**2
        wall = 0.5 * ship.rho * ship.gravity * ship.length
        for j, label, scale in ((0, "X", wall), (1, "Y", wall), (5, "N", wall * ship.length / 4.0)):
            if abs(fd[j]) < 1e-6 * scale:
                continue  # zero by symmetry
            rows.append({"froude": froude, "heading_deg": heading, "component": label, "frequency_domain": fd[j],
                         "time_domain": td[j], "time_domain_own": own[j],
                         "relative_difference": (td[j] - fd[j]) / abs(fd[j]), "floor": 1e-4 * scale,
                         "floor_ratio": abs(fd[j]) / scale})
    return rows


RORO_CASE = {"omega": 0.55, "amplitude_m": 2.0, "froude": 0.21, "duration_s": 900.0, "average_from_s": 500.0}
"""The SSPA 2733 ro-ro of issue 22: 6 DOF at constant propeller revolutions (the self-propulsion point at Fn 0.21),
autopilot, head regular waves of ζa 2 m and ω 0.55 rad/s, means over 500-900 s."""
RORO_VARIANTS = {
    "calm water": ({}, False),
    "thesis (no drift model)": ({}, True),
    "far field, thesis's first order": ({"wave_drift": "far_field"}, True),
    "hybrid, close-fit + Haskind": ({"section_mapping": "close_fit", "diffraction_method": "haskind",
                                     "wave_drift": "hybrid"}, True),
}


def _surge_balance(u: float, equilibrium, table, manoeuvring: list, case: Mapping) -> float:
    """Calm-water surge force of the manoeuvring models on a straight course at ``u`` plus the table's mean."""
    from ..physics.common.kinematics import initial_state

    state = initial_state(equilibrium, speed=u)
    mean = table.interpolate([case["omega"]], [math.pi], u, "frequency_domain")[0, 0]
    return sum(m.force(state, 0.0)[0] for m in manoeuvring) + mean * case["amplitude_m"] ** 2


def roro_speed_loss(config: Path) -> list[dict]:
    """The ro-ro's speed in head waves without and with the mean wave loads (:data:`RORO_CASE`): mean speed, the mean
    surge force of every force model, and the speed at which the calm-water hull, rudder and propeller forces balance
    the drift table's frequency-domain mean (the force balance the time domain should follow)."""
    from scipy.optimize import brentq

    from ..io.ship_file import load_ship
    from .response import regular_wave_simulation

    base = load_ship(config / "ships" / "sspa2733_roro.yaml")
    case = RORO_CASE
    speed = case["froude"] * math.sqrt(base.gravity * base.length)
    rows = []
    for label, (changes, waves) in RORO_VARIANTS.items():
        ship = dataclasses.replace(base, **changes)
        simulation, eq = regular_wave_simulation(ship, case["omega"], math.pi, case["amplitude_m"] if waves else 0.0,
                                                 speed, model="6dof", dt=0.05)
        sums: dict[str, float] = {}
        u_sum, count = 0.0, 0
        while simulation.t < case["duration_s"] - 1e-9:
            simulation.step()
            if simulation.t >= case["average_from_s"]:
                for name, load in simulation.last_forces.items():
                    sums[name] = sums.get(name, 0.0) + float(load[0])
                u_sum += float(simulation.state[SURGE_VELOCITY])
                count += 1
        row = {"case": label, "mean_speed_mps": u_sum / count, "speed_loss": 1.0 - u_sum / count / speed,
               **{f"{name}_X_kN": value / count / 1e3 for name, value in sums.items()}}
        drift = next((m for m in simulation.dynamics.force_models if m.name == "wave_drift"), None)
        if drift is not None:
            manoeuvring = [m for m in simulation.dynamics.force_models if m.name in ("hull", "rudder", "propeller")]

            row["force_balance_speed_mps"] = brentq(_surge_balance, 0.25 * speed, speed,
                                                    args=(eq, drift.table, manoeuvring, case))
        rows.append(row)
    return rows


def drift_checks(kcs: list[dict], zero_speed: list[dict], consistency: list[dict],
                 roro: list[dict] = ()) -> list[ValidationCheck]:
    checks = []
    approach = next((r["mean_speed_mps"] for r in roro if r["case"] == "calm water"), None)
    for r in roro:
        if "force_balance_speed_mps" in r:
            difference = (r["mean_speed_mps"] - r["force_balance_speed_mps"]) / approach
            checks.append(ValidationCheck(
                f"Ro-ro 6 DOF in head waves ({r['case']}): the speed follows the force balance",
                abs(difference) <= 0.05, f"simulated {r['mean_speed_mps']:.2f} m/s, calm-water forces balancing the "
                f"drift table's mean at {r['force_balance_speed_mps']:.2f} m/s: {100 * difference:+.1f} % of the "
                f"approach speed {approach:.2f} m/s (target 5 %)"))
    worst = max(consistency, key=lambda r: abs(r["relative_difference"]))
    checks.append(ValidationCheck(
        "Time-domain mean wave loads = frequency domain's (barge, 3 headings, Fn 0 and 0.2)",
        all(abs(r["time_domain"] - r["frequency_domain"]) <= CONSISTENCY_TOLERANCE * abs(r["frequency_domain"])
            + r["floor"] for r in consistency),
        f"largest relative difference {100 * worst['relative_difference']:+.1f} % ({worst['component']}, Fn "
        f"{worst['froude']:g}, μ {worst['heading_deg']:.0f}°, where the load is {worst['floor_ratio']:.1e} of its "
        f"scale); target {100 * CONSISTENCY_TOLERANCE:.0f} % plus 1e-4 of ½ρgL (forces) or ½ρgL²/4 (moments), "
        f"as in test/test_wave_drift.py"))
    zero_speed = [r for r in zero_speed if r["variant"] == "close_fit_haskind"]
    beam = [r for r in zero_speed if r["ship"] == "box_barge" and r["heading_deg"] == 90.0]
    short, long = beam[-1], beam[0]
    checks.append(ValidationCheck(
        "Box barge, short beam waves: panel drift force → ½ρgζa²L (wall-sided side)",
        abs(short["panel_far_field"] - 1.0) <= 0.1,
        f"kL {short['kL']:g} (kT {short['kL'] * 0.03:.1f}): panel far field {short['panel_far_field']:.3f}, near "
        f"field {short['panel_near_field']:.3f}, strip near field {short['strip_near_field']:.3f} of ½ρgL"))
    checks.append(ValidationCheck(
        "Box barge, long beam waves: no drift force",
        max(abs(long[k]) for k in ("panel_far_field", "strip_near_field", "strip_far_field")) <= 0.01,
        f"kL {long['kL']:g}: panel {long['panel_far_field']:.4f}, strip near {long['strip_near_field']:.4f}, strip "
        f"far {long['strip_far_field']:.4f} of ½ρgL"))
    for ship in ZERO_SPEED_SHIPS:
        rows = [r for r in zero_speed if r["ship"] == ship and r["heading_deg"] == 90.0]
        errors = [abs(r["strip_near_field"] - r["panel_far_field"]) for r in rows]
        checks.append(ValidationCheck(
            f"{ship}: strip near field against the panel far field, beam seas",
            max(errors) <= 0.1, f"largest difference {max(errors):.3f} of ½ρgL over kL {ZERO_SPEED_KL[0]:g}-"
            f"{ZERO_SPEED_KL[-1]:g} (target 0.1)"))
    default = next((r for r in kcs if r.get("default")), None)
    if default is not None:
        checks.append(ValidationCheck(
            f"KCS ship file's σ_aw ({default['method']}, {default['variant']}) against the tank's mean resistance",
            default["within_target"], f"RMS residual {default['rms_sigma_residual']:.2f} with C_T,0 × 10³ "
            f"{1e3 * default['fitted_ct0']:.3f}; target {100 * KCS_SIGMA_TOLERANCE:.0f} % of the tank's largest "
            f"σ_aw then, {KCS_SIGMA_TOLERANCE * max(default['tank_sigma_aw_at_best_ct0']):.2f}"))
    checks.append(ValidationCheck(
        "KCS σ_aw against the tank (case 2.10, Fn 0.261)", False,
        "blocked: the tests' calm-water C_T,0 could not be read; the implied-C_T,0 comparison below needs none"))
    return checks


def _fmt(value: float, digits: int = 2) -> str:
    return "–" if value is None or not math.isfinite(value) else f"{value:.{digits}f}"


def drift_report_lines(kcs: list[dict], zero_speed: list[dict], consistency: list[dict],
                       roro: list[dict] = ()) -> list[str]:
    """The report's section on the mean wave loads."""
    tank = _load_kcs_resistance()
    lines = ["## Mean wave loads", "",
             "### KCS added resistance, Fn 0.261, head waves (Tokyo 2015 case 2.10)", "",
             "σ_aw = R_aw/(ρ g ζa² B²/L) of every method, and the calm-water C_T,0 × 10³ that it implies with the "
             "tank's cycle-mean C_T in waves, C_T,0 = C̄_T,w − σ_aw/K (`analysis/drift_validation.py`). The tank's "
             "C_T,0 is one number: a method whose implied values spread widely has the wrong σ_aw(λ). The tank's "
             "σ_aw itself could not be formed (C_T,0 unreadable: test/data/kcs_added_resistance_measurements.md).", "",
             "| method | variant | " + " | ".join(f"λ/L {t['wave_length_ratio']:.2f}" for t in tank)
             + " | C_T,0 spread | best C_T,0 × 10³ | RMS σ_aw residual |", "|---|---|" + "---|" * (len(tank) + 3)]
    for r in kcs:
        cells = [f"{s:.2f} ({1e3 * c:.2f})" for s, c in zip(r["sigma_aw"], r["implied_ct0"], strict=True)]
        lines.append(f"| {r['method']} | {r['variant']} | " + " | ".join(cells)
                     + f" | {100 * r['implied_ct0_spread']:.0f} % | {1e3 * r['fitted_ct0']:.3f} | "
                     f"{r['rms_sigma_residual']:.2f} |")
    lines += ["", "C̄_T,w × 10³ of the tank: " + ", ".join(f"{t['case']} {1e3 * t['mean_ct_in_waves']:.3f}"
                                                        for t in tank)
              + "; K: " + ", ".join(f"{t['k_factor']:.0f}" for t in tank) + f". The best C_T,0 is the one value that "
              "brings the tank's σ_aw = K (C̄_T,w − C_T,0) closest to the method's (least squares over the five "
              "conditions: an unknown of the measurement, not a model coefficient); the ITTC-1957 friction line alone "
              f"gives C_F × 10³ = {1e3 * ITTC_1957_FRICTION:.3f} at the model's Re, below which no C_T,0 can lie.", "",
              "### Box barge and Wigley hulls I-IV at zero speed against the panel method (Capytaine)", "",
              "Mean drift force over ½ρgζa²L (Y in beam seas, X in head seas), heave, roll and pitch free, 10 % of "
              "critical roll damping, close-fit sections and Haskind diffraction in strip theory: strip near field / "
              "strip far field / panel far field (Kochin) / panel near field (Pinkster); the panel's energy balance "
              "residual in the last column.", "",
              "| ship | μ [°] | kL | λ/L | strip near | strip far | panel far | panel near | energy residual |",
              "|---|---|---|---|---|---|---|---|---|"]
    for r in (r for r in zero_speed if r["variant"] == "close_fit_haskind"):
        lines.append(f"| {r['ship']} | {r['heading_deg']:.0f} | {r['kL']:g} | {r['wavelength_ratio']:.2f} | "
                     f"{_fmt(r['strip_near_field'], 3)} | {_fmt(r['strip_far_field'], 3)} | "
                     f"{_fmt(r['panel_far_field'], 3)} | {_fmt(r['panel_near_field'], 3)} | "
                     f"{_fmt(r['panel_energy_residual'], 3)} |")
    lines += ["", "Strip theory against the panel far field over both headings and all seven wave lengths, RMS "
              "(largest) difference over ½ρgζa²L, by sections and method (Haskind diffraction throughout): the "
              "evidence for the Wigley and barge files' defaults.", "", "| ship | sections | near field | far field |",
              "|---|---|---|---|"]
    evidence = zero_speed_evidence(zero_speed)
    for name in dict.fromkeys(r["ship"] for r in evidence):
        for variant in ("close_fit_haskind", "lewis_haskind"):
            cells = [next(f"{e['rms_difference']:.3f} ({e['max_difference']:.3f})" for e in evidence
                          if e["ship"] == name and e["variant"] == variant and e["method"] == method)
                     for method in ("near_field", "far_field")]
            lines.append(f"| {name} | {variant.removesuffix('_haskind')} | " + " | ".join(cells) + " |")
    lines += ["", "### The time domain's mean against the frequency domain's", "",
              f"Box barge (close-fit, Haskind, near field), 3 DOF, ω {CONSISTENCY_OMEGA} rad/s, kζa "
              f"{CONSISTENCY_STEEPNESS}: the time-domain mean with the wave_drift force model, the near field, and "
              "the mean the model's own force models give (which the drift table subtracts) [kN/m², kN m/m²].", "",
              "| Fn | μ [°] | load | time domain | frequency domain | difference | model's own |",
              "|---|---|---|---|---|---|---|"]
    for r in consistency:
        lines.append(f"| {r['froude']:g} | {r['heading_deg']:.0f} | {r['component']} | {r['time_domain'] / 1e3:.2f} | "
                     f"{r['frequency_domain'] / 1e3:.2f} | {100 * r['relative_difference']:+.1f} % | "
                     f"{r['time_domain_own'] / 1e3:.2f} |")
    if roro:
        names = [n for n in ("froude_krylov", "gravity", "memory", "diffraction", "roll_damping", "wave_drift", "hull",
                             "rudder", "propeller") if any(f"{n}_X_kN" in r for r in roro)]
        c = RORO_CASE
        lines += ["", f"### SSPA 2733 ro-ro, 6 DOF, head waves ζa {c['amplitude_m']:g} m, ω {c['omega']} rad/s, "
                  f"constant revolutions", "",
                  f"Mean speed and mean surge force of each force model (body axes) over {c['average_from_s']:.0f}-"
                  f"{c['duration_s']:.0f} s, and the speed at which the calm-water hull, rudder and propeller forces "
                  "balance the drift table's frequency-domain mean wave load [kN].", "",
                  "| case | speed [m/s] | loss | " + " | ".join(names) + " | force-balance speed |",
                  "|---|---|---|" + "---|" * (len(names) + 1)]
        for r in roro:
            cells = [_fmt(r.get(f"{n}_X_kN", math.nan), 1) for n in names]
            lines.append(f"| {r['case']} | {r['mean_speed_mps']:.2f} | {round(100 * r['speed_loss']):d} % | "
                         + " | ".join(cells) + f" | {_fmt(r.get('force_balance_speed_mps', math.nan))} |")
    return lines + [""]


def run_drift_validation(config: Path, campaign_options: Mapping | None = None
                         ) -> tuple[list[dict], list[dict], list[dict], list[dict]]:
    """The four parts of the module docstring (the panel part only with the bem extra installed)."""
    import importlib.util

    kcs = kcs_added_resistance(config) if KCS_RESISTANCE_CSV.is_file() else []
    zero = zero_speed_drift(config) if importlib.util.find_spec("capytaine") is not None else []
    return kcs, zero, time_domain_consistency(config), roro_speed_loss(config)
