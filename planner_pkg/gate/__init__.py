"""The semantic gate: new request, rephrasing, or rejected (pure Python, no rclpy)."""

from planner_pkg.gate.config import GateConfig, default_config
from planner_pkg.gate.gate import GateResult, SemanticGate
from planner_pkg.gate.safety import SafetyPolicy

__all__ = ['GateConfig', 'GateResult', 'SafetyPolicy', 'SemanticGate', 'default_config']
