"""The `planner-eval` harness: single-preference, dynamic, gate and TidyBot replay evaluations."""
