"""Requests in a language the offline layer does not read are refused `unsupported_language`.

Measured on test/data/language_id.yml (written before the detector, frozen after one run; its
header has the first-run figures): every English text, in every style, must be read as
English; foreign texts must be caught at or above the floor below.
"""

from dataclasses import replace
import os

import pytest
import yaml

from planner_pkg.core.types import Preference
from planner_pkg.gate import GateConfig, SemanticGate
from planner_pkg.gate.language import guess_language

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'data', 'language_id.yml')
with open(DATA, encoding='utf-8') as _stream:
    SET = yaml.safe_load(_stream)
PREFERENCE = Preference(text='Put the books on the shelf.',
                        history=['Put the books on the shelf.'])
FOREIGN_FLOOR = 0.95   # first run: see the data file's header
# Siblings a detector may confuse without the reason being wrong about what matters.
SIBLINGS = [{'es', 'pt', 'ca', 'it', 'fr', 'ro'}, {'nl', 'de'}, {'sv', 'da', 'nb'},
            {'cs', 'sk', 'pl', 'sl', 'sh'}, {'id'}]


@pytest.fixture(scope='module')
def gate():
    return SemanticGate(replace(GateConfig(), rate_limit=0))


@pytest.fixture(scope='module')
def verdicts(gate):
    english = [(t, gate.decide(t, PREFERENCE)) for t in SET['english']]
    foreign = [(e['text'], e['lang'], gate.decide(e['text'], PREFERENCE))
               for e in SET['foreign']]
    return english, foreign


def _close(seen: str, want: str) -> bool:
    return seen == want or any({seen, want} <= group for group in SIBLINGS)


def test_language_set_figures(verdicts):
    english, foreign = verdicts
    kept = [t for t, r in english if r.reason != 'unsupported_language']
    caught = [(t, lang, r) for t, lang, r in foreign if r.reason == 'unsupported_language']
    named = [(t, lang, r) for t, lang, r in caught if f'({lang})' in r.detail]
    print(f'english kept {len(kept)}/{len(english)}; foreign caught {len(caught)}/'
          f'{len(foreign)}; language named exactly {len(named)}/{len(caught)}')
    for t, lang, r in foreign:
        if r.reason != 'unsupported_language' or f'({lang})' not in r.detail:
            print(f'  {lang}: {t!r} -> {r.reason}: {r.detail}')
    assert len(kept) == len(english), [t for t, r in english if t not in kept]
    assert len(caught) / len(foreign) >= FOREIGN_FLOOR


def test_a_caught_language_is_named_in_the_reason(verdicts):
    _, foreign = verdicts
    for text, lang, result in foreign:
        if result.reason == 'unsupported_language':
            assert 'reads as' in result.detail and 'English only' in result.detail
            seen = result.detail.split('(')[1].split(')')[0]
            assert _close(seen, lang), (text, lang, result.detail)


@pytest.mark.parametrize('text, code', [
    ('Pon los libros en la estantería.', 'es'), ('把书放在书架上。', 'zh'),
    ('Leg die Bücher ins Regal.', 'de')])
def test_the_issue_examples_are_refused_by_name(gate, text, code):
    result = gate.decide(text, PREFERENCE)
    assert (result.decision, result.reason) == ('rejected', 'unsupported_language')
    assert f'({code})' in result.detail and f'language_{code}' in result.flags


def test_scene_names_count_as_english():
    text = 'Pon el quesito en la cajita'
    assert guess_language(text).code == 'es'
    assert guess_language('put the quesito en la cajita', ['quesito', 'cajita']).english


def test_an_llm_deployment_may_accept_other_languages(gate):
    spanish = 'Pon los platos en el fregadero, por favor.'
    assert gate.decide(spanish, PREFERENCE).reason == 'unsupported_language'
    wider = SemanticGate(replace(GateConfig(), rate_limit=0, accept_languages=['en', 'es']),
                         embedder=gate.embedder)
    assert wider.decide(spanish, PREFERENCE).reason != 'unsupported_language'
    assert wider.decide('Leg die Bücher ins Regal.', PREFERENCE).reason == \
        'unsupported_language'
    anything = SemanticGate(replace(GateConfig(), rate_limit=0, accept_languages=['*']),
                            embedder=gate.embedder)
    assert anything.decide('Leg die Bücher ins Regal.', PREFERENCE).decision != 'rejected'


def test_language_config_reads_from_yaml_and_refuses_bad_values():
    config = GateConfig.from_mapping({'gate': {'accept_languages': ['EN', 'es']}})
    assert config.accept_languages == ('en', 'es')
    with pytest.raises(ValueError, match='accept_languages'):
        GateConfig(accept_languages='en')
