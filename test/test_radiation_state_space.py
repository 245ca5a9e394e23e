"""The radiation memory as a state-space model (Perez & Fossen 2008) against its data and against the convolution.

The fits are of the strip-theory A(ω), B(ω) of the box barge (Lewis sections; heave-pitch uncoupled by its
fore-aft symmetry) and of the ro-ro (every coupling of a ship: sway-roll-yaw and heave-pitch). The time-domain
checks run the 3-DOF model with ``radiation: memory: state_space`` and with the convolution, everything else the
same (A∞, the filter, the speed moments).
"""

import dataclasses
import math

import numpy as np
import pytest
import yaml
from scipy.integrate import solve_ivp

from ship_sim_ros.analysis.decay import decay_analysis, simulate_decay
from ship_sim_ros.analysis.response import regular_wave_response
from ship_sim_ros.io.cache import default_cache_directory
from ship_sim_ros.io.config import ConfigError
from ship_sim_ros.io.ship_file import load_ship
from ship_sim_ros.physics.dynamics.assembly import (
    ModelOptions,
    build_wave_induced_model,
    wave_frequency_corner,
    zero_speed_retardation,
)
from ship_sim_ros.physics.dynamics.rigid_body import dof_indices
from ship_sim_ros.physics.hydrodynamics.radiation import MemoryForce
from ship_sim_ros.physics.hydrodynamics.radiation_state_space import (
    DEFAULT_FIT_ERROR,
    first_order_hold,
    identify_pair,
    identify_radiation,
)
from ship_sim_ros.physics.hydrodynamics.strip_theory import StripTheory
from ship_sim_ros.physics.sea.waves import WaveField
from ship_sim_ros.physics.vessel.hydrostatics import HydrostaticModel

DOFS = np.arange(1, 6)


def _retardation(ship):
    eq = HydrostaticModel(ship).equilibrium()
    strip = StripTheory(ship, equilibrium=eq, cache_dir=default_cache_directory())
    return zero_speed_retardation(strip), eq, strip


@pytest.fixture(scope="module")
def barge_retardation(box_barge):
    return _retardation(box_barge)[0]


@pytest.fixture(scope="module")
def roro_model(roro):
    return _retardation(roro)


def _state_space(ship):
    return dataclasses.replace(ship, radiation=dataclasses.replace(ship.radiation, memory="state_space"))


def _data(retardation):
    positive = retardation.omega > 0
    return (retardation.omega[positive], retardation.added_mass[positive], retardation.damping[positive],
            retardation.added_mass_infinity, retardation.damping_infinity)


@pytest.mark.parametrize("which", ["barge", "roro"])
def test_fit_reproduces_added_mass_and_damping_within_the_stated_error(which, barge_retardation, roro_model):
    """Every coupled pair's ``Â = A∞ + Im K̂/ω`` and ``B̂ = Re K̂`` meet (3) at the default 1 %; the diagonal pairs
    are each within 1 % RMS of their own A(ω) − A∞ and B(ω). The ro-ro has the couplings of a ship."""
    retardation = barge_retardation if which == "barge" else roro_model[0]
    omega, added, damping, a_inf, b_inf = _data(retardation)
    fits = identify_radiation(retardation, DOFS)
    expected = {(1, 1), (2, 2), (3, 3), (4, 4), (5, 5), (1, 3), (3, 1)}  # fore-aft symmetric: sway-roll only
    if which == "roro":
        expected |= {(1, 5), (5, 1), (3, 5), (5, 3), (2, 4), (4, 2)}
    assert set(fits) == expected
    for (i, j), fit in fits.items():
        response = fit.response(omega)
        b_fit = response.real + b_inf[i, j]
        a_fit = a_inf[i, j] + response.imag / omega
        b_scale = math.sqrt(np.linalg.norm(damping[:, i, i]) * np.linalg.norm(damping[:, j, j]))
        a_scale = math.sqrt(np.linalg.norm(added[:, i, i] - a_inf[i, i]) * np.linalg.norm(added[:, j, j] - a_inf[j, j]))
        errors = (np.linalg.norm(b_fit - damping[:, i, j]) / b_scale,
                  np.linalg.norm(a_fit - added[:, i, j]) / a_scale)
        print(f"{which} ({i}, {j}): order {fit.order}, B error {errors[0]:.4f}, A error {errors[1]:.4f}")
        assert max(errors) <= DEFAULT_FIT_ERROR
        assert fit.error == pytest.approx(max(errors), rel=1e-9)


