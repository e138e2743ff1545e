# The user's current preference. Published on /preference (reliable, transient local, depth 1)
# by the summarizer (revision 0, source "summary") and then by the semantic gate on every
# accepted new request (source "feedback").

# Increases by one with every accepted change; 0 is the summary of the examples.
uint32 revision
# The merged, current preference in plain language (all accepted texts, oldest first).
string text
# "summary" (from example placements) or "feedback" (a user request accepted by the gate).
string source
# Every accepted text, oldest first: history[0] is the original preference.
string[] history
# Example placements the summary was made from (parallel arrays), for nearest-neighbour use.
string[] example_objects
string[] example_receptacles
# The rules of the history, oldest first, each with the revision and the words it came from;
# those later requests override are marked in_force=false (the rest is the effective
# preference). Filled by the semantic gate; empty on the summarizer's revision 0.
PreferenceRule[] rules
