# Parameters of the `recorder` node (ship_sim_ros/nodes/recorder.py documents each one).
#   ros2 run ship_sim_ros recorder --ros-args -r __ns:=/ship1 --params-file config/recorder.yaml -p output:=out/run1
/**:
  ros__parameters:
    output: ""                     # bag folder to create; "" = ship_sim_<date>-<time> in the working folder
    topics: []                     # topics to record (relative: in the node's namespace); [] = all in it + /clock
    exclude_topics: []             # never recorded (besides /rosout and /parameter_events)
    discovery_period_s: 0.2        # how often to look for new topics [s]
    flush_period_s: 1.0            # close the open chunk and flush: a kill -9 loses at most this much [s]
    chunk_size_bytes: 1048576      # uncompressed chunk size [bytes]
    compression: zstd              # zstd, lz4 or none
    max_file_size_bytes: 0         # start a new file before one exceeds this size; 0 = never [bytes]
    max_file_duration_s: 0.0       # start a new file after this much log time; 0 = never [s]
    fsync: false                   # also fsync at each flush (survives power loss, slower)
    qos_depth: 0                   # history depth of the subscriptions; 0 = keep all (no loss in bursts)
    drain_timeout_s: 5.0           # at SIGINT/SIGTERM, keep taking queued messages this long at most [s]
    log_time: receive              # MCAP log time: receive (when taken) or header (the header stamp; the latest
                                   # /clock for messages without a header: a simulation's log in sim time)
    tf:
      enabled: true                # write /tf (tf2_msgs/msg/TFMessage) composed from the recorded pose
      source_topics: ["odom", "pose"]   # nav_msgs/Odometry or geometry_msgs/PoseStamped; first recorded wins
      parent_frame: odom
      child_frame: base_link
    marker:
      enabled: true                # write the hull outline (visualization_msgs/msg/Marker, LINE_LIST)
      topic: hull_marker
      period_s: 1.0
      line_width_m: 0.3
    hull:
      ship_file: ships/sspa2733_roro.yaml   # dimensions from this ship file (config/ or absolute); "" = below
      length_m: 135.0
      breadth_m: 25.09
      depth_m: 15.0
      draught_m: 5.495
      kg_m: 12.22
      lcg_m: 63.82
