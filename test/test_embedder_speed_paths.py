"""The encoder's two speed paths give the vectors the plain model gives.

1. The frozen TorchScript trace (`Embedder._trace`) replaces transformers' eager forward only
   when it matches; here it must be in use, and match on batches it was not traced with.
2. Encoding from several threads at once (`encode_ahead`, two callers) encodes each text once
   and hands every caller its vectors.
"""

import threading
import time

import numpy as np
import pytest

from planner_pkg.core.embeddings import TRACE_ENV, Embedder, shared_embedder

TEXTS = ['Put the books on the shelf and the toys in the box.', 'ok',
         'could you maybe put all of the red socks and the blue mugs in the laundry basket',
         'Tidy by kind.', 'the mugs -> the cupboard, the pens -> the drawer, the rest: shelf']


@pytest.fixture(scope='module')
def traced():
    return shared_embedder()


def test_the_trace_is_used_and_gives_the_eager_vectors_for_other_batches(traced, monkeypatch):
    assert traced.traced, 'the encoder fell back to the eager model: tracing failed here'
    monkeypatch.setenv(TRACE_ENV, '0')
    eager = Embedder(traced.model_path)
    assert not eager.traced
    for batch in (TEXTS[:1], TEXTS, TEXTS[1:3], [t.upper() for t in TEXTS]):
        assert np.array_equal(traced._encode_batch(batch), eager._encode_batch(batch))


def test_texts_asked_for_by_several_threads_at_once_are_encoded_once(traced, monkeypatch):
    texts = [f'{t} (variant {i})' for i, t in enumerate(TEXTS)]
    expected = traced._encode_batch(texts)
    encoded, inner = [], traced._encode_batch

    def slow(batch):
        encoded.extend(batch)
        time.sleep(0.2)          # long enough that the other callers arrive meanwhile
        return inner(batch)

    monkeypatch.setattr(traced, '_encode_batch', slow)
    traced.encode_ahead(texts[:3])
    results = {}
    callers = [threading.Thread(target=lambda k=k: results.__setitem__(k, traced.encode(texts)))
               for k in range(3)]
    for caller in callers:
        caller.start()
    for caller in callers:
        caller.join(10)
    assert sorted(encoded) == sorted(texts), 'a text was encoded twice (or not at all)'
    for k in range(3):
        np.testing.assert_allclose(results[k], expected, atol=1e-6)
