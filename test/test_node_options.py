"""Node parameters -> backend options: each backend gets the option names it takes."""

import pytest

from planner_pkg.core.llm import make_llm
from planner_pkg.nodes.common import llm_options


def test_local_model_parameter_is_a_path(tmp_path):
    model = tmp_path / 'model.gguf'
    model.write_bytes(b'GGUF')
    options = llm_options('local', model=str(model))
    assert options == {'path': str(model)}
    assert make_llm('local', **options).name == 'local'  # accepted, nothing loaded yet


def test_openai_options_reach_the_backend():
    options = llm_options('openai', model='llama3', base_url='http://127.0.0.1:9/v1',
                          timeout=3.0, api_key_env='MY_SERVER_KEY')
    assert options == {'model': 'llama3', 'base_url': 'http://127.0.0.1:9/v1', 'timeout': 3.0,
                       'api_key_env': 'MY_SERVER_KEY'}


def test_gemini_ignores_openai_only_options():
    assert llm_options('gemini', model='gemini-2.0-flash', base_url='http://x',
                       api_key_env='K') == {'model': 'gemini-2.0-flash'}


def test_scripted_backend_needs_its_file():
    with pytest.raises(ValueError, match='scripted_file'):
        llm_options('scripted')
