"""Gate configuration: thresholds (from the calibration file), input limits, rate limit, policy."""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields, replace
from typing import Any, Dict, Tuple

import yaml

from planner_pkg.core.resources import find_config
from planner_pkg.gate.compare import Thresholds

CALIBRATION_FILE = 'gate_calibration.yaml'
SAFETY_FILE = 'safety_policy.yaml'


@dataclass
class GateConfig:
    """Everything the gate can be told; `from_yaml` reads the same keys from a file."""

    item_threshold: float = 0.80
    head_threshold: float = 0.90
    receptacle_threshold: float = 0.80
    text_threshold: float = 0.85
    scene_receptacle_threshold: float = 0.60
    baseline_threshold: float = 0.95   # the paper's raw-cosine gate (baseline row)
    max_chars: int = 2000
    rate_limit: int = 30               # requests per window; 0 turns the limiter off
    rate_window: float = 10.0          # seconds
    safety: bool = True
    safety_policy: str = ''            # path; '' = the shipped config/safety_policy.yaml
    lexicon: str = ''                  # path; '' = the shipped core/language/lexicon.yaml
    # ISO 639-1 codes the gate lets through (planner_pkg/gate/language.py); others are refused
    # `unsupported_language`. English is what the offline gate and planner read; an LLM
    # backend (gemini, openai, ...) reads others, so a deployment on one may add codes or '*'.
    accept_languages: Tuple[str, ...] = ('en',)
    torch_threads: int = 0             # torch intra-op threads set by the gate (process-wide);
    #                                    0 leaves torch's default. 1 is far faster on a busy
    #                                    2-core machine (see planner_pkg/tools/bench_gate.py)

    def __post_init__(self) -> None:
        """Check ranges so a bad file fails at load time with the field named."""
        for name in ('item_threshold', 'head_threshold', 'receptacle_threshold',
                     'text_threshold', 'scene_receptacle_threshold', 'baseline_threshold'):
            value = getattr(self, name)
            if not isinstance(value, (int, float)) or not -1.0 <= float(value) <= 1.0:
                raise ValueError(f'gate config: {name} must be a cosine in [-1, 1], got {value!r}')
        langs = self.accept_languages
        if isinstance(langs, str) or not all(isinstance(c, str) and c for c in langs):
            raise ValueError('gate config: accept_languages must be a list of language codes, '
                             f"e.g. ['en', 'es'], got {langs!r}")
        self.accept_languages = tuple(c.lower() for c in langs)
        if int(self.max_chars) < 1:
            raise ValueError('gate config: max_chars must be positive')
        if int(self.torch_threads) < 0:
            raise ValueError('gate config: torch_threads must be >= 0')
        if int(self.rate_limit) < 0 or float(self.rate_window) <= 0:
            raise ValueError('gate config: rate_limit must be >= 0 and rate_window > 0')

    @property
    def thresholds(self) -> Thresholds:
        """Return the structural-comparison thresholds."""
        return Thresholds(item=self.item_threshold, head=self.head_threshold,
                          receptacle=self.receptacle_threshold, text=self.text_threshold,
                          scene_receptacle=self.scene_receptacle_threshold)

    def with_thresholds(self, thresholds: Thresholds) -> 'GateConfig':
        """Return a copy using `thresholds`."""
        return replace(self, item_threshold=thresholds.item, head_threshold=thresholds.head,
                       receptacle_threshold=thresholds.receptacle,
                       text_threshold=thresholds.text,
                       scene_receptacle_threshold=thresholds.scene_receptacle)

    def as_dict(self) -> Dict[str, Any]:
        """Return the fields as a plain mapping."""
        return asdict(self)

    @classmethod
    def from_mapping(cls, data: Dict[str, Any], where: str = '<mapping>') -> 'GateConfig':
        """Build a config from a mapping (keys at the top level or under `gate:`)."""
        if not isinstance(data, dict):
            raise ValueError(f'{where}: expected a mapping')
        data = dict(data.get('gate', data))
        data.pop('calibration', None)
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(data) - known)
        if unknown:
            raise ValueError(f'{where}: unknown gate config keys {unknown}')
        return cls(**data)

    @classmethod
    def from_yaml(cls, path: str) -> 'GateConfig':
        """Load a config from a YAML file (e.g. `config/gate_calibration.yaml`)."""
        with open(path, encoding='utf-8') as handle:
            return cls.from_mapping(yaml.safe_load(handle) or {}, path)


def default_config() -> GateConfig:
    """Return the shipped calibration if it can be found, else the built-in defaults."""
    path = find_config(CALIBRATION_FILE)
    return GateConfig.from_yaml(path) if path else GateConfig()
