"""``ship-sim``: the offline command-line interface. It uses the same physics API as the ROS nodes.

Every subcommand has ``--help`` and a machine-readable output (``--json`` or CSV). Errors in files or arguments
print one line, ``ship-sim: error: ...``, and exit with status 2; a diverging simulation exits with status 1.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from .io.cache import default_cache_directory
from .io.config import ConfigError
from .physics.common.kinematics import ROLL, YAW
from .physics.dynamics.rigid_body import SimulationDiverged, SimulationResult

__all__ = ["main", "parse_float_list"]


class CliError(Exception):
    """A bad command-line value, reported in one line."""


MAX_LIST_VALUES = 10_000
"""The most values a ``start:stop:step`` or comma list may give (a frequency or heading grid)."""


def parse_float_list(text: str, name: str) -> np.ndarray:
    """``a:b:step`` (inclusive range) or ``a,b,c`` into an array; one-line error otherwise, also for a list of more
    than :data:`MAX_LIST_VALUES` values."""
    try:
        if ":" in text:
            parts = [float(p) for p in text.split(":")]
            if len(parts) != 3 or not all(math.isfinite(p) for p in parts) or parts[2] <= 0 or parts[1] < parts[0]:
                raise ValueError
            start, stop, step = parts
            if (stop - start) / step >= MAX_LIST_VALUES:
                raise CliError(f"{name}: expected at most {MAX_LIST_VALUES} values, found '{text}' "
                               f"({(stop - start) / step + 1:.3g} values)")
            count = int(math.floor((stop - start) / step + 1e-9)) + 1
            values = start + step * np.arange(count)
        else:
            values = np.array([float(p) for p in text.split(",") if p.strip()])
            if values.size > MAX_LIST_VALUES:
                raise CliError(f"{name}: expected at most {MAX_LIST_VALUES} values, found {values.size}")
        if values.size == 0 or not np.all(np.isfinite(values)):
            raise ValueError
    except ValueError:
        raise CliError(f"{name}: expected 'start:stop:step' (stop >= start, step > 0) or a comma list of numbers,"
                       f" found '{text}'") from None
    return values


def _print_table(rows: list[dict], keys: Sequence[str]) -> None:
    print(",".join(keys))
    for row in rows:
        print(",".join(f"{row[k]:.6g}" if isinstance(row[k], float) else str(row[k]) for k in keys))


def _cmd_hydrostatics(args: argparse.Namespace) -> int:
    from .io.ship_file import load_ship
    from .physics.vessel.hydrostatics import hydrostatics

    ship = load_ship(args.ship)
    values = {k: float(v) for k, v in hydrostatics(ship).as_dict().items()}
    if args.json:
        print(json.dumps({"ship": ship.name, **values}, indent=2))
    else:
        print(f"hydrostatics of {ship.name} (free floating, calm water)")
        for key, value in values.items():
            print(f"  {key:20s} {value:12.4f}")
    return 0


def _cmd_gz(args: argparse.Namespace) -> int:
    from .io.ship_file import load_ship
    from .physics.vessel.hydrostatics import gz_curve

    heels_deg = parse_float_list(args.heel_deg, "--heel-deg")
    if np.any(np.abs(heels_deg) >= 90.0):
        raise CliError(f"--heel-deg: expected angles between -90 and 90, found {heels_deg.tolist()}")
    ship = load_ship(args.ship)
    gz = gz_curve(ship, np.radians(heels_deg))
    rows = [{"heel_deg": float(h), "gz_m": float(g)} for h, g in zip(heels_deg, gz)]
    if args.json:
        print(json.dumps({"ship": ship.name, "gz": rows}, indent=2))
    else:
        _print_table(rows, ["heel_deg", "gz_m"])
    return 0


def _write_spectra_csv(csv_path: Path, spectra: dict[str, np.ndarray]) -> Path:
    """The irregular-sea spectra beside the run's CSV, as ``<stem>_spectra.csv``."""
    spectrum_path = csv_path.with_name(csv_path.stem + "_spectra.csv")
    spectrum_path.parent.mkdir(parents=True, exist_ok=True)
    np.savetxt(spectrum_path, np.column_stack(list(spectra.values())), delimiter=",",
               header=",".join(f"{k} [unit^2 s/rad]" if k.startswith("S_") else k for k in spectra),
               comments="", fmt="%.9g")
    return spectrum_path


def write_result_csv(path: Path, result: SimulationResult, z_equilibrium: float) -> None:
    """Write a run's time series: motions (SI, angles in degrees in ``_deg`` columns) and every force model."""
    s = result.states
    columns = {
        "time_s": result.times, "x_m": s[:, 0], "y_m": s[:, 1], "z_m": s[:, 2], "heave_m": s[:, 2] - z_equilibrium,
        "roll_deg": np.degrees(s[:, 3]), "pitch_deg": np.degrees(s[:, 4]), "yaw_deg": np.degrees(s[:, 5]),
        "u_mps": s[:, 6], "v_mps": s[:, 7], "w_mps": s[:, 8],
        "p_rad_s": s[:, 9], "q_rad_s": s[:, 10], "r_rad_s": s[:, 11],
    }
    for name, values in result.signals.items():
        columns[f"{name}_deg"] = np.degrees(values)
    for name, load in result.forces.items():
        for j, comp in enumerate(("X_N", "Y_N", "Z_N", "K_Nm", "M_Nm", "N_Nm")):
            columns[f"{name}_{comp}"] = load[:, j]
    data = np.column_stack(list(columns.values()))
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savetxt(path, data, delimiter=",", header=",".join(columns), comments="", fmt="%.9g")


