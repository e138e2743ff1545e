"""Find the package's `config/` files: the one place that knows the install layout.

A name resolves, in this order, under:
1. `$PLANNER_CONFIG_DIR` (an override for a whole folder of config files);
2. `share/planner_pkg/config/` of the installed package, found through the ament index
   (`ament_index_python`, present wherever rclpy is; `AMENT_PREFIX_PATH` says where);
3. `config/` of the source tree this module was loaded from (a checkout without install).
An absolute path or one that exists relative to the working directory is taken as given.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import List, Optional

PACKAGE = 'planner_pkg'

__all__ = ['config_dirs', 'config_path', 'find_config', 'PACKAGE']


def _share_config() -> Optional[Path]:
    try:
        from ament_index_python.packages import PackageNotFoundError, get_package_share_directory
    except ImportError:  # no ROS at all: only the override and the source tree
        return None
    try:
        return Path(get_package_share_directory(PACKAGE)) / 'config'
    except (PackageNotFoundError, ValueError, LookupError):
        return None


def config_dirs() -> List[Path]:
    """Return the folders searched for config files, first match wins."""
    dirs = []
    override = os.environ.get('PLANNER_CONFIG_DIR')
    if override:
        dirs.append(Path(override))
    share = _share_config()
    if share is not None:
        dirs.append(share)
    dirs.append(Path(__file__).resolve().parents[2] / 'config')
    return dirs


def find_config(name: str, subdir: str = '') -> Optional[str]:
    """Return the first existing `config/<subdir>/<name>` (`.yaml` may be left off), or None."""
    candidates = [name] if name.endswith(('.yaml', '.yml')) else [name + '.yaml', name]
    for folder in config_dirs():
        for candidate in candidates:
            path = folder / subdir / candidate
            if path.is_file():
                return str(path)
    return None


def config_path(name: str, subdir: str = '') -> str:
    """Resolve a config file name or path; raise FileNotFoundError naming the places tried."""
    name = os.path.expanduser(name)
    if os.path.isabs(name) or os.path.exists(name):
        if os.path.exists(name):
            return os.path.abspath(name)
        raise FileNotFoundError(f'config file {name} does not exist')
    found = find_config(name, subdir)
    if found is None:
        tried = ', '.join(str(d / subdir) for d in config_dirs())
        raise FileNotFoundError(f'config file {name!r} not found in {tried}')
    return found
