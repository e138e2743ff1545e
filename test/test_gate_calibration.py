"""Calibration command, the shipped calibration file, and the evaluation's results shape."""

import pytest
import yaml

from planner_pkg.core.data import DataError, load_pairs
from planner_pkg.core.types import SentencePair
from planner_pkg.evaluation.gate_eval import run_gate_eval
from planner_pkg.gate import GateConfig
from planner_pkg.gate.config import find_config
from planner_pkg.tools.calibrate_gate import _best_run, calibrate, main

PAIRS = [
    SentencePair('Put the books in the basket.', 'Put the textbooks in the basket.', False,
                 'different_object'),
    SentencePair('Put the cups in the drawer.', 'Put the mugs in the drawer.', False,
                 'different_object'),
    SentencePair('Put the plates in the cabinet and the cups on the shelf.',
                 'Put the cups on the shelf and the plates in the cabinet.', True, 'word_order'),
    SentencePair('Put the cups in the cabinet and the plates on the shelf.',
                 'Put the plates in the cabinet and the cups on the shelf.', False,
                 'swapped_roles'),
]


def write_pairs(path, pairs):
    path.write_text(yaml.safe_dump([{'a': p.a, 'b': p.b, 'same': p.same, 'kind': p.kind}
                                    for p in pairs]))


def test_best_run_keeps_a_prior_inside_the_best_run_and_moves_one_outside():
    values = [0.6, 0.7, 0.8, 0.9]
    assert _best_run(values, [0.5, 1.0, 1.0, 1.0], prior=0.9) == (None, 1.0)
    assert _best_run(values, [0.5, 1.0, 1.0, 1.0], prior=0.6) == (0.8, 1.0)
    assert _best_run(values, [1.0, 1.0, 1.0, 1.0], prior=0.6) == (None, 1.0)


def test_calibration_moves_a_bad_prior(tmp_path):
    loose = GateConfig(head_threshold=0.6, rate_limit=0)
    fitted = calibrate(PAIRS, config=loose, sweeps=1)
    assert fitted['accuracy'] > fitted['accuracy_before']
    assert fitted['thresholds'].head > 0.6


def test_calibration_command_writes_a_loadable_file(tmp_path, capsys):
    pairs_path, out = tmp_path / 'pairs.yml', tmp_path / 'cal' / 'gate.yaml'
    write_pairs(pairs_path, PAIRS)
    assert main(['--pairs', str(pairs_path), '--out', str(out), '--sweeps', '1']) == 0
    text = out.read_text()
    assert text.startswith('# Semantic-gate thresholds')
    assert 'python -m planner_pkg.tools.calibrate_gate' in text
    config = GateConfig.from_yaml(str(out))
    data = yaml.safe_load(text)
    assert config.head_threshold == data['gate']['head_threshold']
    assert data['calibration']['n_pairs'] == len(PAIRS)
    assert 'wrote' in capsys.readouterr().out


def test_shipped_calibration_loads():
    path = find_config('gate_calibration.yaml')
    assert path is not None
    config = GateConfig.from_yaml(path)
    assert 0.5 < config.item_threshold < 1.0 and config.baseline_threshold == 0.95


def test_run_gate_eval_shape():
    results, markdown = run_gate_eval(PAIRS)
    aggregated = results['aggregated']
    assert set(aggregated['by_kind']) == {'different_object', 'word_order', 'swapped_roles'}
    assert aggregated['baseline']['threshold'] == 0.95
    assert sum(aggregated['confusion'].values()) == len(PAIRS)
    assert len(results['per_pair']) == len(PAIRS)
    row = results['per_pair'][3]
    assert row['same'] is False and row['gate_same'] is False
    assert '| **all** |' in markdown and 'baseline' in markdown
    assert aggregated['n_by_style'] == {'unstyled': len(PAIRS)} and '| style |' not in markdown


def test_style_is_optional_and_reported(tmp_path):
    path = tmp_path / 'pairs.yml'
    path.write_text(yaml.safe_dump([
        {'a': 'Put the cups in the sink.', 'b': 'Cups in sink.', 'same': True,
         'kind': 'paraphrase', 'style': 'terse'},
        {'a': 'Put the cups in the sink.', 'b': 'Put the cups in the drawer.', 'same': False}]))
    styled, plain = load_pairs(str(path))
    assert (styled.style, plain.style) == ('terse', '')
    results, markdown = run_gate_eval([styled, plain])
    assert results['aggregated']['n_by_style'] == {'terse': 1, 'unstyled': 1}
    assert set(results['aggregated']['baseline']['by_style']) == {'terse', 'unstyled'}
    assert '| style |' in markdown
    path.write_text(yaml.safe_dump([{'a': 'x', 'b': 'y', 'same': True, 'style': 3}]))
    with pytest.raises(DataError, match="'style'"):
        load_pairs(str(path))


def test_calibration_keeps_other_settings_of_the_file(tmp_path):
    pairs_path, out = tmp_path / 'pairs.yml', tmp_path / 'gate.yaml'
    write_pairs(pairs_path, PAIRS[2:])
    out.write_text('gate:\n  torch_threads: 1\n  rate_limit: 7\n  item_threshold: 0.5\n')
    assert main(['--pairs', str(pairs_path), '--out', str(out), '--sweeps', '1']) == 0
    config = GateConfig.from_yaml(str(out))
    assert (config.torch_threads, config.rate_limit) == (1, 7)
    assert config.item_threshold == GateConfig().item_threshold
