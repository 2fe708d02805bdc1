"""Issue 18's adversarial corpus (tests/adversarial_corpus.py), in-process: every case ends
with its exit status, one line on stderr, no traceback, nothing left behind, in bounded time."""

import time

import pytest

from adversarial_corpus import CASES, apply, snapshot
from wearlife.cli import main

IN_PROCESS = [c for c in CASES if not c.subprocess_only]
#: Cases that wait out a default time-out (10 s of a silent scheduler); the same boundary is
#: checked fast with a short --connect-timeout (the corpus's "1 s wait" case)
SLOW = {"scheduler accepts and never answers"}


@pytest.mark.parametrize(
    "case",
    [pytest.param(c, marks=pytest.mark.slow) if c.name in SLOW else c for c in IN_PROCESS],
    ids=[c.name for c in IN_PROCESS],
)
def test_adversarial_case_is_clean(case, tmp_path, monkeypatch, capsys):
    scenario = case.build(tmp_path)
    apply(scenario, setattr_=monkeypatch.setattr, setitem=monkeypatch.setitem)
    before = snapshot(tmp_path)
    start = time.perf_counter()
    if scenario.context is not None:
        with scenario.context():
            status = main(scenario.argv)
    else:
        status = main(scenario.argv)
    elapsed = time.perf_counter() - start
    out, err = capsys.readouterr()
    assert status == scenario.expect, err
    assert "Traceback" not in err
    assert elapsed < scenario.timeout_s
    if scenario.expect == 0:
        assert scenario.check(out), out
        return
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1, err
    assert snapshot(tmp_path) == before  # nothing created, nothing removed
