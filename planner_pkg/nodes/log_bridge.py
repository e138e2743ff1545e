"""Route the core's Python `logging` records to ROS loggers, and quiet third-party output.

The core (planner, gate, LLM backends, sim_bridge) logs through stdlib `logging`, as a pure
library should. In a node those records must reach the node's logger: its severity, its
name, the console format and `/rosout`. `bridge_logging(routes)` installs one handler on the
`planner_pkg` and `sim_bridge` loggers that sends each record to the ROS logger of the
longest matching module prefix (one node per process: route '' to it; `bringup` routes each
part of the core to the node that owns it).
"""

from __future__ import annotations

import logging
import os
from typing import Dict, Optional

from rclpy.impl.rcutils_logger import RcutilsLogger

LIBRARY_LOGGERS = ('planner_pkg', 'sim_bridge')

# Environment read by transformers, huggingface_hub and tqdm when they are imported.
QUIET_ENV = {'TRANSFORMERS_VERBOSITY': 'error', 'HF_HUB_DISABLE_PROGRESS_BARS': '1',
             'TQDM_DISABLE': '1', 'TOKENIZERS_PARALLELISM': 'false'}
_QUIET_LOGGERS = ('transformers', 'sentence_transformers', 'huggingface_hub', 'urllib3',
                  'httpx', 'google_genai', 'openai')


class RosLogHandler(logging.Handler):
    """Send `logging` records to ROS loggers, chosen by the record's module prefix."""

    def __init__(self, routes: Dict[str, RcutilsLogger]) -> None:
        super().__init__(level=logging.DEBUG)
        self.routes = sorted(routes.items(), key=lambda kv: -len(kv[0]))

    def logger_for(self, name: str) -> Optional[RcutilsLogger]:
        """Return the ROS logger of the longest route that prefixes `name`."""
        for prefix, logger in self.routes:
            if not prefix or name == prefix or name.startswith(prefix + '.'):
                return logger
        return None

    def emit(self, record: logging.LogRecord) -> None:
        """Log the record at its severity, its module named in brackets."""
        logger = self.logger_for(record.name)
        if logger is None:
            return
        try:
            text = f'[{record.name}] {record.getMessage()}'
            if record.exc_info and record.exc_info[1] is not None:
                text += f': {record.exc_info[1]!r}'
            if record.levelno >= logging.ERROR:
                logger.error(text)
            elif record.levelno >= logging.WARNING:
                logger.warning(text)
            elif record.levelno >= logging.INFO:
                logger.info(text)
            else:
                logger.debug(text)
        except Exception:  # noqa: BLE001 - a log line must never break the caller
            self.handleError(record)


def bridge_logging(routes: Dict[str, RcutilsLogger], level: int = logging.INFO) -> None:
    """Send `planner_pkg.*` and `sim_bridge.*` records at `level` and above to `routes`."""
    for name in LIBRARY_LOGGERS:
        library = logging.getLogger(name)
        for handler in list(library.handlers):
            if isinstance(handler, RosLogHandler):
                library.removeHandler(handler)
        library.addHandler(RosLogHandler(routes))
        library.setLevel(level)
        library.propagate = False


def quiet_libraries() -> None:
    """Turn off progress bars and chatty INFO logs of model and HTTP libraries."""
    for key, value in QUIET_ENV.items():
        os.environ.setdefault(key, value)
    for name in _QUIET_LOGGERS:
        logging.getLogger(name).setLevel(logging.WARNING)