def _cmd_run(args: argparse.Namespace) -> int:
    from .analysis.response import irregular_summary, response_summary, surge_summary
    from .io.scenario import load_scenario
    from .physics.dynamics.assembly import MODELS
    from .simulation import build_simulation

    scenario = load_scenario(args.scenario)
    duration = scenario.duration if args.duration is None else args.duration
    if not duration > 0:
        raise CliError(f"--duration: expected a positive number of seconds, found {duration}")
    run = build_simulation(scenario)
    result = run.simulation.run(duration)
    if args.out:
        write_result_csv(Path(args.out), result, run.equilibrium.z)
    summary = {
        "scenario": str(scenario.source), "ship": scenario.ship.name, "model": scenario.model,
        "duration_s": float(result.times[-1]), "time_step_s": scenario.time_step, "speed_mps": scenario.speed,
        "responses": response_summary(result, run.equilibrium.z, args.transient_s),
        "surge": surge_summary(result, scenario.speed, MODELS[scenario.model].free_surge, args.transient_s),
    }
    if "rudder_angle" in result.signals:
        summary["max_rudder_deg"] = float(np.degrees(np.abs(result.signals["rudder_angle"]).max()))
        summary["max_heading_error_deg"] = float(np.degrees(np.abs(result.states[:, YAW] - scenario.heading).max()))
    if scenario.sea.kind == "irregular":
        try:
            irregular, spectra = irregular_summary(result, run.equilibrium.z, args.transient_s)
        except ValueError as exc:
            raise CliError(f"--transient-s {args.transient_s}: leaves too short a record for irregular-sea "
                           "statistics") from exc
        if args.out:
            irregular["spectra_csv"] = str(_write_spectra_csv(Path(args.out), spectra))
        summary["irregular"] = irregular
    if args.out:
        summary["csv"] = str(args.out)
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        print(f"{scenario.ship.name}: {scenario.model}, {summary['duration_s']:.1f} s at dt {scenario.time_step} s,"
              f" U = {scenario.speed:.3f} m/s")
        for name, stats in summary["responses"].items():
            print(f"  {name:10s} " + "  ".join(f"{k} {v:9.4f}" for k, v in stats.items()))
        for name, stats in summary.get("irregular", {}).items():
            if isinstance(stats, dict):
                print(f"  {name:10s} " + "  ".join(f"{k} {v:9.4f}" for k, v in stats.items()))
        for key in ("max_rudder_deg", "max_heading_error_deg"):
            if key in summary:
                print(f"  {key:22s} {summary[key]:.3f}")
        for key, value in summary["surge"].items():
            print(f"  {key:22s} {value:.6g}")
        if args.out:
            print(f"  time series written to {args.out}")
    return 0


def _ship_speed(ship, froude: float | None, speed_mps: float | None) -> float:
    if froude is not None and speed_mps is not None:
        raise CliError("give the speed either as --froude or as --speed-mps, not both")
    value = speed_mps if speed_mps is not None else ship.speed_from_froude(froude or 0.0)
    if not (math.isfinite(value) and value >= 0):
        raise CliError(f"speed: expected a finite speed >= 0, found {value}")
    return value


def _coefficient_rows(omega: np.ndarray, added: np.ndarray, damping: np.ndarray, dofs: range) -> list[dict]:
    """One row per (ω, i, j) of physical size: entries that vanish by symmetry come out at round-off level."""
    from .physics.common.kinematics import DOF_NAMES

    scale_a = 1e-9 * np.abs(added).max()
    scale_b = 1e-9 * np.abs(damping).max()
    rows = []
    for n, w in enumerate(omega):
        for i in dofs:
            for j in dofs:
                if abs(added[n, i, j]) > scale_a or abs(damping[n, i, j]) > scale_b:
                    rows.append({"omega": float(w), "i": i + 1, "j": j + 1, "dof_i": DOF_NAMES[i],
                                 "dof_j": DOF_NAMES[j], "added_mass": float(added[n, i, j]),
                                 "damping": float(damping[n, i, j])})
    return rows


def _cmd_coefficients(args: argparse.Namespace) -> int:
    from .io.ship_file import load_ship

    omega = parse_float_list(args.omega, "--omega")
    if np.any(omega <= 0):
        raise CliError(f"--omega: expected positive frequencies, found {omega.min()}")
    if args.netcdf and args.source != "capytaine":
        raise CliError("--netcdf: the NetCDF database needs --source capytaine")
    headings_deg = parse_float_list(args.heading_deg, "--heading-deg")
    if np.any(np.abs(headings_deg) > 360.0):
        worst = headings_deg[np.argmax(np.abs(headings_deg))]
        raise CliError(f"--heading-deg: expected angles within ±360°, found {worst:g}")
    ship = load_ship(args.ship)
    speed = _ship_speed(ship, args.froude, None)
    if args.source == "capytaine":
        from .physics.hydrodynamics.panel_method import panel_method_coefficients, require_capytaine

        if speed != 0.0:
            raise CliError(f"--froude {args.froude}: the capytaine source is computed at zero speed only")
        require_capytaine()
        result = panel_method_coefficients(ship, omega, np.radians(headings_deg), cache_dir=default_cache_directory(),
                                           progress=sys.stderr.isatty())
        added, damping, dofs, title = result.added_mass, result.damping, range(0, 6), "panel-method (Capytaine)"
        if args.netcdf:
            from .io.bem_database import write_bem_database

            write_bem_database(result, args.netcdf)
    else:
        from .physics.hydrodynamics.strip_theory import StripTheory

        strip = StripTheory(ship, cache_dir=default_cache_directory())
        added, damping = strip.coefficients(omega, speed)
        dofs, title = range(1, 6), "strip-theory"
    rows = _coefficient_rows(omega, added, damping, dofs)
    keys = ["omega", "i", "j", "dof_i", "dof_j", "added_mass", "damping"]
    if args.csv:
        _print_table(rows, keys)
    else:
        print(f"{title} coefficients of {ship.name} at U = {speed:.3f} m/s (DOF 1 surge ... 6 yaw; SI units)")
        print(f"{'omega':>8} {'i':>2} {'j':>2} {'added_mass':>14} {'damping':>14}")
        for r in rows:
            print(f"{r['omega']:8.4f} {r['i']:2d} {r['j']:2d} {r['added_mass']:14.6e} {r['damping']:14.6e}")
        if args.netcdf:
            print(f"  Capytaine NetCDF database written to {args.netcdf}")
    return 0


def _cmd_rao(args: argparse.Namespace) -> int:
    from .analysis.rao import rao_table
    from .io.ship_file import load_ship
    from .physics.dynamics.assembly import MODELS

    omega = parse_float_list(args.omega, "--omega")
    if np.any(omega <= 0):
        raise CliError(f"--omega: expected positive frequencies, found {omega.min()}")
    if not (math.isfinite(args.amplitude_m) and args.amplitude_m > 0):
        raise CliError(f"--amplitude-m: expected a positive wave amplitude, found {args.amplitude_m}")
    if not (math.isfinite(args.heading_deg) and abs(args.heading_deg) <= 360.0):
        raise CliError(f"--heading-deg: expected an angle within ±360°, found {args.heading_deg:g}")
    ship = load_ship(args.ship)
    speed = _ship_speed(ship, args.froude, args.speed_mps)
    definition = MODELS[args.model]
    if args.method == "linear" and definition.free_surge:
        raise CliError(f"--model {args.model}: the linear method has no free-surge model; use --method time")
    if args.method == "time" and definition.manoeuvring and ship.manoeuvring is None:
        raise CliError(f"--model {args.model}: ship '{ship.name}' has no manoeuvring block; use --model 3dof")
    if args.source == "capytaine":
        from .physics.hydrodynamics.panel_method import require_capytaine

        require_capytaine()
    rows = rao_table(ship, omega, math.radians(args.heading_deg), args.amplitude_m, speed, method=args.method,
                     model=args.model, dt=args.dt, workers=args.workers, source=args.source)
    keys = ["omega", "encounter_omega"] + [k for k in rows[0] if k not in ("omega", "encounter_omega")]
    summary = {"ship": ship.name, "method": args.method, "model": args.model,
               "source": args.source or ship.radiation.source, "heading_deg": args.heading_deg,
               "amplitude_m": args.amplitude_m, "speed_mps": speed, "rows": rows}
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        _print_table(rows, keys)
    return 0