def test_order_is_the_lowest_that_meets_the_stated_error(roro_model):
    """The order rises with a tighter stated error, and no order below the chosen one meets it (the roll pair of
    the ro-ro, the most resonant damping); an error no order up to the limit meets is refused."""
    retardation = roro_model[0]
    omega, added, damping, a_inf, _ = _data(retardation)
    roll = (omega, added[:, 3, 3], damping[:, 3, 3], a_inf[3, 3])
    orders = []
    for stated in (0.05, 0.01, 0.002):
        fit = identify_pair(*roll, fit_error=stated)
        print(f"stated {stated}: order {fit.order}, error {fit.error:.4g}")
        assert fit.error <= stated
        with pytest.raises(ValueError, match="above the stated error"):
            identify_pair(*roll, fit_error=stated, max_order=fit.order - 1)
        orders.append(fit.order)
    assert orders[0] < orders[1] < orders[2]
    with pytest.raises(ValueError, match=r"DOF pair \(3, 3\).*above the stated error 1e-06"):
        identify_pair(*roll, row=3, column=3, fit_error=1e-6, max_order=4)


def test_poles_stable_and_damping_passive(roro_model):
    """All poles in the left half-plane; the fitted damping ``Re K̂(jω)`` of each DOF, and the least eigenvalue of
    the coupled sway-roll-yaw and heave-pitch damping matrices, non-negative to within the stated error (of the
    peak) from 0 to 20 times the highest given frequency: the fit adds no energy (Perez & Fossen 2008, passivity)."""
    retardation = roro_model[0]
    fits = identify_radiation(retardation, DOFS)
    for fit in fits.values():
        assert np.all(fit.poles.real < 0.0)
    omega = np.linspace(1e-3, 20.0 * retardation.omega[-1], 4000)
    response = {key: fit.response(omega).real for key, fit in fits.items()}
    for group in ([1, 3, 5], [2, 4]):
        matrix = np.zeros((omega.size, len(group), len(group)))
        for a, i in enumerate(group):
            for b, j in enumerate(group):
                matrix[:, a, b] = response.get((i, j), 0.0)
        symmetric = 0.5 * (matrix + np.swapaxes(matrix, 1, 2))
        least = np.linalg.eigvalsh(symmetric)[:, 0]
        peak = max(fits[(i, i)].gain_scale for i in group)
        print(f"group {group}: least eigenvalue of Re K(jω) {least.min() / peak:.2e} of the peak")
        assert least.min() >= -DEFAULT_FIT_ERROR * peak
        for i in group:
            assert response[(i, i)].min() >= -DEFAULT_FIT_ERROR * fits[(i, i)].gain_scale


def test_state_space_kernel_matches_the_retardation_function(roro_model):
    """``K̂(t) = C e^{At} B`` against the convolution's K(t) (the cosine transform of B): RMS within 1 % of the
    diagonal peak over the kernel's length, and within 2 % at every time from 2π/ω_N on. Before that the two
    differ by what the data leave open: K(0) = (2/π) ∫ B dω depends on the damping beyond the last frequency ω_N,
    which the convolution extends as ω⁻³ and the fit as ω⁻²."""
    retardation = roro_model[0]
    times = retardation.times
    late = times >= 2 * math.pi / retardation.omega[-1]
    for (i, j), fit in identify_radiation(retardation, DOFS).items():
        scale = math.sqrt(np.abs(retardation.kernels[:, i, i]).max() * np.abs(retardation.kernels[:, j, j]).max())
        error = np.abs(fit.kernel(times) - retardation.kernels[:, i, j]) / scale
        print(f"({i}, {j}): RMS {np.sqrt(np.mean(error**2)):.4f}, max late {error[late].max():.4f}, "
              f"at 0 {error[0]:.4f}")
        assert np.sqrt(np.mean(error**2)) <= 0.01
        assert error[late].max() <= 0.02


