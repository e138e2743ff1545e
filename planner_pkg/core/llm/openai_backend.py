"""Any OpenAI-compatible server (OpenAI, Ollama, vLLM, llama.cpp server) via the openai SDK."""

from __future__ import annotations

from dataclasses import dataclass
import logging
import os
from typing import Any, Optional, Sequence

from planner_pkg.core.deadline import current_deadline
from planner_pkg.core.errors import (
    BackendUnavailableError,
    LLMConfigError,
    LLMError,
    MalformedReplyError,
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
from planner_pkg.core.llm.faults import not_json, translate

LOG = logging.getLogger(__name__)

OPENAI_URL = 'https://api.openai.com/v1'
MODES = ('chat', 'completion')


@dataclass
class OpenAIOptions(BackendOptions):
    """Settings of the openai backend (any OpenAI-compatible server)."""

    model: str = setting('', 'Model name on the server ("" = $OPENAI_MODEL or gpt-4o-mini).')
    base_url: str = setting('', f'Server URL ("" = $OPENAI_BASE_URL or {OPENAI_URL}).')
    api_key_env: str = setting('', 'Environment variable holding the key ("" = '
                               'OPENAI_API_KEY; a self-hosted server may need none).')
    mode: str = setting('', 'Call style: chat or completion ("" = chat).', MODES)
    timeout: float = setting(0.0, 'Seconds per HTTP try (0 = 60); plan_timeout bounds a '
                             'whole planner call.')

    @classmethod
    def create(cls, **kwargs: Any) -> 'OpenAILLM':
        """Build an `OpenAILLM`."""
        return OpenAILLM(**kwargs)


class OpenAILLM:
    """Chat or completion calls against an OpenAI-compatible HTTP server.

    A hosted OpenAI endpoint needs the key in `api_key_env`; a self-hosted server
    (any other `base_url`) works without one.
    """

    name = 'openai'

    def __init__(self, model: Optional[str] = None, base_url: Optional[str] = None,
                 api_key_env: str = 'OPENAI_API_KEY', mode: str = 'chat',
                 timeout: float = 60.0, retries: int = 3, backoff: float = 1.0,
                 system: Optional[str] = None) -> None:
        """Check the options and the key; never touches the network."""
        if mode not in MODES:
            raise LLMConfigError(f'openai mode must be one of {", ".join(MODES)}, not {mode!r}.')
        self.base_url = (base_url or os.environ.get('OPENAI_BASE_URL') or OPENAI_URL).rstrip('/')
        self.model = model or os.environ.get('OPENAI_MODEL') or 'gpt-4o-mini'
        self.mode = mode
        self.timeout = float(timeout)
        self.retries = int(retries)
        self.backoff = float(backoff)
        self.system = system
        key = os.environ.get(api_key_env, '').strip() if api_key_env else ''
        if not key:
            if self.base_url == OPENAI_URL:
                raise MissingKeyError(f'the openai backend needs an API key for {OPENAI_URL}: '
                                      f'set {api_key_env}.')
            key = 'not-needed'  # self-hosted servers ignore the key
        self._api_key = key
        self._client: Any = None
        self._where = f'the OpenAI-compatible server at {self.base_url}'

    def _get_client(self) -> Any:
        if self._client is None:
            try:
                import openai
            except ImportError as exc:
                raise BackendUnavailableError(
                    'the openai backend needs the openai package: pip install openai.') from exc
            self._client = openai.OpenAI(base_url=self.base_url, api_key=self._api_key,
                                         timeout=self.timeout, max_retries=0)
        return self._client

    def generate(self, prompt: str, stop: Optional[Sequence[str]] = None,
                 max_tokens: int = 256, temperature: float = 0.0) -> str:
        """Return the server's completion of `prompt`, cut at the first stop sequence.

        The current deadline (`planner_pkg.core.deadline`) bounds every try and the retries.
        """
        client = self._get_client()
        stops = [s for s in (stop or []) if s][:4] or None
        LOG.debug('openai %s %s prompt %s', self.model, self.mode, prompt_digest(prompt))
        deadline = current_deadline()
        if self.mode == 'chat':
            messages = [{'role': 'user', 'content': prompt}]
            if self.system:
                messages.insert(0, {'role': 'system', 'content': self.system})
            endpoint, request = client.chat.completions, {'messages': messages}
        else:
            endpoint, request = client.completions, {'prompt': prompt}

        def call() -> str:
            timeout = deadline.bound(self.timeout)
            try:
                raw = endpoint.with_raw_response.create(
                    model=self.model, stop=stops, max_tokens=max_tokens,
                    temperature=temperature, timeout=timeout, **request)
                response = self._parse(raw)
            except LLMError:
                raise
            except Exception as exc:  # noqa: BLE001 - the SDK raises many types
                raise translate(exc, self._where, timeout, getattr(exc, 'status_code', None),
                                getattr(exc, 'message', None) or exc, deadline,
                                deadline.limits(self.timeout)) from exc
            if self.mode == 'chat':
                return self._chat_text(response)
            return self._completion_text(response)

        text = with_retries(call, attempts=self.retries, backoff=self.backoff,
                            what=f'openai {self.model}', deadline=deadline)
        return truncate_at_stop(text, stop)

    def _parse(self, raw: Any) -> Any:
        """Return the parsed reply; a 200 whose body is not JSON is a `MalformedReplyError`."""
        try:
            response = raw.parse()
        except ValueError:  # json.JSONDecodeError: a body that claims JSON and is not
            response = None
        if response is None or isinstance(response, (str, bytes)):
            raise not_json(self._where, raw.text, raw.headers.get('content-type', ''))
        return response

    def _choices(self, response: Any) -> list:
        choices = getattr(response, 'choices', None)
        if not isinstance(choices, list):
            raise MalformedReplyError(f'{self._where} answered JSON without a "choices" list; '
                                      'is it an OpenAI-compatible server?')
        if not choices:
            raise MalformedReplyError(f'{self._where} answered with an empty "choices" list.')
        return choices

    def _chat_text(self, response: Any) -> str:
        choices = self._choices(response)
        choice = choices[0]
        message = getattr(choice, 'message', None)
        refusal = getattr(message, 'refusal', None)
        if refusal:
            raise RefusalError(f'{self._where} refused to answer: {refusal}')
        if getattr(choice, 'finish_reason', None) == 'content_filter':
            raise RefusalError(f'{self._where} filtered the reply (content_filter).')
        return getattr(message, 'content', None) or ''

    def _completion_text(self, response: Any) -> str:
        choices = self._choices(response)
        if getattr(choices[0], 'finish_reason', None) == 'content_filter':
            raise RefusalError(f'{self._where} filtered the reply (content_filter).')
        return getattr(choices[0], 'text', None) or ''