MAX_DRIFT_FROUDE = 1.0
"""The fastest ship ``drift-forces`` takes: beyond Fn 1 no displacement hull, and no strip theory, holds."""


def _cmd_drift_forces(args: argparse.Namespace) -> int:
    from .analysis.drift import DRIFT_ROW_KEYS, TIME_DRIFT_SOURCES, drift_rows
    from .io.ship_file import load_ship
    from .physics.hydrodynamics.mean_wave_loads import DRIFT_METHODS

    if not (math.isfinite(args.heading_deg) and abs(args.heading_deg) <= 360.0):
        raise CliError(f"--heading-deg: expected an angle within ±360°, found {args.heading_deg:g}")
    if not (math.isfinite(args.amplitude_m) and 0.0 < args.amplitude_m <= 100.0):
        raise CliError(f"--amplitude-m: expected a wave amplitude in (0, 100] m, found {args.amplitude_m:g}")
    if not (math.isfinite(args.dt) and 0.0 < args.dt <= 1.0):
        raise CliError(f"--dt: expected a time step in (0, 1] s, found {args.dt:g}")
    if args.workers is not None and not 1 <= args.workers <= 1024:
        raise CliError(f"--workers: expected 1 to 1024 processes, found {args.workers}")
    ship = load_ship(args.ship)
    speed = _ship_speed(ship, args.froude, args.speed_mps)
    froude = speed / math.sqrt(ship.gravity * ship.length)
    if froude > MAX_DRIFT_FROUDE:
        raise CliError(f"speed: expected a Froude number of at most {MAX_DRIFT_FROUDE} (strip theory's slender "
                       f"displacement ship), found {froude:.3g}")
    if args.omega is not None:
        omega = parse_float_list(args.omega, "--omega")
        if np.any(omega <= 0) or np.any(omega > 20.0):
            raise CliError(f"--omega: expected wave frequencies in (0, 20] rad/s, found {omega.min():g} to "
                           f"{omega.max():g}")
    else:
        ratio = parse_float_list(args.wavelength_ratio, "--wavelength-ratio")
        if np.any(ratio <= 0) or np.any(ratio > 100.0):
            raise CliError(f"--wavelength-ratio: expected λ/L in (0, 100], found {ratio.min():g} to "
                           f"{ratio.max():g}")
        omega = np.sqrt(2.0 * math.pi * ship.gravity / (ratio * ship.length))
    source = args.source or (ship.wave_drift if ship.wave_drift != "none" else "hybrid")
    if args.method == "time" and source not in TIME_DRIFT_SOURCES:
        raise CliError(f"--source {source}: the time method runs the unified model with one of "
                       f"{', '.join(TIME_DRIFT_SOURCES)}")
    if args.method == "frequency" and source == "none":
        raise CliError("--source none: only the time method has it (the unified model's own mean)")
    if source == "panel":
        from .physics.hydrodynamics.panel_method import require_capytaine

        if speed != 0.0:
            raise CliError(f"--froude {args.froude}: the panel source is computed at zero speed only")
        require_capytaine()
    if args.model == "5dof" and ship.manoeuvring is None:
        raise CliError(f"--model 5dof: ship '{ship.name}' has no manoeuvring block; use --model 3dof")
    if args.netcdf and source not in DRIFT_METHODS:
        raise CliError(f"--netcdf: the drift table is strip theory's ({', '.join(DRIFT_METHODS)}), not {source}")
    relative_heading = math.radians(args.heading_deg)
    rows = drift_rows(ship, omega, relative_heading, speed, amplitude=args.amplitude_m, source=source,
                      method=args.method, model=args.model, dt=args.dt, workers=args.workers)
    if args.netcdf:
        _write_drift_table(ship, omega, speed, source, args.model, args.dt, args.netcdf)
    summary = {"ship": ship.name, "method": args.method, "source": source, "model": args.model,
               "sections": ship.section_mapping, "diffraction": ship.diffraction_method,
               "amplitude_m": args.amplitude_m, "speed_mps": speed,
               "rows": [{k: (None if isinstance(v, float) and not math.isfinite(v) else v) for k, v in row.items()}
                        for row in rows]}
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        keys = list(DRIFT_ROW_KEYS) + [k for k in rows[0] if k not in DRIFT_ROW_KEYS]
        _print_table(rows, keys)
        if args.netcdf:
            print(f"# drift table written to {args.netcdf}", file=sys.stderr)
    return 0


def _write_drift_table(ship, omega: np.ndarray, speed: float, method: str, model: str, dt: float,
                       path: str) -> None:
    """The unified model's drift table over 24 headings at the run's speed (``--netcdf``), as NetCDF."""
    import dataclasses

    from .io.drift_table import write_drift_table
    from .physics.dynamics.assembly import build_model
    from .physics.dynamics.wave_drift import drift_table
    from .physics.sea.waves import WaveField

    built = build_model(dataclasses.replace(ship, wave_drift=method), WaveField.calm(g=ship.gravity), speed, dt,
                        model, cache_dir=default_cache_directory())
    table = drift_table(built.drift_model, omega, [speed], cache_dir=default_cache_directory())
    write_drift_table(table, path, ship.name)


