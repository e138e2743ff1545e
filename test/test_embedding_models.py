"""Encoder names: minilm (packaged), mpnet (assembled by `make mpnet`) or a folder path.

The name resolution needs no model: the assembled mpnet folder is faked in tmp_path. Only
`test_assembled_mpnet_encodes_768_dimensions` loads the real one, and skips (saying to run
`make mpnet`) where it is not assembled.
"""

import os

import pytest

from planner_pkg.core import embeddings
from planner_pkg.core.embeddings import (
    ASSEMBLED_STAMP,
    MODEL_ENV,
    MPNET_DIR_ENV,
    minilm_path,
    mpnet_path,
    resolve_model,
)


@pytest.fixture
def no_overrides(monkeypatch):
    monkeypatch.delenv(MODEL_ENV, raising=False)
    monkeypatch.delenv(MPNET_DIR_ENV, raising=False)
    return monkeypatch


@pytest.fixture
def fake_mpnet(no_overrides, tmp_path):
    folder = tmp_path / 'all-mpnet-base-v2'
    folder.mkdir()
    (folder / ASSEMBLED_STAMP).write_text('sha256 of the weights\n')
    no_overrides.setenv(MPNET_DIR_ENV, str(folder))
    return str(folder)


def test_minilm_is_the_default_and_the_packaged_model(no_overrides):
    assert os.path.isfile(os.path.join(minilm_path(), 'config.json'))
    assert resolve_model() == resolve_model('') == resolve_model('minilm') == minilm_path()
    assert resolve_model(' MiniLM ') == minilm_path()


def test_mpnet_resolves_to_the_assembled_folder(fake_mpnet, no_overrides):
    assert resolve_model('mpnet') == fake_mpnet
    no_overrides.setenv(MODEL_ENV, 'mpnet')
    assert resolve_model() == fake_mpnet
    assert resolve_model('minilm') == minilm_path()   # a name given beats the variable


def test_mpnet_not_assembled_is_one_sentence_naming_make_mpnet(no_overrides, tmp_path):
    half_done = tmp_path / 'all-mpnet-base-v2'
    half_done.mkdir()
    (half_done / 'model.safetensors').write_bytes(b'')   # no stamp: not verified, not used
    for folder in (half_done, tmp_path / 'missing'):
        no_overrides.setenv(MPNET_DIR_ENV, str(folder))
        with pytest.raises(RuntimeError) as error:
            resolve_model('mpnet')
        message = str(error.value)
        assert '`make mpnet`' in message and str(folder) in message
        assert '\n' not in message and message.count('. ') == 0


def test_default_mpnet_folder_is_in_the_user_cache(no_overrides, tmp_path):
    no_overrides.setenv('XDG_CACHE_HOME', str(tmp_path))
    assert mpnet_path() == str(tmp_path / 'planner_pkg' / 'all-mpnet-base-v2')
    no_overrides.delenv('XDG_CACHE_HOME')
    no_overrides.setenv('HOME', str(tmp_path))
    assert mpnet_path() == str(tmp_path / '.cache' / 'planner_pkg' / 'all-mpnet-base-v2')


def test_a_folder_path_is_taken_as_is_and_a_wrong_one_is_refused(no_overrides, tmp_path):
    assert resolve_model(str(tmp_path)) == str(tmp_path)
    no_overrides.setenv(MODEL_ENV, str(tmp_path))
    assert resolve_model() == str(tmp_path)
    with pytest.raises(RuntimeError, match='neither minilm nor mpnet'):
        resolve_model(str(tmp_path / 'nowhere'))
    with pytest.raises(RuntimeError, match='neither minilm nor mpnet'):
        resolve_model('mpnet-base')


def test_names_of_one_folder_share_one_embedder(fake_mpnet, no_overrides):
    class FakeEmbedder:
        def __init__(self, model_path):
            self.model_path = model_path

    no_overrides.setattr(embeddings, 'Embedder', FakeEmbedder)
    no_overrides.setattr(embeddings, '_SHARED', {})
    mpnet = embeddings.shared_embedder('mpnet')
    assert mpnet.model_path == fake_mpnet
    assert embeddings.shared_embedder(fake_mpnet) is mpnet
    no_overrides.setenv(MODEL_ENV, 'mpnet')
    assert embeddings.shared_embedder() is mpnet
    assert embeddings.shared_embedder('minilm') is not mpnet


def test_the_replanner_parameter_picks_the_offline_planner_encoder(monkeypatch):
    from planner_pkg.nodes import replanner

    asked = []
    monkeypatch.setattr(replanner, 'shared_embedder', lambda model: asked.append(model) or model)
    values = {spec.name: spec.default for spec in replanner.PARAMS}
    values.update(backend='embedding', embedding_model='mpnet')
    assert replanner.build_planner(values).embedder == 'mpnet' and asked == ['mpnet']
    values['embedding_model'] = ''   # the default: the shared embedder, loaded on first plan
    assert replanner.build_planner(values)._embedder is None and asked == ['mpnet']


def test_assembled_mpnet_encodes_768_dimensions(no_overrides):
    if not os.path.isfile(os.path.join(mpnet_path(), ASSEMBLED_STAMP)):
        pytest.skip(f'all-mpnet-base-v2 is not assembled in {mpnet_path()}; run `make mpnet`')
    embedder = embeddings.Embedder(resolve_model('mpnet'))
    vectors = embedder.encode(['Put the books on the shelf.', 'The books go on the shelf.'])
    assert embedder.dim == 768 and vectors.shape == (2, 768)
    assert vectors[0] @ vectors[1] > 0.7   # a rephrasing, by a real encoder
