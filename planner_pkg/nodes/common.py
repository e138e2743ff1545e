"""Helpers every node shares: QoS by meaning, typed parameters, config paths, spinning.

QoS follows DESIGN.md: events are reliable with a queue; latest-state topics (scene,
preference, plan, status) are reliable + transient local depth 1 so that a node started late
still receives the current state.
"""

from __future__ import annotations

from dataclasses import dataclass
import os
from typing import Any, Callable, Dict, List, Optional, Sequence

from rcl_interfaces.msg import ParameterDescriptor, ParameterType, SetParametersResult
import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

PACKAGE = 'planner_pkg'

TOPIC_FEEDBACK = '/user_feedback'
TOPIC_SCENE = '/scene'
TOPIC_PREFERENCE = '/preference'
TOPIC_GATE = '/gate_decision'
TOPIC_PLAN = '/plan'
TOPIC_ACTION_DONE = '/action_done'
TOPIC_STATUS = '/planner_status'

BACKENDS = ('auto', 'embedding', 'gemini', 'openai', 'local', 'scripted', 'replay')
STRATEGIES = ('few_shot', 'self_consistency', 'cot', 'iterative_cot', 'least_to_most')


def event_qos(depth: int = 10) -> QoSProfile:
    """Return the QoS of an event stream: reliable, volatile, keep the last `depth`."""
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=depth,
                      reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.VOLATILE)


def state_qos() -> QoSProfile:
    """Return the QoS of a latest-state topic: reliable, transient local, depth 1."""
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1,
                      reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.TRANSIENT_LOCAL)


FEEDBACK_QOS = event_qos(10)
GATE_QOS = event_qos(10)
ACTION_DONE_QOS = event_qos(50)
STATE_QOS = state_qos()


# ---------------------------------------------------------------------------------------------
# Parameters


Check = Callable[[Any], Optional[str]]


@dataclass(frozen=True)
class ParamSpec:
    """One node parameter: typed default, description, and a check returning an error or None.

    `kind` names the type for array parameters whose default is empty ('string_array').
    """

    name: str
    default: Any
    description: str
    check: Optional[Check] = None
    kind: str = ''
    read_only: bool = False


_ARRAY_TYPES = {
    'string_array': (ParameterType.PARAMETER_STRING_ARRAY, Parameter.Type.STRING_ARRAY),
}


def one_of(choices: Sequence[str]) -> Check:
    """Return a check that accepts only the given strings."""
    def check(value: Any) -> Optional[str]:
        return None if value in choices else f'must be one of {", ".join(choices)}'
    return check


def at_least(low: float) -> Check:
    """Return a check that accepts numbers >= `low`."""
    def check(value: Any) -> Optional[str]:
        return None if value >= low else f'must be >= {low:g}'
    return check


def positive(value: Any) -> Optional[str]:
    """Accept numbers > 0."""
    return None if value > 0 else 'must be > 0'


def declare_parameters(node: Node, specs: Sequence[ParamSpec]) -> Dict[str, Any]:
    """Declare `specs` on `node`, validated on every set (initial overrides included).

    Returns name -> current value ([] for an unset array parameter).
    """
    checks = {spec.name: spec.check for spec in specs if spec.check is not None}

    def on_set(params: List[Parameter]) -> SetParametersResult:
        for param in params:
            check = checks.get(param.name)
            if check is None or param.value is None:
                continue
            problem = check(param.value)
            if problem:
                return SetParametersResult(successful=False,
                                           reason=f'{param.name} {problem} (got {param.value!r})')
        return SetParametersResult(successful=True)

    node.add_on_set_parameters_callback(on_set)
    values: Dict[str, Any] = {}
    for spec in specs:
        if spec.kind in _ARRAY_TYPES:
            descriptor_type, value = _ARRAY_TYPES[spec.kind]
            descriptor = ParameterDescriptor(description=spec.description, type=descriptor_type,
                                             read_only=spec.read_only)
            node.declare_parameter(spec.name, value if not spec.default else spec.default,
                                   descriptor)
        else:
            descriptor = ParameterDescriptor(description=spec.description,
                                             read_only=spec.read_only)
            node.declare_parameter(spec.name, spec.default, descriptor)
        values[spec.name] = param_value(node, spec.name)
    return values


def param_value(node: Node, name: str) -> Any:
    """Return a parameter's value; an unset array parameter reads as []."""
    param = node.get_parameter_or(name, None)
    if param is None or param.type_ == Parameter.Type.NOT_SET:
        return []
    return param.value


# ---------------------------------------------------------------------------------------------
# Config files


def source_root() -> str:
    """Return the repository root this module was loaded from (the source-tree fallback)."""
    return os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def share_dir() -> Optional[str]:
    """Return the installed share directory of planner_pkg, or None when not installed."""
    try:
        from ament_index_python.packages import PackageNotFoundError, get_package_share_directory
    except ImportError:  # pragma: no cover - ament_index_python ships with rclpy
        return None
    try:
        return get_package_share_directory(PACKAGE)
    except (PackageNotFoundError, ValueError, LookupError):
        return None


def config_path(name: str, subdir: str = '') -> str:
    """Resolve a config file: absolute or existing paths as given, else share/, else source.

    `name` may omit the `.yaml` extension. Raises FileNotFoundError naming the places tried.
    """
    name = os.path.expanduser(name)
    if os.path.isabs(name) or os.path.exists(name):
        if os.path.exists(name):
            return os.path.abspath(name)
        raise FileNotFoundError(f'config file {name} does not exist')
    candidates = [name] if name.endswith(('.yaml', '.yml')) else [name + '.yaml', name]
    tried = []
    roots = [r for r in (share_dir(), source_root()) if r]
    for root in roots:
        for candidate in candidates:
            path = os.path.join(root, 'config', subdir, candidate)
            tried.append(path)
            if os.path.exists(path):
                return path
    raise FileNotFoundError(f'config file {name!r} not found; tried {", ".join(tried)}')


