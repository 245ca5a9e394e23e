"""``ship-sim bench``: the speed measurements of the project, printed (benchmarks/ runs them too).

Cases, each timed with this process pinned to one core (:func:`pin_to_one_core`), with the best of a few
repetitions where it is short:

* (a) the SSPA 2733 ro-ro in a regular beam wave (μ 90°, ω 0.55 rad/s, ζa 1.5 m) with the full 5-DOF unified model
  (nonlinear Froude-Krylov, memory, diffraction, Ikeda roll damping, MMG hull and rudder, autopilot), dt 0.05 s:
  the real-time factor ``simulated time / wall time``;
* (b) the same in a 100-component short-crested JONSWAP sea (Hs 3 m, Tp 10 s, s = 10);
* (c) the KVLCC2 35° turning circle in calm water with the 3-DOF MMG model, ours against the ``shipmmg`` package
  solving the same model with the same parameters in this process (``x_G = 0`` and the exponential wake, where the
  two models coincide, see test_manoeuvring_mmg.py): the time ratio and the largest distance between the two
  midship tracks, over L. Ours is the compiled (numba) fixed-step RK4 at dt 0.2 s (why that step: see
  :func:`turning_circle_against_shipmmg`), timed warm; the first call, which compiles or loads numba's cache, is
  reported apart;
* (d) start-up, from a fresh ``python`` process to the first step of the default scenario, with the strip-theory
  cache cold (an empty ``$SHIP_SIM_CACHE``) and warm, both with numba's compiled kernels cached; once with
  both caches empty (``$NUMBA_CACHE_DIR`` too: a start that compiles every kernel it reaches); and the
  installation's ``ship-sim compile`` (:mod:`ship_sim_ros.precompile`) into empty caches, timed, with the first
  start after it.

The simulator node's jitter at 100 Hz is measured by ``benchmarks/bench_simulator_jitter.py`` (it needs DDS).
"""

from __future__ import annotations

import math
import os
import subprocess
import sys
import tempfile
import time
from dataclasses import replace

import numpy as np

__all__ = ["real_time_factor", "turning_circle_against_shipmmg", "startup_time", "shipmmg_parameters", "run_all",
           "pin_to_one_core"]


def real_time_factor(sea: str = "regular", duration: float = 120.0, warmup: float = 10.0) -> dict[str, float]:
    """Case (a) (``sea="regular"``) or (b) (``sea="irregular"``): RTF of the 5-DOF ro-ro at dt 0.05 s."""
    from .io.cache import default_cache_directory
    from .io.config import package_config_dir
    from .io.ship_file import load_ship
    from .physics.common.kinematics import initial_state
    from .physics.control.autopilot import AutopilotController, HeadingAutopilot
    from .physics.dynamics.assembly import build_model
    from .physics.dynamics.rigid_body import Simulation
    from .physics.sea.spectra import irregular_sea
    from .physics.sea.waves import WaveField

    ship = load_ship(package_config_dir() / "ships" / "sspa2733_roro.yaml")
    speed = ship.speed_from_froude(0.21)
    if sea == "regular":
        waves = WaveField.regular(1.5, 0.55, math.radians(90.0))
    else:
        waves = irregular_sea("jonswap", 3.0, 10.0, math.radians(90.0), spreading_s=10.0, n_components=100, seed=1)
    dt = 0.05
    built = build_model(ship, waves, speed, dt, "5dof", cache_dir=default_cache_directory())
    eq = built.equilibrium
    state = initial_state(eq, speed=speed)
    simulation = Simulation(built.dynamics, state, dt=dt,
                            controllers=[AutopilotController(HeadingAutopilot(), built.rudder)])
    for _ in range(int(warmup / dt)):
        simulation.step()
    n = int(duration / dt)
    start = time.perf_counter()
    for _ in range(n):
        simulation.step()
    wall = time.perf_counter() - start
    return {"real_time_factor": n * dt / wall, "step_us": 1e6 * wall / n, "components": float(waves.n_components),
            "simulated_s": n * dt}