def _cmd_manoeuvre(args: argparse.Namespace) -> int:
    from .analysis.manoeuvres import (
        STEPS_PER_WAVE_PERIOD,
        TurningCircleMeasures,
        manoeuvre_time_step,
        manoeuvre_waves,
        plot_manoeuvre,
        simulate_manoeuvre,
    )
    from .io.scenario import MAX_ANGLE_DEG, MICHE_STEEPNESS, WAVE_PERIOD_RANGE_S, SeaSpec, load_scenario
    from .io.ship_file import load_ship
    from .physics.dynamics.assembly import ModelOptions
    from .physics.sea.waves import wavenumber

    def number(flag: str, text: str | None, expected: str, low: float = -math.inf, high: float = math.inf,
               strict_low: bool = False) -> float | None:
        """The value of a numeric flag, or a one-line CliError naming the flag, what it expects and what it got."""
        if text is None:
            return None
        try:
            value = float(text)
        except ValueError:
            raise CliError(f"{flag}: expected {expected}, found '{text}'") from None
        if not (math.isfinite(value) and (value > low if strict_low else value >= low) and value <= high):
            raise CliError(f"{flag}: expected {expected}, found {text}")
        return value

    ship = load_ship(args.ship)
    if ship.manoeuvring is None:
        raise CliError(f"ship '{ship.name}' has no manoeuvring block: add one to {args.ship} (see ship_file.py)")
    angle = args.turning_circle if args.turning_circle is not None else args.zigzag
    if not (math.isfinite(angle) and 0 < abs(angle) <= math.degrees(ship.manoeuvring.max_rudder_angle)):
        raise CliError(f"rudder angle: expected 0 < |angle| <= {math.degrees(ship.manoeuvring.max_rudder_angle):g}"
                       f" deg (the ship's steering gear), found {angle}")
    if args.dt is not None and not (math.isfinite(args.dt) and 0 < args.dt <= 1.0):
        raise CliError(f"--dt: expected a time step in (0, 1] s, found {args.dt}")
    angle_range = f"an angle within ±{MAX_ANGLE_DEG:g} deg"
    heading_deg = number("--heading-deg", args.heading_deg, angle_range, -MAX_ANGLE_DEG, MAX_ANGLE_DEG)
    drift_turns = number("--drift-turns", args.drift_turns, "a whole number of turns from 0 to 10", 0.0, 10.0)
    if drift_turns is not None and drift_turns != int(drift_turns):
        raise CliError(f"--drift-turns: expected a whole number of turns from 0 to 10, found {args.drift_turns}")
    if args.plot is not None:
        plot_path = Path(args.plot)
        if plot_path.suffix.lower() not in (".png", ".pdf", ".svg") or plot_path.is_dir():
            raise CliError(f"--plot: expected a .png, .pdf or .svg file name, found '{args.plot}'")

    # The sea: a scenario's sea block, a regular wave from the --wave-* flags, or calm water.
    wave_flags = {"--wave-amplitude-m": args.wave_amplitude_m, "--wave-frequency-rad-s": args.wave_frequency_rad_s,
                  "--wave-direction-deg": args.wave_direction_deg,
                  "--wave-relative-heading-deg": args.wave_relative_heading_deg}
    given = [flag for flag, value in wave_flags.items() if value is not None]
    sea: SeaSpec | None = None
    depth = math.inf
    scenario_speed = None
    sea_source = None
    if args.scenario is not None:
        if given:
            raise CliError(f"{given[0]}: give the waves either with --scenario or with the --wave-* flags, not both")
        scenario = load_scenario(args.scenario)
        if scenario.ship.name != ship.name:
            raise CliError(f"--scenario {args.scenario}: expected a scenario of ship '{ship.name}' ({args.ship}), "
                           f"found one of ship '{scenario.ship.name}': its sea is sized for that ship")
        sea, depth, scenario_speed, sea_source = scenario.sea, scenario.water_depth, scenario.speed, \
            str(scenario.source)
        if heading_deg is None:
            heading_deg = math.degrees(scenario.heading)
    elif given:
        amplitude = number("--wave-amplitude-m", args.wave_amplitude_m, "a wave amplitude >= 0 m", 0.0)
        frequency = number("--wave-frequency-rad-s", args.wave_frequency_rad_s, "a wave frequency > 0 rad/s", 0.0,
                           strict_low=True)
        if amplitude is None or frequency is None:
            missing = [flag for flag, value in (("--wave-amplitude-m", amplitude),
                                                ("--wave-frequency-rad-s", frequency)) if value is None]
            raise CliError(f"{' and '.join(missing)}: expected with {given[0]}: a regular wave needs its amplitude "
                           "and its frequency (and a direction)")
        low, high = WAVE_PERIOD_RANGE_S
        period = 2.0 * math.pi / frequency
        if not low <= period <= high:
            raise CliError(f"--wave-frequency-rad-s: expected a wave period from {low:g} to {high:g} s, found "
                           f"{args.wave_frequency_rad_s} rad/s (a period of {period:.4g} s)")
        wave_length = 2.0 * math.pi / float(wavenumber(frequency))
        if 2.0 * amplitude > MICHE_STEEPNESS * wave_length:
            raise CliError(f"--wave-amplitude-m: expected a wave no steeper than the breaking limit H/λ <= "
                           f"{MICHE_STEEPNESS:g} (Miche 1944, about 1/7), A <= "
                           f"{0.5 * MICHE_STEEPNESS * wave_length:.4g} m at {frequency:g} rad/s (λ = "
                           f"{wave_length:.4g} m), found {args.wave_amplitude_m} (H/λ = "
                           f"{2.0 * amplitude / wave_length:.3g})")
        direction = number("--wave-direction-deg", args.wave_direction_deg, angle_range, -MAX_ANGLE_DEG,
                           MAX_ANGLE_DEG)
        relative = number("--wave-relative-heading-deg", args.wave_relative_heading_deg, angle_range,
                          -MAX_ANGLE_DEG, MAX_ANGLE_DEG)
        if (direction is None) == (relative is None):
            raise CliError("--wave-direction-deg: expected exactly one of --wave-direction-deg (world ENU, the "
                           "direction the waves travel towards) and --wave-relative-heading-deg (from the approach "
                           f"course, 180 = head seas), found {'both' if direction is not None else 'neither'}")
        if relative is None:
            relative = direction - (heading_deg or 0.0)
        sea = SeaSpec("regular", amplitude=amplitude, frequency=frequency, relative_heading=math.radians(relative))
        sea_source = "command line"
    heading_deg = heading_deg or 0.0

    if args.froude is None and args.speed_mps is None:
        speed = scenario_speed if scenario_speed is not None else ship.reference.get("approach_speed_mps")
        if speed is None:
            raise CliError("give the approach speed with --froude or --speed-mps")
    else:
        speed = _ship_speed(ship, args.froude, args.speed_mps)
    if not speed > 0:
        raise CliError(f"approach speed: expected a speed > 0, found {speed}")
    heading = math.radians(heading_deg)
    waves = manoeuvre_waves(sea, heading, depth)
    in_waves = waves.n_components > 0
    period = sea.period if in_waves else None
    dt = manoeuvre_time_step(ship) if args.dt is None else args.dt
    if period is not None:
        if args.dt is None:
            dt = min(dt, period / STEPS_PER_WAVE_PERIOD)
        elif args.dt > period / STEPS_PER_WAVE_PERIOD * (1.0 + 1e-9):
            raise CliError(f"--dt: expected at least {STEPS_PER_WAVE_PERIOD} steps per wave period ({period:.4g} s), "
                           f"a step <= {period / STEPS_PER_WAVE_PERIOD:.4g} s, found {args.dt}")
    options = ModelOptions(radiation=not args.no_radiation, diffraction=in_waves, roll_damping=True)
    kind = "turning_circle" if args.turning_circle is not None else "zigzag"
    run = simulate_manoeuvre(ship, speed, model=args.model, dt=dt, options=options, sea=waves, heading=heading,
                             drift_turns=None if drift_turns is None else int(drift_turns),
                             **{kind: math.radians(angle)})
    m = run.measures
    out: dict = {"ship": ship.name, "manoeuvre": kind, "rudder_deg": angle, "model": args.model,
                 "radiation": not args.no_radiation, "approach_speed_mps": speed, "length_m": ship.length,
                 "time_step_s": dt,
                 "propeller_rps": run.revolutions, "duration_s": float(run.result.times[-1]),
                 "approach_heading_deg": heading_deg, "diffraction": "diffraction" in run.force_models,
                 "force_models": list(run.force_models)}
    sea_out: dict = {"type": "calm" if sea is None else sea.kind}
    beta = run.wave_direction
    if in_waves:
        sea_out["source"] = sea_source
        sea_out["direction_deg"] = math.degrees(beta) % 360.0
        sea_out["relative_heading_deg"] = math.degrees(sea.relative_heading) % 360.0
        if sea.kind == "regular":
            wave_length = 2.0 * math.pi / float(waves.k[0])
            sea_out.update(amplitude_m=sea.amplitude, frequency_rad_s=sea.frequency, period_s=sea.period,
                           wave_length_m=wave_length, wave_length_per_L=wave_length / ship.length,
                           steepness_H_over_lambda=2.0 * sea.amplitude / wave_length)
        else:
            sea_out.update(spectrum=sea.spectrum, significant_height_m=sea.significant_height,
                           peak_period_s=sea.peak_period, gamma=sea.gamma, spreading_s=sea.spreading_s,
                           components=sea.components, seed=sea.seed)
        if math.isfinite(depth):
            sea_out["water_depth_m"] = depth
    elif sea_source is not None:
        sea_out["source"] = sea_source
    out["sea"] = sea_out
    if isinstance(m, TurningCircleMeasures):
        for name, value in (("advance", m.advance), ("transfer", m.transfer),
                            ("tactical_diameter", m.tactical_diameter),
                            ("steady_turning_diameter", m.steady_turning_diameter)):
            out[f"{name}_m"] = value
            out[f"{name}_per_L"] = None if value is None else value / ship.length
        out["time_to_90_deg_s"] = m.time_to_90
        out["time_to_180_deg_s"] = m.time_to_180
    else:
        out["first_overshoot_deg"] = None if m.first_overshoot is None else math.degrees(m.first_overshoot)
        out["second_overshoot_deg"] = None if m.second_overshoot is None else math.degrees(m.second_overshoot)
        out["initial_turning_time_s"] = m.initial_turning_time
        out["time_to_first_check_s"] = m.time_to_first_check
        out["period_s"] = m.period
    out["final_speed_mps"] = float(math.hypot(run.result.states[-1, 6], run.result.states[-1, 7]))
    out["steady_speed_mps"] = run.steady_speed
    out["speed_loss_fraction"] = run.speed_loss_fraction
    out["max_roll_deg"] = float(np.degrees(np.abs(run.result.states[:, ROLL]).max()))
    drift = run.drift
    if drift is not None:
        def degrees(value: float | None) -> float | None:
            return None if value is None else math.degrees(value)

        out["drift_speed_mps"] = drift.speed
        out["drift_direction_deg"] = degrees(drift.direction)
        out["drift_distance_per_turn_m"] = drift.distance_per_turn
        out["drift_distance_per_turn_per_L"] = None if drift.velocity is None else \
            drift.distance_per_turn / ship.length
        if beta is not None and drift.velocity is not None:
            out["drift_direction_from_wave_direction_deg"] = (math.degrees(drift.direction - beta) + 180.0) % 360.0 \
                - 180.0
        out["drift_speed_circ1053_mps"] = drift.pairwise_speed
        out["drift_direction_circ1053_deg"] = degrees(drift.pairwise_direction)
        out["drift_turns_measured"] = len(drift.centres)
        out["turn_period_s"] = drift.turn_period
        out["circle_centres"] = [{"x_m": c[0], "y_m": c[1], "t_s": t, "radius_m": r}
                                 for c, t, r in zip(drift.centres, drift.centre_times, drift.radii)]
    if args.plot is not None:
        title = (f"{ship.name}: {kind.replace('_', ' ')} {angle:g}°, {args.model}, U0 {speed:.3g} m/s, "
                 + ("calm water" if not in_waves else f"{sea.kind} waves towards {sea_out['direction_deg']:.0f}°"))
        out["plot"] = str(plot_manoeuvre(run, args.plot, title))
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        print(f"{ship.name}: {kind.replace('_', ' ')} {angle:g} deg, {args.model}, U0 = {speed:.3f} m/s, "
              f"n = {run.revolutions:.2f} rps")
        for key, value in out.items():
            if key in ("ship", "manoeuvre", "rudder_deg", "model", "approach_speed_mps", "propeller_rps"):
                continue
            if key == "sea":
                value = ", ".join(f"{k} {v:.4g}" if isinstance(v, float) else f"{k} {v}" for k, v in value.items())
            elif key == "circle_centres":
                value = "; ".join(f"({c['x_m']:.4g}, {c['y_m']:.4g}) m at {c['t_s']:.4g} s" for c in value) or "-"
            elif isinstance(value, list):
                value = ", ".join(map(str, value))
            shown = "-" if value is None else (f"{value:.4g}" if isinstance(value, float) else value)
            print(f"  {key:28s} {shown}")
    return 0


