"""`planner-eval` end to end: files written, help text, exit codes."""

import json

import pytest
import yaml

from planner_pkg.evaluation.cli import build_parser, main
from planner_pkg.evaluation.report import gate_chart, markdown_table, write_report

PNG = b'\x89PNG\r\n\x1a\n'

SCENARIOS = [
    {'room': 'den', 'receptacles': ['toy chest', 'fruit bowl'],
     'seen_objects': ['kite', 'plum'],
     'seen_placements': [['kite', 'toy chest'], ['plum', 'fruit bowl']],
     'unseen_objects': ['yo-yo', 'mango', 'rattle'],
     'unseen_placements': [['yo-yo', 'toy chest'], ['mango', 'fruit bowl'],
                           ['rattle', 'toy chest']],
     'annotator_notes': 'Put toys in the toy chest and fruit in the fruit bowl.',
     'tags': ['category'],
     'kind': 'conflicting',
     'updated_annotator_notes': 'Actually, toys go in the fruit bowl now.',
     'updated_placements': [['yo-yo', 'fruit bowl'], ['mango', 'fruit bowl'],
                            ['rattle', 'fruit bowl']]},
]

RULES = {'rules': [
    {'regex': r'New request:.*Answer:$',
     'reply': 'Plan:\npick_and_place("yo-yo", "fruit bowl")\n'
              'pick_and_place("mango", "fruit bowl")\npick_and_place("rattle", "fruit bowl")'},
    {'regex': r'objects = \["yo-yo", "mango", "rattle"\]\nreceptacles = .*\nAnswer:$',
     'reply': 'Thinking...\nPlan:\npick_and_place("yo-yo", "toy chest")\n'
              'pick_and_place("mango", "toy chest")\npick_and_place("rattle", "toy chest")'},
]}


def files(tmp_path):
    scenarios = tmp_path / 'scenarios.yml'
    scenarios.write_text(yaml.safe_dump(SCENARIOS))
    rules = tmp_path / 'rules.yml'
    rules.write_text(yaml.safe_dump(RULES))
    return str(scenarios), str(rules)


def read(out):
    return json.loads((out / 'results.json').read_text())


def check_outputs(out):
    assert (out / 'report.png').read_bytes()[:8] == PNG
    assert '|---|' in (out / 'report.md').read_text()


def test_replay_command_gives_0_912(tmp_path, capsys):
    out = tmp_path / 'replay'
    assert main(['replay', '--out', str(out), '--no-progress']) == 0
    results = read(out)
    assert results['aggregated']['accuracy'] == pytest.approx(0.912, abs=0.002)
    assert len(results['per_scenario']) == 96
    check_outputs(out)
    assert '0.912' in capsys.readouterr().out


def test_single_command_with_scripted_backend(tmp_path):
    scenarios, rules = files(tmp_path)
    out = tmp_path / 'single'
    code = main(['single', '--scenarios', scenarios, '--backend', 'scripted', '--strategy',
                 'cot', '--llm-file', rules, '--out', str(out), '--no-progress'])
    assert code == 0
    results = read(out)
    assert results['aggregated']['accuracy'] == pytest.approx(2 / 3)
    assert results['aggregated']['by_tag']['category']['n'] == 1
    assert results['per_scenario'][0]['wrong'] == [
        {'object': 'mango', 'expected': 'fruit bowl', 'predicted': 'toy chest'}]
    assert results['config']['strategy'] == 'cot'
    check_outputs(out)


def test_dynamic_command_with_scripted_backend(tmp_path):
    scenarios, rules = files(tmp_path)
    out = tmp_path / 'dynamic'
    code = main(['dynamic', '--scenarios', scenarios, '--backend', 'scripted', '--strategy',
                 'iterative_cot', '--llm-file', rules, '--seed', '4', '--out', str(out),
                 '--no-progress'])
    assert code == 0
    agg = read(out)['aggregated']
    assert agg['accuracy'] == 1.0          # the replan moves what was already put away
    assert agg['open_loop_accuracy'] == pytest.approx(0.0)
    assert agg['by_kind']['conflicting']['n'] == 1 and agg['seed'] == 4
    assert 'open loop' in (out / 'report.md').read_text()
    check_outputs(out)


def test_compare_command_tables_every_strategy(tmp_path):
    scenarios, rules = files(tmp_path)
    out = tmp_path / 'compare'
    code = main(['compare', '--scenarios', scenarios, '--dynamic-scenarios', scenarios,
                 '--backend', 'scripted', '--strategies', 'cot,iterative_cot', '--llm-file',
                 rules, '--seed', '4', '--out', str(out), '--no-progress'])
    assert code == 0
    agg = read(out)['aggregated']
    assert set(agg) == {'scripted cot', 'scripted iterative_cot'}
    for row in agg.values():
        assert row['single'] == pytest.approx(2 / 3)
        assert row['conflicting'] == 1.0 and row['refinement'] is None
    table = (out / 'report.md').read_text()
    assert '| scripted cot | 0.667 | 1.000 |  | 0.752 | 0.769 | 0.887 |' in table
    assert 'open loop' in table
    check_outputs(out)
    assert main(['compare', '--strategies', 'zero_shot', '--out', str(tmp_path / 'z'),
                 '--no-progress']) == 2


def test_gate_command(tmp_path):
    pytest.importorskip('planner_pkg.evaluation.gate_eval')
    out = tmp_path / 'gate'
    assert main(['gate', '--limit', '6', '--out', str(out), '--no-progress']) == 0
    results = read(out)
    assert 0.0 <= results['aggregated']['accuracy'] <= 1.0
    check_outputs(out)


def test_errors_have_exit_codes(tmp_path, capsys):
    scenarios, _ = files(tmp_path)
    assert main(['single', '--scenarios', str(tmp_path / 'none.yml'), '--out',
                 str(tmp_path / 'x'), '--no-progress']) == 2
    assert 'cannot read' in capsys.readouterr().err
    empty = tmp_path / 'empty.yml'
    empty.write_text('rules: []\n')
    assert main(['single', '--scenarios', scenarios, '--backend', 'scripted', '--llm-file',
                 str(empty), '--out', str(tmp_path / 'y'), '--no-progress']) == 3
    assert 'no reply' in capsys.readouterr().err


@pytest.mark.parametrize('command, options', [
    ('single', ['--scenarios', '--backend', '--strategy', '--preference', '--out', '--cache']),
    ('dynamic', ['--seed', '--scenarios', '--backend', '--strategy']),
    ('gate', ['--pairs', '--out']),
    ('replay', ['--completions', '--scenarios', '--out']),
])
def test_help_explains_each_option(command, options, capsys):
    with pytest.raises(SystemExit) as exit_info:
        build_parser().parse_args([command, '--help'])
    assert exit_info.value.code == 0
    text = capsys.readouterr().out
    for option in options:
        assert option in text


def test_report_helpers(tmp_path):
    table = markdown_table(['a', 'b'], [['x', 0.5], ['y', None]])
    assert '| x | 0.500 |' in table and '| y |  |' in table
    chart = gate_chart({'aggregated': {'accuracy': 0.9, 'by_kind': {'synonym': 1.0},
                                       'baseline': {'accuracy': 0.8,
                                                    'by_kind': {'synonym': 0.5}}}})
    assert chart == {'synonym': {'gate': 1.0, 'baseline': 0.5},
                     'all': {'gate': 0.9, 'baseline': 0.8}}
    paths = write_report(str(tmp_path / 'r'), {'aggregated': {'accuracy': 1.0}}, table, chart)
    assert open(paths['chart'], 'rb').read()[:8] == PNG