def test_first_order_hold_is_exact_for_a_linear_input():
    """(4) against an accurate ODE solution of ``ż = A z + B x`` with x linear over the step."""
    a = np.array([[-0.3, 2.0, 0.0], [-2.0, -0.3, 0.1], [0.0, 0.5, -1.0]])
    b = np.array([[1.0, 0.0], [0.5, 0.2], [0.0, -1.0]])
    h, z0, x0, x1 = 0.7, np.array([0.2, -0.1, 0.4]), np.array([0.4, 1.0]), np.array([-1.3, 0.3])
    exact = solve_ivp(lambda t, z: a @ z + b @ (x0 + (x1 - x0) * t / h), (0.0, h), z0, rtol=1e-12, atol=1e-12)
    transition, previous, new = first_order_hold(a, b, h)
    np.testing.assert_allclose(transition @ z0 + previous @ x0 + new @ x1, exact.y[:, -1], rtol=0, atol=1e-9)


def _harmonic_loads(memories, omega, amplitudes, speed, eq, dt, periods=30):
    """The memories' loads over the last two periods of a prescribed ``s = amplitudes cos ωt``, as phasors."""
    def state(t):
        out = np.zeros(12)
        out[2], out[4], out[6] = eq.z, eq.pitch, speed
        out[[7, 8, 9, 10, 11]] = amplitudes * math.cos(omega * t)
        return out

    period = 2 * math.pi / omega
    steps = int(round(periods * period / dt))
    for memory in memories:
        memory.reset(state(0.0), 0.0)
    loads, times = [], []
    for k in range(1, steps + 1):
        t = k * dt
        for memory in memories:
            memory.advance(state(t), t)
        if k > steps - 2 * int(round(period / dt)):
            times.append(t)
            # The mid-step stage too: every stage offset and stage matrix takes part.
            loads.append([[m.force(state(t), t) for m in memories],
                          [m.force(state(t + 0.5 * dt), t + 0.5 * dt) for m in memories]])
    times = np.array(times)
    loads = np.array(loads)  # (T, stage, memory, 6)
    phase = np.exp(1j * omega * times)[:, None, None, None]
    return 2 * np.mean(loads * phase, axis=0)


@pytest.mark.parametrize("omega", [0.4, 0.6, 1.0])
def test_memory_loads_equal_the_convolution_at_speed(roro_model, roro, omega):
    """The ro-ro at Fn 0.21 in a prescribed sway, heave, roll, pitch and yaw oscillation: the state-space memory's
    loads, speed moments included, equal the convolution's within 1.5 % of each load's amplitude at the step
    points and the mid-step stages (both approximate the same K(jω) to about 1 %)."""
    retardation, eq, strip = roro_model
    speed = roro.speed_from_froude(0.21)
    dt = 0.1
    memories = [MemoryForce(retardation, dt, forward_speed=speed, equilibrium_pitch=eq.pitch,
                            corner=wave_frequency_corner(strip), memory=kind)
                for kind in ("convolution", "state_space")]
    phasors = _harmonic_loads(memories, omega, np.array([0.3, 0.2, 0.02, 0.01, 0.005]), speed, eq, dt)
    for stage in range(2):
        convolution, state_space = phasors[stage]
        relative = np.abs(state_space - convolution)[1:] / np.abs(convolution)[1:]
        print(f"ω {omega} stage {stage}: relative difference of sway..yaw loads {np.round(relative, 4)}")
        assert relative.max() <= 0.015