def _cmd_stability(args: argparse.Namespace) -> int:
    from .analysis.stability import detect_parametric_roll
    from .io.scenario import load_scenario
    from .physics.sea.waves import encounter_frequency, wavenumber
    from .simulation import build_simulation

    scenario = load_scenario(args.scenario)
    duration = scenario.duration if args.duration is None else args.duration
    if not (math.isfinite(duration) and duration > 0):
        raise CliError(f"--duration: expected a positive number of seconds, found {duration}")
    sea = scenario.sea
    if sea.kind == "calm":
        raise CliError(f"{scenario.source}: sea.type: expected a regular or irregular sea for a parametric-roll "
                       "check, found calm")
    omega = sea.representative_frequency
    k = float(wavenumber(omega, scenario.water_depth, scenario.ship.gravity))
    omega_e = abs(float(encounter_frequency(omega, k, scenario.speed, sea.relative_heading)))
    if omega_e < 1e-3:
        raise CliError(f"encounter frequency {omega_e:.2e} rad/s: the waves keep pace with the ship")
    run = build_simulation(scenario)
    result = run.simulation.run(duration)
    assessment = detect_parametric_roll(result.times, result.states[:, ROLL], 2.0 * math.pi / omega_e)
    mu = math.degrees(sea.relative_heading) % 360.0
    seas = "head" if abs(mu - 180.0) <= 45.0 else ("following" if min(mu, 360.0 - mu) <= 45.0 else "oblique")
    out = {"scenario": str(scenario.source), "ship": scenario.ship.name, "model": scenario.model,
           "relative_heading_deg": mu, "seas": seas, "parametric_roll": assessment.flagged,
           "max_roll_deg": math.degrees(assessment.max_roll), "onset_time_s": assessment.onset_time,
           "roll_period_s": assessment.roll_period, "encounter_period_s": assessment.encounter_period,
           "period_ratio": assessment.period_ratio, "growth": assessment.growth, "reason": assessment.reason,
           "duration_s": float(result.times[-1])}
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        verdict = "PARAMETRIC ROLL" if assessment.flagged else "no parametric roll"
        onset = f", onset at {assessment.onset_time:.0f} s" if assessment.onset_time is not None else ""
        print(f"{scenario.ship.name} ({scenario.model}, {seas} seas, μ {mu:.0f}°): {verdict}{onset}; max roll "
              f"{out['max_roll_deg']:.1f}°; {assessment.reason}")
    return 0


