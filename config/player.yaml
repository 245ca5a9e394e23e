# Parameters of the `player` node (ship_sim_ros/nodes/player.py documents each one).
#   ros2 run ship_sim_ros player --ros-args --params-file config/player.yaml -p input:=out/run1
/**:
  ros__parameters:
    input: ""                      # .mcap file or bag folder (may also be given as the only argument)
    rate: 1.0                      # playback speed factor
    topics: []                     # topics to play; [] = all
    loop: false                    # start over at the end
    publish_clock: false           # publish /clock (rosgraph_msgs/msg/Clock) from the log time; false: a
                                   # recorded /clock is replayed as recorded
    clock_frequency_hz: 100.0
    start_delay_s: 0.0             # wait after creating the publishers [s]
    wait_for_subscribers_s: 0.0    # wait up to this long for a subscriber on every topic; 0 = do not wait [s]
    qos_depth: 100                 # history depth of the publishers [messages]
    ack_timeout_s: 5.0             # at the end, wait this long at most for reliable subscribers to acknowledge [s]
    realtime_priority: 0           # SCHED_FIFO priority 1-99 for millisecond timing on a loaded machine
                                   # (needs root or CAP_SYS_NICE; falls back with a warning); 0 = normal