def shipmmg_parameters(shipmmg_3dof, model, x_g: float, breadth: float):
    """``shipmmg`` parameter objects of an :class:`analysis.manoeuvres.MMGManoeuvringModel` with G at ``x_g``."""
    h, p, r = model.hull, model.propeller, model.rudder
    length, draught = model.length, model.draught
    m, s = model.mass, 0.5 * model.rho * length**2 * draught
    basic = shipmmg_3dof.Mmg3DofBasicParams(
        L_pp=length, B=breadth, d=draught, x_G=x_g, D_p=p.diameter, m=m, I_zG=m * model.yaw_radius_of_gyration**2,
        A_R=r.area, η=p.diameter / r.span, m_x=h.m_x * s, m_y=h.m_y * s, J_z=h.J_z * s * length**2,
        f_α=r.lift_gradient, ϵ=r.epsilon, t_R=r.t_R, x_R=r.x_R * length, a_H=r.a_H, x_H=r.x_H * length,
        γ_R_minus=r.gamma_minus, γ_R_plus=r.gamma_plus, l_R=r.l_R, κ=r.kappa, t_P=p.thrust_deduction,
        w_P0=p.wake_fraction, x_P=p.x_P)
    manoeuvring = shipmmg_3dof.Mmg3DofManeuveringParams(
        k_0=p.k0, k_1=p.k1, k_2=p.k2, R_0_dash=h.R0, X_vv_dash=h.X_vv, X_vr_dash=h.X_vr, X_rr_dash=h.X_rr,
        X_vvvv_dash=h.X_vvvv, Y_v_dash=h.Y_v, Y_r_dash=h.Y_r, Y_vvv_dash=h.Y_vvv, Y_vvr_dash=h.Y_vvr,
        Y_vrr_dash=h.Y_vrr, Y_rrr_dash=h.Y_rrr, N_v_dash=h.N_v, N_r_dash=h.N_r, N_vvv_dash=h.N_vvv,
        N_vvr_dash=h.N_vvr, N_vrr_dash=h.N_vrr, N_rrr_dash=h.N_rrr)
    return basic, manoeuvring


SHIPMMG_OUTPUT_STEP = 0.1
"""The output grid [s] that shipmmg is asked for (its adaptive RK45 picks its own steps), whatever our step."""


def turning_circle_against_shipmmg(duration: float = 80.0, dt: float = 0.2, repeats: int = 3) -> dict[str, float]:
    """Case (c): our 3-DOF MMG KVLCC2 35° turn against shipmmg's, same model and parameters, same process.

    Ours is :func:`~ship_sim_ros.analysis.manoeuvres.simulate_mmg_3dof`, whose RK4 loop and force kernels are
    compiled with numba (per-call Python overhead dominated it before: about 33 µs per derivative evaluation).
    shipmmg uses scipy's adaptive RK45 at its default tolerances.

    **Time step.** The step is chosen by the accuracy the comparison asks for (the same track within 0.1 % L), not
    by the 0.05 s of the 5/6-DOF cases: L/U = 7 m / 1.18 m/s ≈ 5.9 s, so 0.2 s is 30 steps per L/U, and the case
    measures its own discretisation error, ``step_error_per_L``, the largest distance between the track at ``dt``
    and at ``dt/10`` (3e-9 L at 0.2 s, 2e-10 L at 0.1 s), four orders below the 5.7e-4 L by which shipmmg's default
    RK45 tolerances set its track apart (``max_track_difference_per_L``, at our sample times from shipmmg's dense
    solution). The compiled loop costs about 0.6 µs per RK4 step (four derivative evaluations of some ten
    transcendental functions each): 800 steps at 0.1 s, the step of the earlier benches (``dt=0.1`` reproduces it,
    about 7-8× faster than shipmmg), take about 0.55 ms; 400 steps at 0.2 s about 0.3 ms. shipmmg is asked for its
    solution on the same 0.1 s grid (:data:`SHIPMMG_OUTPUT_STEP`) whatever our step, so its time is the earlier
    benches'.

    Returned: ``ours_s`` (best warm run); ``ours_first_call_s`` (the first run in this process, which includes
    numba's compilation of the kernels on a cold cache, about 1.1 s, or their loading from numba's on-disk cache,
    about 7 ms; less when an earlier case of this process already loaded some of them); ``shipmmg_s``;
    ``speed_ratio`` (shipmmg / ours, warm); ``max_track_difference_per_L``; ``step_error_per_L``; ``dt_s``.
    """
    from .analysis.manoeuvres import MMGManoeuvringModel, simulate_mmg_3dof
    from .io.config import package_config_dir
    from .io.ship_file import load_ship
    from .physics.control.schedules import constant_rudder

    try:
        import shipmmg.mmg_3dof as shipmmg_3dof
    except ImportError:
        return {"error": "shipmmg is not installed (pip install shipmmg)"}
    ship = load_ship(package_config_dir() / "ships" / "kvlcc2.yaml")
    model = MMGManoeuvringModel.from_ship(ship, 1.179)
    model = replace(model, x_g=0.0, rudder_max_rate=None,
                    propeller=replace(model.propeller, wake_model="exponential"))
    delta = math.radians(35.0)
    start = time.perf_counter()
    simulate_mmg_3dof(model, constant_rudder(delta), duration, dt)
    first_call = time.perf_counter() - start
    ours_time, theirs_time = math.inf, math.inf
    for _ in range(repeats):
        start = time.perf_counter()
        ours = simulate_mmg_3dof(model, constant_rudder(delta), duration, dt)
        ours_time = min(ours_time, time.perf_counter() - start)
    basic, manoeuvring = shipmmg_parameters(shipmmg_3dof, model, 0.0, ship.reference.get("breadth_m", ship.breadth))
    times = np.arange(0.0, duration + 0.5 * SHIPMMG_OUTPUT_STEP, SHIPMMG_OUTPUT_STEP)
    for _ in range(repeats):
        start = time.perf_counter()
        sol = shipmmg_3dof.simulate_mmg_3dof(basic, manoeuvring, times, np.full(times.size, delta),
                                             np.full(times.size, model.propeller_revolutions),
                                             u0=model.approach_speed, ρ=model.rho)
        theirs_time = min(theirs_time, time.perf_counter() - start)
    theirs = sol.sol(ours.times)
    x_mid, y_mid = ours.positions_of(0.0)
    gap = np.hypot(x_mid - theirs[3], y_mid + theirs[4])
    fine = simulate_mmg_3dof(model, constant_rudder(delta), duration, dt / 10.0)
    x_fine, y_fine = fine.positions_of(0.0)
    step_error = np.hypot(x_mid - x_fine[::10], y_mid - y_fine[::10])
    return {"ours_s": ours_time, "ours_first_call_s": first_call, "shipmmg_s": theirs_time,
            "speed_ratio": theirs_time / ours_time, "max_track_difference_per_L": float(np.max(gap)) / model.length,
            "step_error_per_L": float(np.max(step_error)) / model.length, "dt_s": float(dt)}


