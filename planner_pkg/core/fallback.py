"""Planners for a backend that fails: one that says why, one that falls back to offline.

A replanner whose LLM backend cannot be built (no API key, SDK not installed) stays up with an
`UnavailablePlanner`: every call raises the same one-sentence error, which the node puts on
`/planner_status`. `FallbackPlanner` (parameter `fallback: offline`) plans with the offline
planner whenever the backend fails, keeping part of the call's deadline for it.
"""

from __future__ import annotations

from dataclasses import replace
import logging
import threading
from typing import Callable, Mapping, Optional

from planner_pkg.core.deadline import current_deadline, deadline_scope
from planner_pkg.core.errors import LLMError, PlanCancelled, check_cancel
from planner_pkg.core.protocols import Planner
from planner_pkg.core.types import Plan, Preference, Scene

LOG = logging.getLogger(__name__)

FALLBACK_SHARE = 0.25  # of the deadline kept for the offline planner ...
FALLBACK_MAX = 3.0     # ... at most this many seconds

__all__ = ['FallbackPlanner', 'UnavailablePlanner']

OnFallback = Callable[[LLMError, Preference], None]


class UnavailablePlanner:
    """Stand in for a planner that could not be built: every call raises why."""

    def __init__(self, name: str, strategy: str, error: LLMError) -> None:
        """Remember the backend's name, its strategy and the error that stopped it."""
        self.name = name
        self.strategy = strategy
        self.error = error

    def plan(self, scene: Scene, preference: Preference,
             placed: Optional[Mapping[str, str]] = None,
             cancel: Optional[threading.Event] = None) -> Plan:
        """Raise the backend's error (a fresh instance of its class, same sentence)."""
        check_cancel(cancel)
        raise type(self.error)(str(self.error))


class FallbackPlanner:
    """Plan with `primary`; when its backend fails, tell `on_fallback` and plan offline.

    The primary gets the current deadline less a share kept for the fallback
    (`FALLBACK_SHARE` of it, at most `FALLBACK_MAX` seconds). A cancelled call is not
    planned again. The fallback plan says so in its strategy and its diagnostics.
    """

    def __init__(self, primary: Planner, make_fallback: Callable[[], Planner],
                 on_fallback: Optional[OnFallback] = None) -> None:
        """Wrap `primary`; `make_fallback()` builds the offline planner on first need."""
        self.primary = primary
        self.name = primary.name
        self.strategy = primary.strategy
        self._make_fallback = make_fallback
        self._fallback: Optional[Planner] = None
        self.on_fallback = on_fallback

    @property
    def fallback(self) -> Planner:
        """Return the offline planner, building it on first use."""
        if self._fallback is None:
            self._fallback = self._make_fallback()
        return self._fallback

    def warm_up(self) -> None:
        """Load the fallback's models now (one tiny plan), not on the first failure."""
        self.fallback.plan(Scene.of(['cup'], ['shelf']), Preference('Put the cup on the shelf.'))

    def plan(self, scene: Scene, preference: Preference,
             placed: Optional[Mapping[str, str]] = None,
             cancel: Optional[threading.Event] = None) -> Plan:
        """Return the primary's plan, or the offline plan when the primary's backend failed."""
        deadline = current_deadline()
        share = min(FALLBACK_MAX, FALLBACK_SHARE * deadline.seconds)
        primary = deadline if deadline.at is None else replace(
            deadline, at=deadline.at - share, seconds=deadline.seconds - share,
            label=f'{deadline.label} (less {share:g} s kept for the offline fallback)')
        try:
            with deadline_scope(primary):
                return self.primary.plan(scene, preference, placed=placed, cancel=cancel)
        except PlanCancelled:
            raise
        except LLMError as exc:
            check_cancel(cancel)
            LOG.warning('the %s backend failed (%s); planning with the offline planner',
                        self.primary.name, exc)
            if self.on_fallback is not None:
                self.on_fallback(exc, preference)
            plan = self.fallback.plan(scene, preference, placed=placed, cancel=cancel)
            plan.strategy = 'fallback'
            plan.diagnostics.add('fallback', f'{self.primary.name} failed: {exc}')
            return plan
