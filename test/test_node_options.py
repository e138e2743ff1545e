"""Node parameters -> backend settings: the registry decides what each backend reads."""

import pytest

from planner_pkg.core.backends import BACKENDS, get_backend, llm_from_settings, settings
from planner_pkg.core.llm import LLMConfigError
from planner_pkg.nodes.parameters import backend_params


def test_local_model_parameter_is_a_path(tmp_path):
    model = tmp_path / 'model.gguf'
    model.write_bytes(b'GGUF')
    options = get_backend('local').settings({'model': str(model), 'base_url': 'http://x'})
    assert options.kwargs() == {'path': str(model)}
    assert llm_from_settings('local', {'model': str(model)}).name == 'local'  # nothing loaded


def test_openai_settings_reach_the_backend():
    values = {'model': 'llama3', 'base_url': 'http://127.0.0.1:9/v1', 'timeout': 3.0,
              'api_key_env': 'MY_SERVER_KEY', 'scripted_file': 'ignored.yaml'}
    assert get_backend('openai').settings(values).kwargs() == {
        'model': 'llama3', 'base_url': 'http://127.0.0.1:9/v1', 'timeout': 3.0,
        'api_key_env': 'MY_SERVER_KEY'}


def test_gemini_ignores_openai_only_settings_and_empty_values():
    values = {'model': 'gemini-2.0-flash', 'base_url': 'http://x', 'api_key_env': 'K',
              'timeout': 0.0}
    assert get_backend('gemini').settings(values).kwargs() == {'model': 'gemini-2.0-flash'}


def test_scripted_backend_needs_its_file():
    with pytest.raises(LLMConfigError, match='scripted_file'):
        llm_from_settings('scripted', {})


def test_every_backend_setting_is_a_node_parameter_once():
    names = [spec.name for spec in backend_params('Planner')]
    assert names[0] == 'backend'
    assert sorted(names[1:]) == sorted({s.name for s in settings()})
    assert len(names) == len(set(names))
    backend = backend_params('Planner')[0]
    assert set(backend.choices) == {'auto'} | set(BACKENDS)


def test_a_setting_names_the_backends_that_read_it():
    by_name = {s.name: s for s in settings()}
    assert set(by_name['model'].backends) == {'gemini', 'openai', 'local'}
    assert by_name['scripted_file'].backends == ('scripted', 'replay')
    assert by_name['mode'].choices == ('chat', 'completion')
