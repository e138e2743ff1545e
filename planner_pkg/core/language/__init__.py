"""The language layer: the speech and chat front end every reader of requests shares.

`normalize(text, receptacles, objects)` turns a request as spoken or typed into the plain
request it makes, and says what it rewrote (`Normalized.rewrites`).
"""

from planner_pkg.core.language.normalize import Normalized, Rewrite, normalize

__all__ = ['Normalized', 'normalize', 'Rewrite']
