"""Service calls from a test probe, the way the ROS 2 command line makes them.

- :func:`set_parameters` is ``ros2 param set``: a client of ``<node>/set_parameters`` (rcl_interfaces/srv/
  SetParameters), one result (``successful``, ``reason``) per parameter.
- :func:`get_parameters` is ``ros2 param get``.
- :func:`trigger` is ``ros2 service call <service> std_srvs/srv/Trigger``.

Every call waits for the service to be there and for its answer on the future, spinning the probe
(:meth:`ros_harness.Probe.wait_for`, which fails with the node logs on a timeout).
"""

from __future__ import annotations

from typing import Any

from ros_harness import Probe


def _call(probe: Probe, service_type: Any, name: str, request: Any, timeout: float) -> Any:
    clients = probe.__dict__.setdefault("_service_clients", {})
    client = clients.get((service_type, name))
    if client is None:
        client = clients[(service_type, name)] = probe.node.create_client(service_type, name)
    probe.wait_for(client.service_is_ready, timeout, f"the service {name}")
    future = client.call_async(request)
    probe.wait_for(future.done, timeout, f"the answer of {name}")
    return future.result()


def parameter_message(name: str, value: Any) -> Any:
    """rcl_interfaces/msg/Parameter of a Python value (its type as ``ros2 param set`` infers it); None: unset."""
    from rclpy.parameter import Parameter

    if value is None:
        return Parameter(name, Parameter.Type.NOT_SET).to_parameter_msg()
    return Parameter(name, value=value).to_parameter_msg()


def set_parameters(probe: Probe, node: str, values: dict[str, Any], timeout: float = 10.0) -> dict[str, Any]:
    """Set ``values`` on ``node`` (its fully qualified name) in one request; the result of each, by name."""
    from rcl_interfaces.srv import SetParameters

    request = SetParameters.Request(parameters=[parameter_message(name, value) for name, value in values.items()])
    response = _call(probe, SetParameters, f"{node}/set_parameters", request, timeout)
    assert len(response.results) == len(values)
    return dict(zip(values, response.results))


def set_parameter(probe: Probe, node: str, name: str, value: Any, timeout: float = 10.0) -> Any:
    """``ros2 param set <node> <name> <value>``: the SetParametersResult."""
    return set_parameters(probe, node, {name: value}, timeout)[name]


def get_parameters(probe: Probe, node: str, names: list[str], timeout: float = 10.0) -> dict[str, Any]:
    """The current values of ``names`` on ``node`` (None for a parameter that is not set)."""
    from rcl_interfaces.srv import GetParameters
    from rclpy.parameter import parameter_value_to_python

    response = _call(probe, GetParameters, f"{node}/get_parameters", GetParameters.Request(names=names), timeout)
    return {name: parameter_value_to_python(value) for name, value in zip(names, response.values)}


def trigger(probe: Probe, service: str, timeout: float = 10.0) -> Any:
    """Call a std_srvs/srv/Trigger service; its response (``success``, ``message``)."""
    from std_srvs.srv import Trigger

    return _call(probe, Trigger, service, Trigger.Request(), timeout)