def _cmd_bench(args: argparse.Namespace) -> int:
    from .bench import run_all

    results = run_all(quick=args.quick)
    targets = {"a_regular_beam_5dof": ("real_time_factor", ">=", 200.0),
               "b_irregular_100_components_5dof": ("real_time_factor", ">=", 50.0),
               "c_kvlcc2_turn_vs_shipmmg": ("speed_ratio", ">=", 10.0), "d_startup": ("after_install_s", "<=", 3.0)}
    if args.json:
        print(json.dumps(results, indent=2))
        return 0
    for case, values in results.items():
        target = targets.get(case)
        note = f"   (target {target[0]} {target[1]} {target[2]:g})" if target else ""
        print(f"{case}:{note}")
        for key, value in values.items():
            print(f"  {key:30s} {value:.4g}" if isinstance(value, float) else f"  {key:30s} {value}")
    return 0


def _cmd_compile(args: argparse.Namespace) -> int:
    from .precompile import compile_kernels

    if args.workers is not None and args.workers < 1:
        raise CliError(f"--workers: expected an integer >= 1, found {args.workers}")
    times = compile_kernels(args.workers, progress=args.progress and not args.json)
    if args.json:
        print(json.dumps(times, indent=2))
    elif not args.quiet:
        print(f"ship-sim compile: numba's kernels of {len(times) - 1} code paths compiled or found cached in "
              f"{times['total_s']:.1f} s")
    return 0


def _cmd_validate(args: argparse.Namespace) -> int:
    from .analysis.campaign import campaign_options
    from .analysis.validation import run_validation

    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise CliError(f"--out: expected a directory, found the file {out}")
    result = run_validation(out, campaign_options=campaign_options(args))
    passed = sum(check.passed for check in result.checks)
    print(f"validation written to {out / 'report.md'} in {result.elapsed_s:.0f} s: "
          f"{passed} of {len(result.checks)} checks pass")
    for check in result.checks:
        print(f"  [{'pass' if check.passed else 'FAIL'}] {check.name}: {check.detail}")
    return 0


def _cmd_roll_damping(args: argparse.Namespace) -> int:
    from .io.ship_file import load_ship
    from .physics.roll_damping.ikeda import IkedaRollDamping

    if not (math.isfinite(args.omega) and args.omega > 0):
        raise CliError(f"--omega: expected a positive roll frequency [rad/s], found {args.omega}")
    if not (math.isfinite(args.amplitude_deg) and 0 < args.amplitude_deg < 90):
        raise CliError(f"--amplitude-deg: expected a roll amplitude between 0 and 90 degrees,"
                       f" found {args.amplitude_deg}")
    ship = load_ship(args.ship)
    speed = _ship_speed(ship, args.froude, None)
    parts = IkedaRollDamping.from_ship(ship).components(args.omega, math.radians(args.amplitude_deg), speed)
    names = ("friction", "eddy", "lift", "wave", "bilge_keel_normal", "bilge_keel_pressure", "total")
    values = {name: float(getattr(parts, name)) for name in names}
    nondim = {name: value / float(parts.scale) for name, value in values.items()}
    if args.json:
        print(json.dumps({"ship": ship.name, "omega_rad_s": args.omega, "amplitude_deg": args.amplitude_deg,
                          "speed_mps": speed, "B44_Nms_per_rad": values, "B44_hat": nondim}, indent=2))
    else:
        print(f"Ikeda roll damping of {ship.name}: omega {args.omega} rad/s, amplitude {args.amplitude_deg} deg,"
              f" U {speed:.3f} m/s")
        print(f"  {'component':20s} {'B44 [N m s/rad]':>16s} {'B44_hat':>10s}")
        for name in names:
            print(f"  {name:20s} {values[name]:16.6e} {nondim[name]:10.6f}")
    return 0


def _cmd_decay(args: argparse.Namespace) -> int:
    from .analysis.decay import decay_analysis, roll_restoring_energy, simulate_decay
    from .io.ship_file import load_ship

    ship = load_ship(args.ship)
    speed = _ship_speed(ship, args.froude, None)
    if not (math.isfinite(args.initial) and args.initial != 0):
        raise CliError(f"--initial: expected a non-zero initial displacement, found {args.initial}")
    if args.dof in ("roll", "pitch") and abs(args.initial) >= 60:
        raise CliError(f"--initial: expected an angle below 60 degrees, found {args.initial}")
    if not (math.isfinite(args.duration) and args.duration > 0):
        raise CliError(f"--duration: expected a positive duration [s], found {args.duration}")
    initial = math.radians(args.initial) if args.dof in ("roll", "pitch") else args.initial
    times, series, stiffness = simulate_decay(ship, args.dof, initial, speed, args.duration, dt=args.dt)
    energy = roll_restoring_energy(ship, 1.2 * abs(initial)) if args.dof == "roll" else None
    result = decay_analysis(times, series, stiffness, angular=args.dof in ("roll", "pitch"), energy=energy)
    unit = "deg" if args.dof in ("roll", "pitch") else "m"
    shown = np.degrees(series) if unit == "deg" else series
    if args.csv:
        print(f"time_s,{args.dof}_{unit}")
        for t, v in zip(times, shown):
            print(f"{t:.4f},{v:.6g}")
        return 0
    summary = {"ship": ship.name, "dof": args.dof, "speed_mps": speed, **result.as_dict()}
    if args.json:
        summary["time_s"] = times.tolist()
        summary[f"{args.dof}_{unit}"] = shown.tolist()
        print(json.dumps(summary, indent=2))
    else:
        print(f"{args.dof} decay of {ship.name} from {args.initial} {unit} at U {speed:.3f} m/s")
        for key, value in result.as_dict().items():
            print(f"  {key:32s} {value:14.6g}")
    return 0


def _cmd_demo(args: argparse.Namespace) -> int:
    from .launch.demo import run_from_args

    return run_from_args(args)


