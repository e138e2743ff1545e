"""The docs, the nodes and the CLI read the registries of backends and strategies.

The README's backend, settings and strategy tables are the registry's own output; every
registered backend and strategy is reachable everywhere; a new backend is one module and one
registry entry.
"""

import re

from rosenv import REPO

from planner_pkg.core.backends import BACKENDS, backend_names
from planner_pkg.core.prompts import strategies
from planner_pkg.evaluation.cli import build_parser
from planner_pkg.nodes.replanner import PARAMS as REPLANNER_PARAMS
from planner_pkg.nodes.summarizer import PARAMS as SUMMARIZER_PARAMS
from planner_pkg.tools.registry_docs import blocks


def readme_block(name: str) -> str:
    with open(f'{REPO}/README.md', encoding='utf-8') as handle:
        text = handle.read()
    found = re.search(rf'<!-- registry:{name} -->\n(.*?)\n<!-- /registry:{name} -->', text,
                      re.S)
    assert found, f'README.md has no registry:{name} block'
    return found.group(1)


def test_readme_tables_are_the_registry_output():
    for name, text in blocks().items():
        assert readme_block(name) == text, (
            f'README registry:{name} is stale: run python -m planner_pkg.tools.registry_docs')


def test_every_backend_and_strategy_reaches_the_nodes_and_the_cli():
    for params in (REPLANNER_PARAMS, SUMMARIZER_PARAMS):
        backend = next(p for p in params if p.name == 'backend')
        assert backend.choices == backend_names()
    strategy = next(p for p in REPLANNER_PARAMS if p.name == 'strategy')
    assert strategy.choices == strategies()
    single = build_parser()._subparsers._group_actions[0].choices['single']
    choices = {a.dest: a.choices for a in single._actions}
    assert tuple(choices['backend']) == backend_names()
    assert tuple(choices['strategy']) == strategies()
    assert set(BACKENDS) <= set(backend_names())


def test_a_new_backend_is_one_module_and_one_entry(monkeypatch):
    from planner_pkg.core import backends
    from planner_pkg.core.types import Preference, Scene
    from planner_pkg.nodes.parameters import backend_params

    entry = backends.Backend('echo', 'a toy backend', 'nothing', 'toy_backend:EchoOptions')
    monkeypatch.setitem(backends.BACKENDS, 'echo', entry)
    params = {p.name: p for p in backend_params('Planner')}
    assert 'echo_receptacle' in params and 'echo' in params['backend'].choices
    single = build_parser()._subparsers._group_actions[0].choices['single']
    assert '--echo-receptacle' in single._option_string_actions
    llm = backends.llm_from_settings('echo', {'echo_receptacle': 'fruit bowl'})
    planner = backends.make_planner('echo', llm=llm)
    plan = planner.plan(Scene.of(['apple'], ['fruit bowl', 'shelf']), Preference('tidy'))
    assert [(s.object_name, s.receptacle) for s in plan.steps] == [('apple', 'fruit bowl')]
