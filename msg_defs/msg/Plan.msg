# A complete plan for the objects not yet in their preferred receptacle. Published on /plan
# (reliable, transient local, depth 1) by the replanner; the executor adopts the newest
# revision at the next action boundary.

std_msgs/Header header
# Increases by one with every plan the replanner publishes.
uint32 revision
# The /preference revision this plan honours.
uint32 preference_revision
# The preference text it was planned from.
string preference
# Prompting strategy: few_shot, self_consistency, cot, iterative_cot, least_to_most, offline.
string strategy
# LLM backend that produced it: embedding, gemini, openai, local, scripted, replay.
string backend
# Steps to execute in order.
PlacementStep[] steps
# One line per repair the output handling made (grounding, dropped duplicates, fills).
string[] diagnostics