def test_steady_drift_at_speed_meets_no_memory_load(roro_model, roro):
    """A steady drift at speed held since the start: the state-space memory's load is zero from the first step on
    (its K̂(0) = 0, and the yaw speed moment less its zero-frequency value cancels exactly), as the exact kernels'
    would be."""
    retardation, eq, strip = roro_model
    speed = roro.speed_from_froude(0.21)
    memory = MemoryForce(retardation, 0.1, forward_speed=speed, equilibrium_pitch=eq.pitch,
                         corner=wave_frequency_corner(strip), memory="state_space")
    state = np.zeros(12)
    state[2], state[4], state[6], state[7] = eq.z, eq.pitch, speed, 0.5
    memory.reset(state, 0.0)
    loads = [memory.force(state, 0.0), memory.force(state, 0.05)]
    for k in range(1, 3001):
        memory.advance(state, 0.1 * k)
        if k in (1, 10, 3000):
            loads.append(memory.force(state, 0.1 * k))
    munk = speed * retardation.added_mass_infinity[1, 1] * 0.5
    print(f"steady drift: largest memory load {np.abs(loads).max():.3g}, Munk moment scale {munk:.4g}")
    np.testing.assert_allclose(np.array(loads), 0.0, rtol=0, atol=1e-9 * munk)


def test_zero_frequency_added_mass_is_the_fits(roro_model):
    """The state-space memory's ``A(0) = A∞ − C A⁻² B`` (the mass matrix's manoeuvring block and the yaw speed
    moment take it) is its fit's ``Â(ω) = A∞ + Im K̂(jω)/ω`` at ω → 0, and in sway and yaw, where they are used,
    within 5 % of the convolution's own A(0). (Below the lowest given frequency both extrapolate; in heave, whose 2D
    added mass grows like log ω as ω → 0, they differ by half.)"""
    retardation = roro_model[0]
    state_space = MemoryForce(retardation, 0.1, memory="state_space")
    convolution = MemoryForce(retardation, 0.1)
    a_inf = retardation.added_mass_infinity
    omega = np.array([1e-5])
    for (i, j), fit in state_space._state_space.fits.items():
        limit = a_inf[i, j] + fit.response(omega).imag[0] / omega[0]
        diagonal = np.diag(state_space.zero_frequency_added_mass)
        scale = math.sqrt(abs(diagonal[i] * diagonal[j]))
        print(f"({i}, {j}): A(0) {state_space.zero_frequency_added_mass[i, j]:.5g}, fit at 0 {limit:.5g}, "
              f"convolution {convolution.zero_frequency_added_mass[i, j]:.5g}")
        assert state_space.zero_frequency_added_mass[i, j] == pytest.approx(limit, abs=1e-6 * scale)
        if {i, j} <= {1, 5}:
            assert state_space.zero_frequency_added_mass[i, j] == pytest.approx(
                convolution.zero_frequency_added_mass[i, j], abs=0.05 * scale)


def test_memory_is_a_fixed_state_that_forgets(barge_retardation):
    """The state-space memory holds a fixed state (the sum of the fits' orders), whatever the run's length, and a
    velocity pulse is forgotten: from twice the kernels' length T its load is below the convolution's truncation
    threshold (10⁻³ of the peak), and it decays at the rate of the slowest pole (the barge's 2D heave kernel decays
    slowly; the fit keeps a real pole of 31 s for it, where the convolution cuts the kernel at T = 45 s)."""
    dt = 0.05
    memory = MemoryForce(barge_retardation, dt, memory="state_space")
    model = memory._state_space
    assert model.order == sum(fit.order for fit in model.fits.values())
    assert not hasattr(memory, "_history")  # no convolution history is kept
    state = np.zeros(12)
    memory.reset(state, 0.0)
    sizes = {model._state.size}
    loads = []
    length = int(round(barge_retardation.truncation_time / dt))
    for k in range(1, 4 * length + 1):
        state[8] = state[9] = 1.0 if k <= 20 else 0.0  # a one-second pulse of heave and roll velocity
        memory.advance(state, k * dt)
        loads.append(np.abs(memory.force(state, k * dt)).max())
        sizes.add(model._state.size)
    assert sizes == {model.order}
    peak = max(loads)
    print(f"pulse: peak load {peak:.4g}, at 2 T {loads[2 * length - 1]:.3g}, at 4 T {loads[-1]:.3g}")
    assert max(loads[2 * length - 1:]) < 1e-3 * peak
    slowest = min(np.abs(fit.poles.real).min() for fit in model.fits.values())
    assert loads[-1] <= 1.05 * loads[2 * length - 1] * math.exp(-slowest * 2 * length * dt)