_STARTUP = ("import time, sys; t0 = float(sys.argv[1]); "
            "from ship_sim_ros.io.scenario import load_scenario; from ship_sim_ros.simulation import build_simulation; "
            "run = build_simulation(load_scenario('scenarios/default.yaml')); run.simulation.step(); "
            "print(time.time() - t0)")


def startup_time() -> dict[str, float]:
    """Case (d): seconds from launching ``python`` to the first step: strip-theory cache cold and warm (numba's
    cache warm), and both caches cold (``numba_cold``: every kernel compiled at the start); then the installation's
    ``ship-sim compile`` into empty caches (``install_compile_s``, on every CPU this process may use) and the first
    start after it (``after_install_s``)."""
    out = {}
    with tempfile.TemporaryDirectory() as cache, tempfile.TemporaryDirectory() as numba_cache, \
            tempfile.TemporaryDirectory() as installed:
        after_install = {"SHIP_SIM_CACHE": os.path.join(installed, "cache"),
                         "NUMBA_CACHE_DIR": os.path.join(installed, "numba")}
        runs = (("cold", {"SHIP_SIM_CACHE": cache}), ("warm", {"SHIP_SIM_CACHE": cache}),
                ("numba_cold", {"SHIP_SIM_CACHE": os.path.join(cache, "fresh"), "NUMBA_CACHE_DIR": numba_cache}))
        for label, variables in runs:
            out[f"{label}_s"] = _seconds_to_first_step(variables)
        start = time.perf_counter()
        subprocess.run([sys.executable, "-m", "ship_sim_ros.cli", "compile", "--quiet"], capture_output=True,
                       env=dict(os.environ, **after_install), check=True, preexec_fn=_all_cores)
        out["install_compile_s"] = time.perf_counter() - start
        out["after_install_s"] = _seconds_to_first_step(after_install)
    return out


def _seconds_to_first_step(variables: dict[str, str]) -> float:
    """Seconds from launching ``python`` (with ``variables`` in its environment) to the default scenario's first
    step."""
    start = time.time()
    result = subprocess.run([sys.executable, "-c", _STARTUP, repr(start)], capture_output=True, text=True,
                            env=dict(os.environ, **variables), check=True)
    return float(result.stdout.strip().splitlines()[-1])


def _all_cores() -> None:
    """Undo :func:`pin_to_one_core` in a child: an installation's compile step runs on every CPU."""
    if hasattr(os, "sched_setaffinity"):
        try:
            os.sched_setaffinity(0, range(os.cpu_count() or 1))
        except OSError:  # some CPUs are not this container's: keep the one core
            pass


def pin_to_one_core() -> int | None:
    """Restrict this process (and the threads of its BLAS) to one CPU, as the targets are stated; its number."""
    if not hasattr(os, "sched_setaffinity"):
        return None
    core = min(os.sched_getaffinity(0))
    os.sched_setaffinity(0, {core})
    return core


def run_all(quick: bool = False) -> dict[str, dict]:
    """All cases, on one core; ``quick`` shortens the runs (for a smoke test)."""
    duration = 20.0 if quick else 120.0
    pin_to_one_core()
    return {"a_regular_beam_5dof": real_time_factor("regular", duration),
            "b_irregular_100_components_5dof": real_time_factor("irregular", duration),
            "c_kvlcc2_turn_vs_shipmmg": turning_circle_against_shipmmg(repeats=1 if quick else 3),
            "d_startup": startup_time()}
