"""Google Gemini through the google-genai SDK (imported on first use)."""

from __future__ import annotations

from dataclasses import dataclass
import logging
import os
from typing import Any, Optional, Sequence

from planner_pkg.core.deadline import current_deadline
from planner_pkg.core.errors import (
    BackendUnavailableError,
    MissingKeyError,
    RefusalError,
)
from planner_pkg.core.llm.base import (
    BackendOptions,
    prompt_digest,
    setting,
    truncate_at_stop,
    with_retries,
)
from planner_pkg.core.llm.faults import translate

LOG = logging.getLogger(__name__)

KEY_VARIABLES = ('GEMINI_API_KEY', 'GOOGLE_API_KEY')
DEFAULT_MODEL = 'gemini-2.0-flash'
_REFUSAL_REASONS = {'SAFETY', 'PROHIBITED_CONTENT', 'BLOCKLIST', 'SPII', 'RECITATION',
                    'IMAGE_SAFETY'}


def gemini_key_from_env() -> Optional[str]:
    """Return the Gemini API key from GEMINI_API_KEY or GOOGLE_API_KEY, or None."""
    for variable in KEY_VARIABLES:
        value = os.environ.get(variable, '').strip()
        if value:
            return value
    return None


@dataclass
class GeminiOptions(BackendOptions):
    """Settings of the gemini backend; the key comes from GEMINI_API_KEY or GOOGLE_API_KEY."""

    model: str = setting('', f'Gemini model name ("" = {DEFAULT_MODEL}).')
    timeout: float = setting(0.0, 'Seconds per HTTP try (0 = 60); plan_timeout bounds a '
                             'whole planner call.')

    @classmethod
    def create(cls, **kwargs: Any) -> 'GeminiLLM':
        """Build a `GeminiLLM`."""
        return GeminiLLM(**kwargs)


class GeminiLLM:
    """Text generation with a Gemini model; the SDK client is built on the first call."""

    name = 'gemini'

    def __init__(self, model: str = DEFAULT_MODEL, api_key: Optional[str] = None,
                 base_url: Optional[str] = None, api_version: Optional[str] = None,
                 timeout: float = 60.0, retries: int = 3, backoff: float = 1.0) -> None:
        """Check the key (from `api_key` or the environment); never touches the network."""
        self.model = model
        self._api_key = api_key or gemini_key_from_env()
        if not self._api_key:
            raise MissingKeyError('the gemini backend needs an API key: set GEMINI_API_KEY '
                                  '(or GOOGLE_API_KEY).')
        self.base_url = base_url
        self.api_version = api_version
        self.timeout = float(timeout)
        self.retries = int(retries)
        self.backoff = float(backoff)
        self._client: Any = None
        self._where = f'the Gemini API at {base_url}' if base_url else 'the Gemini API'

    def _get_client(self) -> Any:
        if self._client is None:
            try:
                from google import genai
                from google.genai import types
            except ImportError as exc:
                raise BackendUnavailableError(
                    'the gemini backend needs the google-genai package: '
                    'pip install google-genai.') from exc
            options = types.HttpOptions(
                base_url=self.base_url, api_version=self.api_version,
                timeout=int(self.timeout * 1000),
                retry_options=types.HttpRetryOptions(attempts=1))
            self._client = genai.Client(api_key=self._api_key, http_options=options)
            self._types = types
        return self._client

    def generate(self, prompt: str, stop: Optional[Sequence[str]] = None,
                 max_tokens: int = 256, temperature: float = 0.0) -> str:
        """Return Gemini's reply to `prompt`, cut at the first stop sequence.

        The current deadline (`planner_pkg.core.deadline`) bounds every try and the retries.
        """
        client = self._get_client()
        types = self._types
        deadline = current_deadline()
        LOG.debug('gemini %s prompt %s', self.model, prompt_digest(prompt))

        def call() -> str:
            timeout = deadline.bound(self.timeout)
            config = types.GenerateContentConfig(
                temperature=temperature, max_output_tokens=max_tokens,
                stop_sequences=[s for s in (stop or []) if s][:5] or None,
                http_options=types.HttpOptions(timeout=max(1, int(timeout * 1000))))
            try:
                response = client.models.generate_content(
                    model=self.model, contents=prompt, config=config)
            except Exception as exc:  # noqa: BLE001 - the SDK raises many types
                raise translate(exc, self._where, timeout, getattr(exc, 'code', None),
                                getattr(exc, 'message', None) or exc, deadline,
                                deadline.limits(self.timeout)) from exc
            return self._text(response)

        text = with_retries(call, attempts=self.retries, backoff=self.backoff,
                            what=f'gemini {self.model}', deadline=deadline)
        return truncate_at_stop(text, stop)

    def _text(self, response: Any) -> str:
        feedback = getattr(response, 'prompt_feedback', None)
        blocked = getattr(feedback, 'block_reason', None) if feedback else None
        if blocked:
            raise RefusalError(f'{self._where} blocked the prompt ({_enum_name(blocked)}).')
        candidates = getattr(response, 'candidates', None) or []
        if not candidates:
            raise RefusalError(f'{self._where} returned no candidate for the prompt.')
        candidate = candidates[0]
        reason = _enum_name(getattr(candidate, 'finish_reason', None))
        parts = getattr(getattr(candidate, 'content', None), 'parts', None) or []
        text = ''.join(getattr(p, 'text', None) or '' for p in parts)
        if reason in _REFUSAL_REASONS and not text:
            raise RefusalError(f'{self._where} refused to answer (finish reason {reason}).')
        return text


def _enum_name(value: Any) -> str:
    if value is None:
        return ''
    return str(getattr(value, 'name', value)).rsplit('.', 1)[-1].upper()
