"""A toy LLM backend, written the way docs/EXTENDING.md says: its class and its settings."""

from dataclasses import dataclass
from typing import Any, Optional, Sequence

from planner_pkg.core.llm.base import BackendOptions, setting


class EchoLLM:
    """Answer every placement prompt by putting the first object in `receptacle`."""

    name = 'echo'

    def __init__(self, receptacle: str = 'shelf') -> None:
        self.model = f'echo-{receptacle}'
        self.receptacle = receptacle

    def generate(self, prompt: str, stop: Optional[Sequence[str]] = None,
                 max_tokens: int = 256, temperature: float = 0.0) -> str:
        """Return one call that completes the prompt's open pick_and_place."""
        return f' "{self.receptacle}")'


@dataclass
class EchoOptions(BackendOptions):
    """Settings of the echo backend."""

    echo_receptacle: str = setting('', 'Receptacle the echo backend always answers.')

    @classmethod
    def create(cls, **kwargs: Any) -> EchoLLM:
        """Build an `EchoLLM`."""
        return EchoLLM(**kwargs)

    def kwargs(self):
        """Return the constructor keywords."""
        return {'receptacle': self.echo_receptacle} if self.echo_receptacle else {}
