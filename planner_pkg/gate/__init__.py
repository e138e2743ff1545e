"""The semantic gate: new request, rephrasing, or rejected (pure Python, no rclpy)."""

from planner_pkg.gate.config import GateConfig, default_config
from planner_pkg.gate.gate import GateResult, SemanticGate
from planner_pkg.gate.safety import SafetyPolicy

__all__ = ['GateConfig', 'GateResult', 'SafetyPolicy', 'SemanticGate', 'default_config',
           'run_gate_eval']


def run_gate_eval(pairs, config=None):
    """Evaluate the gate on sentence pairs (see `planner_pkg.gate.evaluation.run_gate_eval`)."""
    from planner_pkg.gate.evaluation import run_gate_eval as _run

    return _run(pairs, config)
