"""The memory force's forward-speed moments stay bounded on slow motion and vanish on steady motion.

The ro-ro at Fn 0.21 (its own corner and kernels). Before the speed moments acted on the wave-frequency motion
only, a pitch offset held for 10⁴ s gave a pitch moment growing linearly to 3.8e9 N·m (the truncation residue
∫K33 times U² ∫θ dt), the negative stiffness that made 3-hour runs at speed diverge.
"""

import math

import numpy as np
import pytest

from ship_sim_ros.physics.dynamics.assembly import wave_frequency_corner, zero_speed_retardation
from ship_sim_ros.physics.hydrodynamics.radiation import MemoryForce
from ship_sim_ros.physics.hydrodynamics.strip_theory import StripTheory
from ship_sim_ros.physics.vessel.hydrostatics import HydrostaticModel

DT = 0.1


@pytest.fixture(scope="module")
def roro_at_speed(roro):
    eq = HydrostaticModel(roro).equilibrium()
    strip = StripTheory(roro, equilibrium=eq)
    return (zero_speed_retardation(strip), roro.speed_from_froude(0.21), eq, wave_frequency_corner(strip),
            strip)


def _memory(roro_at_speed):
    retardation, speed, eq, corner, _ = roro_at_speed
    return MemoryForce(retardation, DT, forward_speed=speed, equilibrium_pitch=eq.pitch, corner=corner)


def _held(memory, start, held, duration, probes):
    """Reset on ``start``, then hold ``held`` for ``duration`` s; the loads at the ``probes`` times."""
    memory.reset(start, 0.0)
    loads, t = {}, 0.0
    for k in range(1, int(round(duration / DT)) + 1):
        t = k * DT
        memory.advance(held, t)
        if k in probes:
            loads[k] = memory.force(held, t)
    return loads


def _calm_state(speed, eq):
    state = np.zeros(12)
    state[2], state[4], state[6] = eq.z, eq.pitch, speed
    return state


def test_held_pitch_offset_gives_a_settled_bounded_moment(roro_at_speed):
    """0.5° of pitch held for 10⁴ s with G level (w = U tan θ): the loads settle to constants."""
    retardation, speed, eq, _, _ = roro_at_speed
    memory = _memory(roro_at_speed)
    start = _calm_state(speed, eq)
    held = start.copy()
    held[4] += math.radians(0.5)
    held[6], held[8] = speed * math.cos(held[4]), speed * math.sin(held[4])
    probes = (50000, 75000, 100000)
    loads = _held(memory, start, held, 1e4, probes)
    pitch = [loads[k][4] for k in probes]
    print(f"held pitch: pitch moment at 5000, 7500, 10000 s: {pitch} N·m")
    # Settled: the last quarter moved by less than 1e-6 of the moment.
    assert abs(pitch[2] - pitch[1]) < 1e-6 * abs(pitch[2])
    assert abs(pitch[2] - pitch[0]) < 1e-3 * abs(pitch[2])
    # Bounded by the zero-speed law's steady load on w = U θ: the residue ∫K, nothing growing with time.
    residue = np.trapezoid(retardation.kernels, retardation.times, axis=0)
    w = speed * math.radians(0.5)
    assert abs(loads[100000][2]) <= 1.01 * abs(residue[2, 2] * w)
    assert abs(pitch[2]) <= 1.01 * abs(residue[4, 2] * w)


def test_held_heave_offset_gives_a_settled_bounded_moment(roro_at_speed):
    _, speed, eq, _, _ = roro_at_speed
    memory = _memory(roro_at_speed)
    start = _calm_state(speed, eq)
    held = start.copy()
    held[2] += 0.2
    loads = _held(memory, start, held, 1e4, (50000, 100000))
    np.testing.assert_allclose(loads[100000], loads[50000], rtol=0, atol=1e-6)


