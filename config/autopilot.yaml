# Parameters of the autopilot node (ship_sim_ros/nodes/autopilot.py); these are its defaults.
#   ros2 run ship_sim_ros autopilot --ros-args --params-file config/autopilot.yaml -r __ns:=/ship1
# 'runtime': also changes while the node runs (ros2 param set); the others are read-only.
/**:
  ros__parameters:
    rate_hz: 10.0                # command rate on the node's clock (sim time with use_sim_time); dt = 1/rate_hz
    respond_to_state: false      # true: answer each published state (heading + odom) once (lockstep), no timer
    c1: 0.88                     # heading gain [rad/rad] (Koskinen 2012, Appendix B, test 2); runtime
    c2_s: 0.85                   # yaw-rate gain [s]; runtime
    ci_per_s: 0.0                # integral gain [1/s]; 0 = off; runtime
    max_rudder_deg: 35.0         # command saturation [deg]; runtime
    integral_limit_deg: 0.0      # bound on the integral term [deg]; 0 = max_rudder_deg; runtime
    # heading_setpoint_deg: 0.0  # ENU heading to hold [deg]; unset = the first heading received; runtime
    # use_sim_time: false        # follow /clock (the simulator's publish_clock)
