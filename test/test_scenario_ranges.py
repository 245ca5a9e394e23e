"""Scenario files: absurd but well-formed values (gains, speeds, steep waves, time steps) are one-line errors."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
import yaml

from ship_sim_ros.io.config import ConfigError
from ship_sim_ros.io.scenario import load_scenario

CONFIG = Path(__file__).resolve().parent.parent / "config"


def _scenario(name: str = "default.yaml") -> dict:
    path = CONFIG / "scenarios" / name
    data = yaml.safe_load(path.read_text())
    data["ship"] = str((path.parent / data["ship"]).resolve())
    return data


def _load(tmp_path: Path, data: dict):
    path = tmp_path / "scenario.yaml"
    path.write_text(yaml.safe_dump(data))
    return load_scenario(path)


@pytest.mark.parametrize("edit, key", [
    (lambda d: d["control"].update(c1=1e30), "control.c1"),
    (lambda d: d["control"].update(c2_s=1e4), "control.c2_s"),
    (lambda d: d["control"].update(ci_per_s=5.0), "control.ci_per_s"),
    (lambda d: d["control"].update(mode="fixed_rudder", rudder_deg=40.0), "control.rudder_deg"),  # gear: 35 deg
    (lambda d: d.update(speed={"froude": 1.5}), "speed.froude"),
    (lambda d: d.update(speed={"speed_kn": 90.0}), "speed.speed_kn"),  # Fn 1.3 for the 135 m ro-ro
    (lambda d: d.update(heading_deg=1e4), "heading_deg"),
    (lambda d: d["sea"].update(amplitude_m=20.0), "sea.amplitude_m"),  # H/λ = 0.2 at 0.55 rad/s
    (lambda d: d["sea"].update(frequency_rad_s=100.0), "sea.frequency_rad_s"),  # a 0.06 s wave
    (lambda d: d["sea"].update(frequency_rad_s=10**400), "sea.frequency_rad_s"),
    (lambda d: d.update(time_step_s=1e-6), "time_step_s"),
    (lambda d: d.update(time_step_s=0.8), "time_step_s"),  # 14 steps per 11.4 s wave period
    (lambda d: d.update(duration_s=1e9), "duration_s"),
    (lambda d: d.update(water_depth_m=3.0), "water_depth_m"),  # less than the 5.5 m draught
    (lambda d: d["initial"].update(heave_m=50.0), "initial.heave_m"),
    (lambda d: d["control"].update(rate_hz=1000.0), "control.rate_hz"),  # faster than any autopilot
    (lambda d: d["control"].update(rate_hz=30.0), "control.rate_hz"),  # 1/30 s is no whole number of 0.05 s steps
])
def test_implausible_scenario_values_are_one_line_errors(tmp_path, edit, key):
    data = _scenario()
    edit(data)
    with pytest.raises(ConfigError) as raised:
        _load(tmp_path, data)
    message = str(raised.value)
    assert message.startswith(f"{tmp_path / 'scenario.yaml'}: {key}: expected ") and "\n" not in message


def test_miche_limit_is_shallower_in_shallow_water(tmp_path):
    """H/λ <= 0.142 tanh(kh): a 7 m wave, gentle in deep water (H/λ 0.034), breaks in 8 m of water (H_max 6.6 m)."""
    data = _scenario()
    data["sea"].update(amplitude_m=3.5, frequency_rad_s=0.55)
    assert _load(tmp_path, data).water_depth == math.inf
    data["water_depth_m"] = 8.0
    with pytest.raises(ConfigError, match="sea.amplitude_m: expected a wave height 2A below Miche"):
        _load(tmp_path, data)


def test_irregular_sea_steeper_than_dnv_limit_is_an_error(tmp_path):
    """S_p = 2π Hs/(g Tp²) <= 1/15 at Tp 8 s: Hs 6.7 m passes, 7 m does not."""
    data = _scenario("roro_irregular_beam.yaml")
    data["sea"].update(significant_height_m=6.6, peak_period_s=8.0)
    assert _load(tmp_path, data).sea.significant_height == 6.6
    data["sea"]["significant_height_m"] = 7.0
    with pytest.raises(ConfigError, match="sea.significant_height_m: expected a sea no steeper"):
        _load(tmp_path, data)


def test_infinite_water_depth_is_deep_water(tmp_path):
    data = _scenario()
    data["water_depth_m"] = math.inf  # written .inf, as the module docstring shows
    assert _load(tmp_path, data).water_depth == math.inf
    data["water_depth_m"] = math.nan
    with pytest.raises(ConfigError, match="water_depth_m: expected a number or .inf"):
        _load(tmp_path, data)


@pytest.mark.parametrize("path", sorted([*(CONFIG / "scenarios").glob("*.yaml"),
                                         *(CONFIG.parent / "test" / "data").glob("nodes_*5dof.yaml")]),
                         ids=lambda p: p.name)
def test_every_shipped_scenario_is_plausible(path):
    assert load_scenario(path).duration > 0


def test_the_sea_gives_the_frequency_and_direction_that_stand_for_it(tmp_path):
    """ω of a regular sea, the spectral peak 2π/T_p of an irregular one, none in calm water; β = ψ + μ is the
    direction of the wave field the simulation is built with."""
    from ship_sim_ros.simulation import wave_field

    default = _load(tmp_path, _scenario())
    assert default.sea.representative_frequency == 0.55
    heading = math.radians(20.0)
    assert default.sea.direction(heading) == pytest.approx(heading + math.radians(30.0), abs=1e-15)
    assert float(wave_field(default.sea, heading).direction[0]) == default.sea.direction(heading)
    irregular = _load(tmp_path, _scenario("roro_irregular_beam.yaml")).sea
    assert irregular.representative_frequency == pytest.approx(2.0 * math.pi / irregular.peak_period, rel=1e-15)
    calm = _scenario()
    calm["sea"] = {"type": "calm"}
    assert _load(tmp_path, calm).sea.representative_frequency is None


def test_the_offline_autopilot_holds_its_command_between_control_instants(tmp_path):
    """control.rate_hz 4 at a step of 0.05 s: the rudder command changes only at t = 0, 0.25, 0.5, ... s (every
    fifth step), as a controller node's command does in the simulator's lockstep; the default is 10 Hz."""
    from ship_sim_ros.simulation import build_simulation

    data = _scenario()
    assert _load(tmp_path, data).control.steps_per_command(0.05) == 2  # the default 10 Hz
    data["control"]["rate_hz"] = 4.0
    run = build_simulation(_load(tmp_path, data))
    commands = []
    for _ in range(40):
        run.simulation.step()
        commands.append(run.model.rudder.command)
    changes = [k for k in range(1, 40) if commands[k] != commands[k - 1]]
    assert changes and all(k % 5 == 0 for k in changes)
    assert len(changes) >= 5  # the autopilot did act at its instants