@pytest.mark.parametrize("dof, value", [(7, 0.5), (11, -0.01)])
def test_steady_drift_and_turn_meet_no_speed_moment(roro_at_speed, dof, value):
    """A steady drift (v 0.5 m/s) or turn (r −0.01 rad/s) at speed: the loads are the zero-speed law's, with no
    Munk moment (that one is in the manoeuvring derivatives)."""
    retardation, speed, eq, _, _ = roro_at_speed
    state = _calm_state(speed, eq)
    state[dof] = value
    duration = 600.0  # the turn: 6 rad of heading
    probe = int(duration / DT)
    load = _held(_memory(roro_at_speed), state, state, duration, (probe,))[probe]
    zero_speed = _held(MemoryForce(retardation, DT), state, state, duration, (probe,))[probe]
    a_inf = retardation.added_mass_infinity
    s = _memory(roro_at_speed).velocities(state)
    munk = speed * (abs(a_inf[1, 1] * s[0]) + abs(a_inf[1, 5] * s[4]) + abs(a_inf[5, 5] * s[4]))
    print(f"steady {('drift', 'turn')[dof == 11]}: yaw load {load[5]:.4g} N·m, zero-speed law {zero_speed[5]:.4g}, "
          f"Munk moment scale {munk:.4g}")
    np.testing.assert_allclose(load, zero_speed, rtol=0, atol=1e-9 * munk)


def test_speed_moments_reproduce_stf_at_wave_frequency(roro_at_speed):
    """A regular heave, pitch, sway and yaw oscillation at ω = 0.6 rad/s: the pitch speed moment equals STF's
    ``−(ΔZ53 z + ΔZ55 θ)`` (the high-pass shifts it by 2a/ω in phase), and the yaw moment equals STF's
    ``−(ΔZ62 y + ΔZ64 φ + ΔZ66 ψ)`` less its zero-frequency value ``−U A_2·(0) s``, from the strip coefficients."""
    retardation, speed, eq, corner, strip = roro_at_speed
    omega = 0.6
    amplitudes = np.array([0.3, 0.2, 0.02, 0.01, 0.005])  # s amplitudes of v, w, φ̇, θ̇, ψ̇ (cos ωt)
    with_speed = _memory(roro_at_speed)
    zero_speed = MemoryForce(retardation, DT)

    def state(t):
        out = _calm_state(0.0, eq)
        out[[7, 8, 9, 10, 11]] = amplitudes * math.cos(omega * t)
        return out

    period = 2 * math.pi / omega
    steps = int(round(40 * period / DT))
    for memory in (with_speed, zero_speed):
        memory.reset(state(0.0), 0.0)
    difference = []
    times = []
    for k in range(1, steps + 1):
        t = k * DT
        for memory in (with_speed, zero_speed):
            memory.advance(state(t), t)
        if k > steps - int(round(period / DT)) * 2:
            times.append(t)
            difference.append(with_speed.force(state(t), t) - zero_speed.force(state(t), t))
    difference = np.array(difference)
    times = np.array(times)
    phasor = 2 * np.mean(difference * np.exp(1j * omega * times)[:, None], axis=0)
    added, damping = strip.coefficients(np.array([omega]), 0.0)
    dofs = [1, 2, 3, 4, 5]
    # Time factor exp(−iωt) (x = Re(X exp(−iωt))): F⁰ = −Z x, Z = −ω²A − iωB, x = s/(−iω), ∫ dt ↔ 1/(−iω).
    z = (-omega**2 * added[0] - 1j * omega * damping[0])[np.ix_(dofs, dofs)]
    displacement = amplitudes / (-1j * omega)
    pitch_stf = speed * (z[1] @ displacement) / (-1j * omega)  # −U ∫F3⁰ dt
    a_zero = with_speed.zero_frequency_added_mass[np.ix_(dofs, dofs)]
    yaw_stf = -speed * (z[0] @ displacement) / (-1j * omega) + speed * (a_zero[0] @ amplitudes)  # U ∫F2⁰ dt + U A(0) s
    print(f"pitch moment {phasor[4]:.4g}, STF {pitch_stf:.4g}; yaw {phasor[5]:.4g}, STF less its zero-frequency "
          f"value {yaw_stf:.4g}")
    assert abs(phasor[4] - pitch_stf) < (2 * corner / omega + 0.02) * abs(pitch_stf)
    assert abs(phasor[5] - yaw_stf) < 0.02 * abs(yaw_stf)
