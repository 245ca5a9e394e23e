"""A regular-wave run stops at its periodic state: a motion too small to matter does not hold it up.

Thesis test 30 (Table 2: Fn 0.21, head seas, ω 0.75 rad/s, ζa 3.019 m) with the 0.5° initial roll of the
campaign: heave and pitch settle within a few minutes, while the roll, forced by nothing in head seas, decays
from 0.5° towards zero and changes by more than 1 % per block for a long time. While every motion above 1e-6
of the wave amplitude had to settle, this run went on until the roll fell below that (713 s; 900 s, the limit,
unconverged, before the forward-speed radiation changed).
"""

import math

from ship_sim_ros.analysis.response import regular_wave_response
from ship_sim_ros.analysis.validation import CAMPAIGN_DT, INITIAL_ROLL_DEG, scheduled_autopilot_gains


def test_decaying_free_roll_in_head_seas_does_not_hold_up_convergence(roro):
    response = regular_wave_response(roro, 0.75, math.pi, 3.019, roro.speed_from_froude(0.21), model="5dof",
                                     dt=CAMPAIGN_DT, initial_roll=math.radians(INITIAL_ROLL_DEG),
                                     autopilot_gains=scheduled_autopilot_gains(0.21), max_duration=900.0)
    slope_deg = math.degrees(0.75**2 / roro.gravity * 3.019)
    print(f"converged {response.converged} at {response.duration:.0f} s; roll amplitude {response.roll.amp:.4f}° "
          f"(1 % of the wave slope: {0.01 * slope_deg:.3f}°), block changes {response.block_changes}")
    # Heave and pitch settle at once: the run stops within three blocks of five periods after the minimum of 20.
    period = 2 * math.pi / abs(response.encounter_omega)
    assert response.converged and response.duration <= (20 + 3 * 5) * period + CAMPAIGN_DT
    assert response.roll.amp < 0.01 * slope_deg  # the roll left out is below the floor
    assert "roll" not in response.block_changes[-1]
    # The settled motions changed by less than the tolerance over the last block.
    assert max(abs(v) for v in response.block_changes[-1].values()) < 0.01
