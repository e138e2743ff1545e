# What the replanner is doing. Published on /planner_status (reliable, transient local, depth 1).
# The executor waits at the action boundary (bounded) while state is "planning".

string STATE_IDLE=idle
string STATE_PLANNING=planning
string STATE_READY=ready
string STATE_FAILED=failed

std_msgs/Header header
# idle, planning, ready or failed.
string state
# Plan revision that is ready, or the last published one while planning or failed.
uint32 revision
# Preference revision being planned for (planning) or honoured (ready).
uint32 preference_revision
# Human-readable detail: backend, strategy, error message on failure.
string detail
# Objects the robot gave up on after retries (grasp_failed, unreachable, dropped, unknown):
# "object: reason" each; they need a person and are left out of plans until they move.
string[] needs_help
