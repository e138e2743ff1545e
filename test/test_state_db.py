"""Tests of the durable node state (planner_pkg.runtime.state): no ROS needed."""

import os
import sqlite3
import subprocess
import sys

import pytest

from planner_pkg.runtime.state import DISABLED, StateDB, resolve_state_dir

SCHEMA = ['CREATE TABLE IF NOT EXISTS history (revision INTEGER PRIMARY KEY, text TEXT)']


def test_state_dir_order(monkeypatch, tmp_path):
    monkeypatch.delenv('PLANNER_STATE_DIR', raising=False)
    monkeypatch.setenv('XDG_DATA_HOME', str(tmp_path / 'data'))
    assert resolve_state_dir('', 'home2') == str(tmp_path / 'data' / 'planner_pkg' / 'home2')
    monkeypatch.setenv('PLANNER_STATE_DIR', str(tmp_path / 'env'))
    assert resolve_state_dir() == str(tmp_path / 'env')
    assert resolve_state_dir(str(tmp_path / 'param')) == str(tmp_path / 'param')
    assert resolve_state_dir('None') == DISABLED


def test_committed_rows_survive_reopen_and_a_failed_transaction_rolls_back(tmp_path):
    db = StateDB(str(tmp_path), 'gate', SCHEMA)
    db.execute('INSERT INTO history VALUES (?, ?)', (1, 'books on the shelf'))
    with pytest.raises(ValueError):
        with db.transaction() as cur:
            cur.execute('INSERT INTO history VALUES (?, ?)', (2, 'half written'))
            raise ValueError('crash in the middle')
    db.close()
    again = StateDB(str(tmp_path), 'gate', SCHEMA)
    assert again.query('SELECT revision, text FROM history') == [(1, 'books on the shelf')]
    assert again.scalar('SELECT max(revision) FROM history') == 1
    assert again.query('PRAGMA journal_mode')[0][0] == 'wal'


def test_a_killed_writer_loses_no_committed_row(tmp_path):
    script = (
        'import os, sys\n'
        'from planner_pkg.runtime.state import StateDB\n'
        f'db = StateDB({str(tmp_path)!r}, "gate", {SCHEMA!r})\n'
        'db.execute("INSERT INTO history VALUES (1, \'kept\')")\n'
        'os.kill(os.getpid(), 9)\n')
    repo = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    proc = subprocess.run([sys.executable, '-c', script], cwd=repo, timeout=60,
                          env=dict(os.environ, PYTHONPATH=repo))
    assert proc.returncode == -9
    assert StateDB(str(tmp_path), 'gate', SCHEMA).query('SELECT text FROM history') == \
        [('kept',)]


def test_disabled_state_is_in_memory(tmp_path):
    db = StateDB(DISABLED, 'gate', SCHEMA)
    assert not db.durable
    db.execute('INSERT INTO history VALUES (1, "x")')
    assert StateDB(DISABLED, 'gate', SCHEMA).query('SELECT * FROM history') == []


def test_a_corrupt_file_is_one_clear_error(tmp_path):
    (tmp_path / 'gate.sqlite3').write_bytes(b'not a database at all' * 100)
    with pytest.raises(RuntimeError, match='cannot be opened'):
        StateDB(str(tmp_path), 'gate', SCHEMA)
    assert sqlite3.sqlite_version
