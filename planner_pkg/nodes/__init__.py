"""The ROS 2 nodes of planner_pkg (thin: messages in, core calls, messages out)."""
