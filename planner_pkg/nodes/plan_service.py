"""The replanner's `get_plan` service: the latest plan it published and its latest status.

The replanner hands every /plan and /planner_status message it publishes to `PlanService`,
which answers `planner_msgs/srv/GetPlan` from those copies (`has_plan` false and an empty
plan before the first one), so a client needs no latched-topic discovery to read them.
"""

from __future__ import annotations

import copy
import threading
from typing import Optional

from planner_msgs.msg import Plan as PlanMsg
from planner_msgs.msg import PlannerStatus
from planner_msgs.srv import GetPlan
from rclpy.node import Node

from planner_pkg.nodes.common import SERVICE_GET_PLAN

__all__ = ['PlanService']


class PlanService:
    """Keep the newest /plan and /planner_status a node published; serve them on get_plan."""

    def __init__(self, node: Node) -> None:
        self._lock = threading.Lock()
        self._plan: Optional[PlanMsg] = None
        self._status: Optional[PlannerStatus] = None
        node.create_service(GetPlan, SERVICE_GET_PLAN, self._on_get_plan)

    def published_plan(self, msg: PlanMsg) -> None:
        """Remember a published plan."""
        with self._lock:
            self._plan = copy.deepcopy(msg)

    def published_status(self, msg: PlannerStatus) -> None:
        """Remember a published status."""
        with self._lock:
            self._status = copy.deepcopy(msg)

    def _on_get_plan(self, request: GetPlan.Request, response: GetPlan.Response
                     ) -> GetPlan.Response:
        with self._lock:
            response.has_plan = self._plan is not None
            if self._plan is not None:
                response.plan = copy.deepcopy(self._plan)
            if self._status is not None:
                response.status = copy.deepcopy(self._status)
            else:
                response.status.state = 'idle'
                response.status.detail = 'the replanner has published no status yet'
        return response
