# The executor finished one step. Published on /action_done (reliable, depth 50).

# header.stamp: when the step ended (so stamp - wall_time is when it began).
std_msgs/Header header
# Plan revision the step came from, and its index in that plan's steps.
uint32 plan_revision
uint32 step_index
string object_name
string receptacle
# True when physics confirms the object rests inside the receptacle.
bool success
# "" on success, else e.g. unknown_object, unknown_receptacle, unreachable, grasp_failed,
# dropped, receptacle_full.
string reason
# Simulated and wall-clock seconds the step took.
float32 sim_time
float32 wall_time
# Which try of this step it was (1 = first), and true when the executor will not try the step
# again (success, or a failure after max_retries retries): the replanner acts on these.
uint32 attempt
bool final
# The receptacle the object rests in after the step, "" when in none.
string final_location