def default_params_file() -> str:
    """Return config/planner.yaml (installed copy first)."""
    return config_path('planner.yaml')


# ---------------------------------------------------------------------------------------------
# Backends


def resolve_backend(name: str) -> tuple:
    """Map `auto` to `gemini` when a Gemini key is set, else `embedding`; return (name, why)."""
    if name != 'auto':
        return name, f'backend {name} (configured)'
    if any(os.environ.get(k, '').strip() for k in ('GEMINI_API_KEY', 'GOOGLE_API_KEY')):
        return 'gemini', 'backend auto -> gemini (an API key is set)'
    return 'embedding', 'backend auto -> embedding (no GEMINI_API_KEY/GOOGLE_API_KEY set)'


def llm_options(backend: str, model: str = '', scripted_file: str = '',
                base_url: str = '', timeout: float = 0.0,
                api_key_env: str = '') -> Dict[str, Any]:
    """Return the keyword options `make_planner`/`summarize` take for a backend.

    `model` is a model name for gemini and openai, and a directory or GGUF path for local.
    """
    options: Dict[str, Any] = {}
    if model:
        options['path' if backend == 'local' else 'model'] = model
    if backend in ('scripted', 'replay'):
        if not scripted_file:
            raise ValueError(f'backend {backend} needs the scripted_file parameter')
        options['path'] = scripted_file
    if backend == 'openai' and base_url:
        options['base_url'] = base_url
    if backend == 'openai' and api_key_env:
        options['api_key_env'] = api_key_env
    if timeout > 0 and backend in ('gemini', 'openai'):
        options['timeout'] = timeout
    return options


# ---------------------------------------------------------------------------------------------
# Running


def spin_node(node: Node, executor: Optional[rclpy.executors.Executor] = None) -> None:
    """Spin `node` until Ctrl-C or an external shutdown, then clean up the portable way."""
    try:
        if executor is None:
            rclpy.spin(node)
        else:
            executor.add_node(node)
            executor.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        if executor is not None:
            executor.shutdown(timeout_sec=1.0)
        node.destroy_node()
        rclpy.try_shutdown()


def run_node(factory: Callable[[], Node], args: Optional[Sequence[str]], node_name: str,
             summary: str, specs: Sequence[ParamSpec] = ()) -> None:
    """Be a node's console script: `--help`, or init, build with `factory`, spin, shut down."""
    if wants_help(args, node_name, summary, specs):
        return
    rclpy.init(args=args)
    try:
        node = factory()
    except Exception:
        rclpy.try_shutdown()
        raise
    spin_node(node)


def wants_help(args: Optional[Sequence[str]], node_name: str, summary: str,
               specs: Sequence[ParamSpec] = ()) -> bool:
    """Print usage and the parameters when the non-ROS arguments ask for --help."""
    import sys

    from rclpy.utilities import remove_ros_args

    argv = list(args) if args is not None else sys.argv
    rest = remove_ros_args(argv)[1:] if args is None else remove_ros_args(argv)
    if not ({'-h', '--help'} & set(rest)):
        return False
    print(f'{node_name}: {summary}\n')
    print(f'usage: ros2 run planner_pkg {node_name} [--ros-args -p NAME:=VALUE ...]\n')
    if specs:
        print('parameters:')
        for spec in specs:
            default = spec.default if spec.default != [] else '[]'
            print(f'  {spec.name} (default {default!r}): {spec.description}')
    return True


def load_examples(path: str) -> Dict[str, Any]:
    """Read an example-placements file (config/examples/*.yaml).

    Returns a dict with `examples` (list of (object, receptacle)), `receptacles` (may be
    empty), `scene` (scene name or '') and `demo` (the scripted user's plan, may be {}).
    """
    import yaml

    with open(path, encoding='utf-8') as stream:
        data = yaml.safe_load(stream) or {}
    if not isinstance(data, dict) or not isinstance(data.get('examples'), list):
        raise ValueError(f'{path}: expected a mapping with an `examples` list')
    examples = []
    for i, pair in enumerate(data['examples']):
        if isinstance(pair, dict):
            pair = (pair.get('object'), pair.get('receptacle'))
        if (not isinstance(pair, (list, tuple)) or len(pair) != 2
                or not all(isinstance(x, str) and x.strip() for x in pair)):
            raise ValueError(f'{path}: examples item {i} should be [object, receptacle]')
        examples.append((pair[0].strip(), pair[1].strip()))
    return {'examples': examples, 'receptacles': list(data.get('receptacles') or []),
            'scene': str(data.get('scene') or ''), 'demo': dict(data.get('demo') or {})}


def parse_inline_examples(items: Sequence[str]) -> List[tuple]:
    """Parse `object -> receptacle` strings (the summarizer's `examples` parameter)."""
    out = []
    for item in items:
        if '->' not in item:
            raise ValueError(f'example {item!r} should read "object -> receptacle"')
        obj, receptacle = (part.strip() for part in item.split('->', 1))
        if not obj or not receptacle:
            raise ValueError(f'example {item!r} should read "object -> receptacle"')
        out.append((obj, receptacle))
    return out
