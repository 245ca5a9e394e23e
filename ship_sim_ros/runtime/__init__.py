"""Pure-Python timing of the nodes (pacing, lockstep, command timeout), tested without ROS."""
