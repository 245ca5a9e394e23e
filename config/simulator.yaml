# Parameters of the simulator node (ship_sim_ros/nodes/simulator.py); these are its defaults.
#   ros2 run ship_sim_ros simulator --ros-args --params-file config/simulator.yaml -r __ns:=/ship1
# 'runtime': also changes while the node runs (ros2 param set); the others are read-only.
/**:
  ros__parameters:
    scenario: scenarios/default.yaml   # absolute, relative to the working folder, or under config/
    dt: 0.02                           # RK4 time step [s]; replaces the scenario's time_step_s
    publish_rate_hz: 0.0               # what a controller reads (odom, heading) per sim second; 0 = every step;
                                       # lockstep: every control period (each rate: a whole number of steps of dt)
    viewer_rate_hz: 10.0               # pose, twist, rudder/angle and wave/* per sim second (the recorder's /tf)
    diagnostics_rate_hz: 5.0           # wrench/*, sim/real_time_factor and sim/step_cost_s per sim second
    mode: realtime                     # realtime | fast (as fast as possible) | rtf (real_time_factor); runtime
    real_time_factor: 1.0              # sim seconds per wall second in mode rtf (at most 1000); runtime
    lockstep: false                    # advance only when the command for the published state has arrived
    lockstep_timeout_s: 1.0            # lockstep: wall time to wait for that command; 0 = forever
    control_period_s: 0.0              # lockstep: sim time between exchanges, a multiple of dt; 0 = dt
    command_timeout_s: 1.0             # sim time without a command before the policy applies; 0 = never
    command_timeout_policy: hold       # hold (keep the last command) | centre (rudder to midships)
    publish_clock: false               # publish /clock after every step (for nodes with use_sim_time)
    world_frame_id: odom               # frame of pose and odom (ENU)
    body_frame_id: base_link           # frame of twist and wrenches (body FLU, origin at G)
    wait_for_subscribers: []           # topics that need a subscriber before the first step: [pose]; ['*'] = all;
                                       # TOPIC@NODE = that node's subscription: ['*@recorder']
    duration_s: 0.0                    # stop advancing at this sim time, node stays up; 0 = never
    visual_rate_hz: 2.0                # live view: visual/hull and visual/waves markers per sim second; 0 = off
    visual_wave_size_m: 0.0            # live view: side of the wave square around G [m]; 0 = 2 ship lengths
    visual_wave_resolution: 40         # live view: wave grid points along a side (2-200)
