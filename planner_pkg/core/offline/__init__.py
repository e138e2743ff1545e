"""The `embedding` offline planner and the offline summariser (no generative model)."""

from planner_pkg.core.offline.planner import OfflinePlanner, choose_receptacles
from planner_pkg.core.offline.summary import offline_summary

__all__ = ['choose_receptacles', 'OfflinePlanner', 'offline_summary']