def test_regular_wave_motions_equal_the_convolution(box_barge):
    """Heave, roll and pitch of the box barge (3 DOF) in a bow-quartering regular wave at 0.6 rad/s, zero speed, from
    the time domain (first harmonics): the state-space memory's within 1 % of the convolution's."""
    runs = [regular_wave_response(ship, 0.6, math.radians(120.0), 0.01, 0.0,
                                  blocked_dofs=dof_indices(("surge", "sway", "yaw")), dt=0.1, block_periods=4,
                                  min_periods=12)
            for ship in (box_barge, _state_space(box_barge))]
    convolution, state_space = (run.nondimensional() for run in runs)
    for motion in ("heave", "roll", "pitch"):
        print(f"{motion}: convolution {convolution[motion]:.5f}, state space {state_space[motion]:.5f}")
        assert state_space[motion] == pytest.approx(convolution[motion], rel=0.01)


@pytest.mark.parametrize("dof, initial, duration", [("heave", 0.5, 40.0), ("roll", math.radians(5.0), 60.0)])
def test_decay_equals_the_convolution(box_barge, dof, initial, duration):
    """Heave and roll decays of the box barge (3 DOF, with its viscous roll damping): the records agree within
    0.5 % of the initial offset, and the natural periods and damping ratios within 1 %."""
    results = []
    for ship in (box_barge, _state_space(box_barge)):
        times, x, stiffness = simulate_decay(ship, dof, initial, 0.0, duration, dt=0.1)
        results.append((x, decay_analysis(times, x, stiffness, angular=dof != "heave")))
    (x_c, convolution), (x_s, state_space) = results
    ratios = (convolution.damping_ratio_at_first_amplitude, state_space.damping_ratio_at_first_amplitude)
    print(f"{dof}: periods {convolution.natural_period_s:.4f} / {state_space.natural_period_s:.4f} s, damping "
          f"ratios {ratios[0]:.4f} / {ratios[1]:.4f}")
    assert np.abs(x_s - x_c).max() <= 0.005 * abs(initial)
    assert state_space.natural_period_s == pytest.approx(convolution.natural_period_s, rel=0.01)
    assert ratios[1] == pytest.approx(ratios[0], rel=0.01)


def test_ship_file_selects_the_memory(tmp_path, config_dir, box_barge):
    """``radiation: memory: state_space`` reaches the model's memory force with its stated error; a bad choice or
    error is a one-line error naming the key."""
    data = yaml.safe_load((config_dir / "ships" / "box_barge.yaml").read_text())
    data["sections"] = "lewis"  # the section tables of the box_barge fixture, from the disk cache
    data.setdefault("radiation", {}).update(memory="state_space", memory_fit_error=0.02)
    path = tmp_path / "ship.yaml"
    path.write_text(yaml.safe_dump(data))
    ship = load_ship(path)
    assert (ship.radiation.memory, ship.radiation.memory_fit_error) == ("state_space", 0.02)
    assert load_ship(config_dir / "ships" / "box_barge.yaml").radiation.memory == "convolution"
    model = build_wave_induced_model(ship, WaveField.calm(), 0.0, 0.05, dof_indices(("surge", "sway", "yaw")),
                                     ModelOptions())
    memory = next(m for m in model.dynamics.force_models if isinstance(m, MemoryForce))
    assert memory.memory == "state_space" and memory.fit_error == 0.02
    assert all(fit.error <= 0.02 for fit in memory._state_space.fits.values())
    for key, value, expected in [("memory", "laplace", "convolution, state_space"),
                                 ("memory_fit_error", 0.0, "a number > 0"), ("memory_fit_error", 0.9, "<= 0.5")]:
        bad = yaml.safe_load((config_dir / "ships" / "box_barge.yaml").read_text())
        bad.setdefault("radiation", {})[key] = value
        path.write_text(yaml.safe_dump(bad))
        with pytest.raises(ConfigError) as error:
            load_ship(path)
        message = str(error.value)
        print(message)
        assert "\n" not in message and f"radiation.{key}" in message and expected in message
