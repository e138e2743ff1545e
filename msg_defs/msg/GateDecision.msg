# The semantic gate's verdict on one /user_feedback message. Published on /gate_decision
# (reliable, depth 10) for every message received, accepted or not.

std_msgs/Header header
# The request text after cleaning (control characters stripped).
string text
# "new" (a new preference revision follows), "rephrase" (no replan) or "rejected".
string decision
# Why: e.g. "new_assignment", "same_assignments", "empty", "too_long", "rate_limited"; the
# refusals "invalid_utf8", "instruction_like", "unsupported_language", "unknown_receptacle" and
# "unsafe" carry one sentence after a colon ("unsupported_language: this reads as Spanish (es);
# ...", "unknown_receptacle: the scene has no "dishwasher"; its receptacles are: ...").
string reason
# Best cosine similarity against the accepted texts (0 when not computed).
float32 similarity
# The earlier accepted text it matched ("" if none).
string matched
# Preference revision published because of this request (0 when none was).
uint32 preference_revision
# Unique id the gate gave this request (topic or submit_request service); two identical
# texts get different ids, in the order the gate answered them.
string request_id
# Extra flags, e.g. "instruction_like".
string[] flags
