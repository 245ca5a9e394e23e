"""Runtime parameter checks without ROS (node_support.check_changes); the pacing is in test_runtime_pacing.py.

What ``ros2 param set`` gets from the simulator and the autopilot is decided here: which parameters may change
while a node runs, and the one-line reason for a refused value. The DDS tests (test_nodes_simulator.py,
test_nodes_autopilot.py) check that the nodes answer with these reasons and use the accepted values.
"""

from __future__ import annotations

import math

import pytest

from ship_sim_ros.nodes import autopilot, simulator
from ship_sim_ros.nodes.node_support import Param, ParameterError, check_changes

SIMULATOR_DYNAMIC = {"mode", "real_time_factor"}
AUTOPILOT_DYNAMIC = {"c1", "c2_s", "ci_per_s", "max_rudder_deg", "integral_limit_deg", "heading_setpoint_deg"}
AUTOPILOT_TABLE = (*autopilot.PARAMETERS, autopilot.SETPOINT_PARAMETER)


def test_which_parameters_change_at_runtime():
    """README: the simulator's mode and real_time_factor, the autopilot's gains, limits and set-point."""
    assert {p.name for p in simulator.PARAMETERS if p.dynamic} == SIMULATOR_DYNAMIC
    assert {p.name for p in AUTOPILOT_TABLE if p.dynamic} == AUTOPILOT_DYNAMIC


def test_accepted_changes_are_checked_and_converted():
    assert check_changes(simulator.PARAMETERS, [("mode", "fast"), ("real_time_factor", 3)]) == {
        "mode": "fast", "real_time_factor": 3.0}
    values = check_changes(AUTOPILOT_TABLE, [("c1", 1), ("c2_s", 2.5), ("heading_setpoint_deg", -90)])
    assert values == {"c1": 1.0, "c2_s": 2.5, "heading_setpoint_deg": -90.0}
    assert isinstance(values["c1"], float)
    # Parameters the node does not own (rclpy's use_sim_time) are left to their owner.
    assert check_changes(AUTOPILOT_TABLE, [("use_sim_time", True)]) == {}


@pytest.mark.parametrize(("table", "name", "value", "words"), [
    (simulator.PARAMETERS, "real_time_factor", math.nan, "got nan"),
    (simulator.PARAMETERS, "real_time_factor", math.inf, "got inf"),
    (simulator.PARAMETERS, "real_time_factor", -2.0, "> 0 and <= 1000"),
    (simulator.PARAMETERS, "real_time_factor", 0.0, "got 0.0"),
    (simulator.PARAMETERS, "real_time_factor", 1e30, "got 1e+30"),
    (simulator.PARAMETERS, "real_time_factor", "fast", "expected a number"),
    (simulator.PARAMETERS, "real_time_factor", True, "got True"),
    (simulator.PARAMETERS, "mode", "warp", "one of realtime, fast, rtf, got 'warp'"),
    (simulator.PARAMETERS, "mode", 1, "got 1"),
    (simulator.PARAMETERS, "mode", None, "cannot be unset"),
    (AUTOPILOT_TABLE, "c1", math.nan, "expected a number >= 0 and <= 100, got nan"),
    (AUTOPILOT_TABLE, "c1", -0.5, "got -0.5"),
    (AUTOPILOT_TABLE, "c1", 1e30, "got 1e+30"),
    (AUTOPILOT_TABLE, "c2_s", -math.inf, "got -inf"),
    (AUTOPILOT_TABLE, "ci_per_s", "high", "got 'high'"),
    (AUTOPILOT_TABLE, "max_rudder_deg", 0.0, "> 0 and <= 90"),
    (AUTOPILOT_TABLE, "max_rudder_deg", 180.0, "got 180.0"),
    (AUTOPILOT_TABLE, "heading_setpoint_deg", 1e30, ">= -360 and <= 360"),
    (AUTOPILOT_TABLE, "heading_setpoint_deg", None, "cannot be unset"),
])
def test_refused_values_name_the_parameter_and_the_expectation(table, name, value, words):
    with pytest.raises(ParameterError) as refused:
        check_changes(table, [(name, value)])
    reason = str(refused.value)
    assert reason.startswith(f"parameter '{name}'") and words in reason
    assert "\n" not in reason


@pytest.mark.parametrize(("table", "name", "value"), [
    (simulator.PARAMETERS, "dt", 0.01), (simulator.PARAMETERS, "scenario", "scenarios/default.yaml"),
    (simulator.PARAMETERS, "lockstep", True), (AUTOPILOT_TABLE, "rate_hz", 20.0),
    (AUTOPILOT_TABLE, "respond_to_state", True),
])
def test_start_up_parameters_are_refused_at_runtime(table, name, value):
    with pytest.raises(ParameterError, match=f"parameter '{name}' cannot change while the node runs"):
        check_changes(table, [(name, value)])


def test_one_bad_value_refuses_the_whole_request():
    with pytest.raises(ParameterError, match="c2_s"):
        check_changes(AUTOPILOT_TABLE, [("c1", 0.5), ("c2_s", math.nan)])


def test_start_up_checks_take_the_maximum_too():
    """The same bounds hold in a params file or ``-p`` at start-up (Param.coerce)."""
    param = Param("gain", "float", 1.0, "a gain", minimum=0.0, maximum=10.0)
    assert param.expectation() == "a number >= 0 and <= 10"
    assert param.coerce(10) == 10.0
    with pytest.raises(ParameterError, match="got 10.5"):
        param.coerce(10.5)
    assert Param("x", "float", 0.0, "", maximum=5.0).expectation() == "a number <= 5"


@pytest.mark.parametrize("module", ["recorder", "player", "foxglove_bridge"])
def test_nodes_without_runtime_changes_declare_every_parameter_read_only(module):
    """The recorder, the player and the bridge read their parameters once: each is declared read-only, so that
    ``ros2 param set`` is refused ("Trying to set a read-only parameter") instead of silently doing nothing."""
    import importlib

    from ship_sim_ros.nodes.node_support import declare_parameters

    class Declared:
        def __init__(self, value) -> None:
            self.value = value

    class Node:
        def __init__(self) -> None:
            self.descriptors: dict = {}

        def declare_parameter(self, name, default, descriptor):
            self.descriptors[name] = descriptor
            return Declared(default)

    params = importlib.import_module(f"ship_sim_ros.nodes.{module}").PARAMETERS
    node = Node()
    declare_parameters(node, params)
    assert node.descriptors and all(d.read_only for d in node.descriptors.values())
    assert all(d.description.endswith("; read-only: set at start-up") for d in node.descriptors.values())
