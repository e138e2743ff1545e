"""Node parameters that mean what they say: typed, described, ranged, read-only or live.

Each node lists its parameters as `ParamSpec`s. `declare_parameters` declares them with a
`ParameterDescriptor` carrying the description, the type, `read_only` for what cannot change
once the node runs, and an `IntegerRange`/`FloatingPointRange` for numbers with bounds (rclpy
enforces those). A check of the allowed values (`choices`) runs on every set, the initial
overrides included. Parameters marked `live` are handed to the node's `on_change` callback
after a successful `ros2 param set`, so the node can apply them on its next plan or step.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

from rcl_interfaces.msg import (
    FloatingPointRange,
    IntegerRange,
    ParameterDescriptor,
    ParameterType,
    SetParametersResult,
)
from rclpy.node import Node
from rclpy.parameter import Parameter

from planner_pkg.core.backends import BACKENDS, backend_names, settings
from planner_pkg.runtime.state import resolve_state_dir

__all__ = ['backend_params', 'declare_parameters', 'param_value', 'ParamSpec']

_TYPES = {bool: ParameterType.PARAMETER_BOOL, int: ParameterType.PARAMETER_INTEGER,
          float: ParameterType.PARAMETER_DOUBLE, str: ParameterType.PARAMETER_STRING}


@dataclass(frozen=True)
class ParamSpec:
    """One node parameter.

    `default` fixes the type (`kind='string_array'` for an array that defaults to empty);
    `low`/`high` bound a number; `choices` lists the allowed strings; `live` parameters may
    change while the node runs (applied by the node's `on_change`), the others are read-only.
    """

    name: str
    default: Any
    description: str
    choices: Tuple[str, ...] = ()
    low: Optional[float] = None
    high: Optional[float] = None
    live: bool = False
    kind: str = ''

    def problem(self, value: Any) -> Optional[str]:
        """Return why `value` is not allowed, or None (ranges are rclpy's to enforce)."""
        if self.choices and value not in self.choices:
            return f'must be one of {", ".join(self.choices)}'
        return None

    def descriptor(self) -> ParameterDescriptor:
        """Return the ROS descriptor: description, type, read-only flag and range."""
        text = self.description + ('' if self.live else ' (read-only once the node runs)')
        if self.kind == 'string_array':
            kind = ParameterType.PARAMETER_STRING_ARRAY
        else:
            kind = _TYPES[type(self.default)]
        descriptor = ParameterDescriptor(description=text, type=kind,
                                         read_only=not self.live)
        if self.choices:
            descriptor.additional_constraints = f'one of: {", ".join(self.choices)}'
        if self.low is not None or self.high is not None:
            if isinstance(self.default, int) and not isinstance(self.default, bool):
                descriptor.integer_range = [IntegerRange(
                    from_value=int(self.low if self.low is not None else -2 ** 31),
                    to_value=int(self.high if self.high is not None else 2 ** 31 - 1), step=0)]
            else:
                descriptor.floating_point_range = [FloatingPointRange(
                    from_value=float(self.low if self.low is not None else -1e308),
                    to_value=float(self.high if self.high is not None else 1e308), step=0.0)]
        return descriptor


OnChange = Callable[[Dict[str, Any]], None]


def declare_parameters(node: Node, specs: Sequence[ParamSpec],
                       on_change: Optional[OnChange] = None) -> Dict[str, Any]:
    """Declare `specs` on `node`; return name -> current value ([] for an unset array).

    A bad initial value raises rclpy's `InvalidParameterValueException` naming the parameter
    (the node's `main` turns it into one line and a non-zero exit). Later sets of live
    parameters that pass the checks are given to `on_change` as name -> value.
    """
    by_name = {spec.name: spec for spec in specs}
    declared = False

    def on_set(params: List[Parameter]) -> SetParametersResult:
        for param in params:
            spec = by_name.get(param.name)
            problem = spec.problem(param.value) if spec and param.value is not None else None
            if problem:
                return SetParametersResult(successful=False,
                                           reason=f'{param.name} {problem} (got {param.value!r})')
        changed = {p.name: p.value for p in params if p.name in by_name}
        if declared and on_change is not None and changed:
            on_change(changed)
        return SetParametersResult(successful=True)

    node.add_on_set_parameters_callback(on_set)
    for spec in specs:
        default = spec.default
        if spec.kind == 'string_array' and not default:
            default = Parameter.Type.STRING_ARRAY
        node.declare_parameter(spec.name, default, spec.descriptor())
    declared = True
    return {spec.name: param_value(node, spec.name) for spec in specs}


def param_value(node: Node, name: str) -> Any:
    """Return a parameter's value; an unset array parameter reads as []."""
    param = node.get_parameter_or(name, None)
    if param is None or param.type_ == Parameter.Type.NOT_SET:
        return []
    return param.value


def backend_params(what: str) -> List[ParamSpec]:
    """Return the `backend` parameter and one parameter per backend setting (the registry's).

    `what` says what the backend does for the node ('Planner', 'Summary').
    """
    described = ', '.join(f'{name} ({b.summary})' for name, b in BACKENDS.items())
    specs = [ParamSpec('backend', 'auto', f'{what} backend: auto (gemini when GEMINI_API_KEY '
                       f'or GOOGLE_API_KEY is set, else embedding), {described}.',
                       choices=backend_names())]
    for setting in settings():
        default = setting.kind()
        specs.append(ParamSpec(setting.name, default, f'{setting.help} Read by: '
                               f'{", ".join(setting.backends)}; "" or 0 = the backend\'s '
                               'default.', choices=setting.choices + ('',)
                               if setting.choices else ()))
    return specs


def state_params(kept: str) -> List[ParamSpec]:
    """Return the durable-state parameters of a node that keeps `kept` (its own file)."""
    return [
        ParamSpec('state_dir', '', f'Folder of the durable state ({kept}): "" = '
                  '$PLANNER_STATE_DIR, else ~/.local/share/planner_pkg/<household>; none = '
                  'keep nothing (in memory).'),
        ParamSpec('household', 'default', 'Whose state: the folder name under '
                  '~/.local/share/planner_pkg when state_dir and $PLANNER_STATE_DIR are unset.'),
    ]


def state_folder(values: Dict[str, Any]) -> str:
    """Return the state folder the `state_params` values name (or `none`)."""
    return resolve_state_dir(values['state_dir'], values['household'])
