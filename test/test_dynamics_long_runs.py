"""A long run at forward speed ends bounded, with no drift of the mean attitude (the 3-hour runs are in
benchmarks/bench_long_runs.py).

Thesis test 49 (Table 2: Fn 0.21, beam seas, ω 0.35 rad/s, ζa 2.153 m), 3dof at dt 0.1 s for two hours. While the
forward-speed pitch moment convolved the unbounded time integral of the pitch, its mean grew with the run's mean
pitch, and this run left the model's range at t = 2396 s (pitch 81°).
"""

import math

import numpy as np

from ship_sim_ros.analysis.response import regular_wave_simulation

DURATION = 7200.0
DT = 0.1


def test_two_hours_in_beam_seas_at_speed_end_bounded_without_pitch_drift(roro):
    simulation, eq = regular_wave_simulation(roro, 0.35, math.radians(90.0), 2.153, roro.speed_from_froude(0.21),
                                             model="3dof", dt=DT, initial_roll=math.radians(0.5))
    n = int(round(DURATION / DT))
    pitch = np.empty(n)
    roll = np.empty(n)
    for k in range(n):
        state = simulation.step()
        pitch[k], roll[k] = state[4], state[3]
    window = int(round(1800.0 / DT))
    first, last = math.degrees(pitch[:window].mean()), math.degrees(pitch[-window:].mean())
    roll_first = np.degrees(np.abs(roll[window:2 * window])).max()
    roll_last = np.degrees(np.abs(roll[-window:])).max()
    print(f"mean pitch first half hour {first:.4f}°, last {last:.4f}° (equilibrium {math.degrees(eq.pitch):.4f}°); "
          f"roll amplitude {roll_first:.2f}° then {roll_last:.2f}°")
    assert abs(last - first) < 0.1
    assert abs(last - math.degrees(eq.pitch)) < 1.0
    assert roll_last < 1.5 * roll_first  # the roll near its resonance settles slowly, but does not grow on