def build_parser() -> argparse.ArgumentParser:
    from .physics.dynamics.assembly import MODELS

    parser = argparse.ArgumentParser(prog="ship-sim", description="Ship motion in waves while manoeuvring "
                                     "(Koskinen 2012 unified model): offline tools.")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser("hydrostatics", help="hydrostatic particulars of a ship file")
    p.add_argument("ship", help="ship YAML file")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(handler=_cmd_hydrostatics)

    p = sub.add_parser("gz", help="righting-lever (GZ) curve with free trim and sinkage")
    p.add_argument("ship", help="ship YAML file")
    p.add_argument("--heel-deg", default="0:60:5", help="heel angles, 'start:stop:step' or a comma list [deg]")
    p.add_argument("--json", action="store_true", help="print JSON (default CSV)")
    p.set_defaults(handler=_cmd_gz)

    p = sub.add_parser("coefficients", help="added mass and damping: strip theory (Lewis forms, STF) or a 3D panel "
                       "method (Capytaine)")
    p.add_argument("ship", help="ship YAML file")
    p.add_argument("--omega", default="0.2:2.0:0.05", help="encounter frequencies, 'start:stop:step' or a list")
    p.add_argument("--froude", type=float, default=0.0, help="Froude number of the forward speed (strip theory)")
    p.add_argument("--source", choices=("strip_theory", "capytaine"), default="strip_theory",
                   help="strip_theory (default) or capytaine: the 3D panel method at zero speed (pip install .[bem])")
    p.add_argument("--heading-deg", default="0:180:30",
                   help="relative wave headings of the capytaine diffraction problems (180 = head seas) [deg]")
    p.add_argument("--netcdf", default=None, metavar="OUT.nc",
                   help="write the capytaine database as a Capytaine NetCDF file (WEC-Sim BEMIO reads it)")
    p.add_argument("--csv", action="store_true", help="print CSV")
    p.set_defaults(handler=_cmd_coefficients)

    p = sub.add_parser("rao", help="response amplitudes in regular waves, time-domain or linear method")
    p.add_argument("ship", help="ship YAML file")
    p.add_argument("--heading-deg", type=float, required=True, help="relative wave heading (180 = head seas)")
    p.add_argument("--omega", required=True, help="wave frequencies, 'start:stop:step' or a comma list [rad/s]")
    p.add_argument("--amplitude-m", type=float, default=1.0, help="wave amplitude [m]")
    p.add_argument("--froude", type=float, default=None, help="Froude number")
    p.add_argument("--speed-mps", type=float, default=None, help="speed [m/s] (instead of --froude)")
    p.add_argument("--method", choices=("time", "linear"), default="linear")
    p.add_argument("--model", choices=tuple(MODELS), default="3dof",
                   help="3dof wave-induced, 5dof unified (surge held), 6dof (free surge; time method only)")
    p.add_argument("--dt", type=float, default=0.05, help="time step of the time method [s]")
    p.add_argument("--workers", type=int, default=None, help="parallel processes (default: one per core)")
    p.add_argument("--source", choices=("strip_theory", "capytaine"), default=None,
                   help="radiation and diffraction coefficients: strip_theory or capytaine, the 3D panel method "
                        "(pip install .[bem]); default: the ship file's radiation.source")
    fmt = p.add_mutually_exclusive_group()
    fmt.add_argument("--csv", action="store_true", help="print CSV (the default)")
    fmt.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(handler=_cmd_rao)

    p = sub.add_parser("drift-forces", help="mean wave loads in regular waves: added resistance, drift force and "
                       "moment, by strip theory (near field, far field), the panel method or the ITTC formulas",
                       description="Mean (second-order) wave loads in regular waves at one heading and speed, per "
                       "wave frequency: X (sigma_aw = -X/(rho g A^2 B^2/L), the added thrust -X), Y and N in the "
                       "horizontal axes at G. --method time runs the unified model to a periodic state instead and "
                       "reports the mean of its wave loads.")
    p.add_argument("ship", help="ship YAML file")
    p.add_argument("--heading-deg", type=float, required=True, help="relative wave heading (180 = head seas) [deg]")
    grid = p.add_mutually_exclusive_group(required=True)
    grid.add_argument("--omega", default=None, help="wave frequencies, 'start:stop:step' or a comma list [rad/s]")
    grid.add_argument("--wavelength-ratio", default=None, help="wave lengths over the ship length, λ/L (a list)")
    speed = p.add_mutually_exclusive_group()
    speed.add_argument("--froude", type=float, default=None, help="Froude number (default 0)")
    speed.add_argument("--speed-mps", type=float, default=None, help="speed [m/s]")
    p.add_argument("--amplitude-m", type=float, default=1.0, help="wave amplitude [m] (default 1)")
    p.add_argument("--method", choices=("frequency", "time"), default="frequency",
                   help="frequency: the source's formula (default); time: the unified model in the time domain")
    p.add_argument("--source", choices=("none", "near_field", "far_field", "hybrid", "panel", "stawave2", "snnm"),
                   default=None,
                   help="near_field (Pinkster), far_field (Gerritsma-Beukelman + Faltinsen's reflection), hybrid "
                        "(far-field X, near-field Y and N): strip theory; panel: Capytaine's Kochin functions at zero "
                        "speed; stawave2, snnm: ITTC's and Liu & Papanikolaou's formulas (X only); none (time "
                        "method): the thesis's model alone. Default: the ship file's wave_drift, else hybrid")
    p.add_argument("--model", choices=("3dof", "5dof"), default="3dof",
                   help="3dof: heave, roll, pitch free; 5dof: also sway and yaw (autopilot); surge held in both")
    p.add_argument("--dt", type=float, default=0.05, help="time step of the time method [s]")
    p.add_argument("--workers", type=int, default=None, help="parallel processes of the time method")
    p.add_argument("--netcdf", default=None, metavar="OUT.nc",
                   help="also write the unified model's drift table (these frequencies x 24 headings at this "
                        "speed: the method's loads, the model's own mean, the correction) as NetCDF")
    p.add_argument("--json", action="store_true", help="print JSON (default CSV)")
    p.set_defaults(handler=_cmd_drift_forces)

    p = sub.add_parser("roll-damping", help="Ikeda roll damping components, dimensional and non-dimensional")
    p.add_argument("ship", help="ship YAML file")
    p.add_argument("--omega", type=float, required=True, help="roll frequency [rad/s]")
    p.add_argument("--amplitude-deg", type=float, required=True, help="roll amplitude [deg]")
    p.add_argument("--froude", type=float, default=0.0, help="Froude number")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(handler=_cmd_roll_damping)

    p = sub.add_parser("decay", help="free decay in calm water: period and damping by Froude's method")
    p.add_argument("ship", help="ship YAML file")
    p.add_argument("--dof", choices=("heave", "roll", "pitch"), required=True)
    p.add_argument("--initial", type=float, required=True, help="initial displacement [m or deg]")
    p.add_argument("--froude", type=float, default=0.0, help="Froude number")
    p.add_argument("--duration", type=float, default=200.0, help="duration [s]")
    p.add_argument("--dt", type=float, default=0.05, help="time step [s]")
    fmt = p.add_mutually_exclusive_group()
    fmt.add_argument("--json", action="store_true", help="print the analysis and the time series as JSON")
    fmt.add_argument("--csv", action="store_true", help="print the time series as CSV")
    p.set_defaults(handler=_cmd_decay)

    p = sub.add_parser("manoeuvre", help="turning circle or zig-zag in calm water or in waves (IMO MSC.137(76) "
                       "measures, speed loss, the drift of a turning circle)",
                       description="A turning circle or zig-zag with the unified model. In waves (--scenario or the "
                       "--wave-* flags) the diffraction force is on, a turning circle runs until 180 + 2 x 360 deg of "
                       "heading change, and the output adds the drift of the circle: the motion of the centre of the "
                       "circle fitted to each full turn after the first 180 deg, as a speed, a direction (world ENU, "
                       "where the circle moves to) and a distance per turn.")
    p.add_argument("ship", help="ship YAML file with a manoeuvring block")
    kind = p.add_mutually_exclusive_group(required=True)
    kind.add_argument("--turning-circle", type=float, metavar="DEG", help="rudder angle, + to starboard [deg]")
    kind.add_argument("--zigzag", type=float, metavar="DEG", help="rudder angle = heading change, e.g. 10 [deg]")
    speed = p.add_mutually_exclusive_group()
    speed.add_argument("--froude", type=float, default=None, help="approach Froude number")
    speed.add_argument("--speed-mps", type=float, default=None, help="approach speed [m/s]")
    p.add_argument("--model", choices=tuple(name for name, model in MODELS.items() if model.manoeuvring),
                   default="6dof",
                   help="6dof: free surge, the ship slows in the turn (default); 5dof: speed held (thesis)")
    p.add_argument("--no-radiation", action="store_true",
                   help="no memory force: the MMG added masses alone (with radiation: the same at zero frequency, "
                        "plus strip theory's frequency-dependent part; docs/radiation.md)")
    p.add_argument("--dt", type=float, default=None,
                   help="time step [s]; default 0.05 s, or less where the radiation kernels or the waves need it "
                        "(at least 20 steps per wave period)")
    p.add_argument("--heading-deg", default=None, metavar="DEG",
                   help="approach course, ENU yaw [deg]: 0 = bow east, 90 = north (default 0, or the scenario's "
                        "heading_deg)")
    waves = p.add_argument_group("waves", "default calm water; either a scenario's sea or one regular wave in deep "
                                 "water (an irregular sea: through a scenario)")
    waves.add_argument("--scenario", default=None, metavar="FILE",
                       help="take the sea block (regular or irregular), water_depth_m and heading_deg (the approach "
                            "course) of this scenario file, checked as by 'ship-sim run', and its speed unless "
                            "--froude or --speed-mps is given; its ship must be SHIP (the same ship name), since the "
                            "sea is sized for it; its model, control, forces, duration and time step are not used")
    waves.add_argument("--wave-amplitude-m", default=None, metavar="M",
                       help="regular wave amplitude ζa [m] (with --wave-frequency-rad-s; H = 2ζa no steeper than "
                            "H/λ = 0.142, about 1/7)")
    waves.add_argument("--wave-frequency-rad-s", default=None, metavar="RAD_S",
                       help="regular wave frequency ω [rad/s] (a period from 0.25 to 40 s)")
    waves.add_argument("--wave-direction-deg", default=None, metavar="DEG",
                       help="direction the waves TRAVEL TOWARDS, world ENU (β of docs/conventions.md) [deg]: 0 = "
                            "towards east, 90 = towards north; or instead:")
    waves.add_argument("--wave-relative-heading-deg", default=None, metavar="DEG",
                       help="the same from the approach course, μ = β − ψ0 as a scenario's relative_heading_deg "
                            "[deg]: 0 following, 90 waves from starboard (travelling to port), 180 head seas")
    p.add_argument("--drift-turns", default=None, metavar="N",
                   help="full turns of a turning circle after the first 180 deg for its drift (default 2 in waves, "
                        "0 in calm water; the drift needs 2)")
    p.add_argument("--plot", default=None, metavar="OUT.png",
                   help="plot the midship track with the fitted circles, their centres, the drift arrow and the "
                        "waves' direction (PNG, PDF or SVG; matplotlib, the analysis extra)")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(handler=_cmd_manoeuvre)

    p = sub.add_parser("stability", help="flag parametric roll in a scenario (roll at twice the encounter period)")
    p.add_argument("scenario", help="scenario YAML file (regular or irregular sea)")
    p.add_argument("--duration", type=float, default=None, help="override the scenario's duration [s]")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(handler=_cmd_stability)

    p = sub.add_parser("bench", help="speed: real-time factors, KVLCC2 turn against shipmmg, start-up time")
    p.add_argument("--quick", action="store_true", help="short runs (a smoke test, not a measurement)")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(handler=_cmd_bench)

    p = sub.add_parser("compile", help="compile numba's kernels now (run once after installing), not at the first "
                                       "start: a few steps of every scenario, model and sea")
    p.add_argument("--workers", type=int, default=None, help="processes (default: the CPUs available)")
    p.add_argument("--quiet", action="store_true", help="print nothing")
    p.add_argument("--progress", action="store_true", help="print each code path's seconds as it ends")
    p.add_argument("--json", action="store_true", help="print each code path's seconds as JSON")
    p.set_defaults(handler=_cmd_compile)

    p = sub.add_parser("validate", help="the thesis's validation campaign (SSPA 2733, box barge) and its report")
    p.add_argument("--out", default="validation", help="output directory (CSV, PNG, report.md)")
    from .analysis.campaign import add_campaign_arguments

    add_campaign_arguments(p)
    p.set_defaults(handler=_cmd_validate)

    p = sub.add_parser("demo", help="simulator, autopilot and recorder nodes over ROS 2: MCAP log, summary, plot")
    from .launch.demo import add_arguments as add_demo_arguments

    add_demo_arguments(p)
    p.set_defaults(handler=_cmd_demo)

    p = sub.add_parser("run", help="run a scenario in the time domain")
    p.add_argument("scenario", help="scenario YAML file")
    p.add_argument("--duration", type=float, default=None, help="override the scenario's duration [s]")
    p.add_argument("--out", default=None, help="write the time series to this CSV file")
    p.add_argument("--transient-s", type=float, default=0.0, help="ignore this initial time in the summary [s]")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.set_defaults(handler=_cmd_run)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.handler(args)
    except (ConfigError, CliError) as exc:
        print(f"ship-sim: error: {exc}", file=sys.stderr)
        return 2
    except SimulationDiverged as exc:
        print(f"ship-sim: error: {exc}", file=sys.stderr)
        return 1
    except (ValueError, RuntimeError) as exc:
        print(f"ship-sim: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("ship-sim: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
