"""README and docs/: every python snippet runs, every shell command exists with the options it
shows, no link leaves the repository, and every quoted number matches a fresh run within 1 %."""

import importlib.util
import json
import re
import shlex
from pathlib import Path

import numpy as np
import pytest

from wearlife.cli import main

ROOT = Path(__file__).resolve().parents[1]
DOCUMENTS = [ROOT / "README.md", *sorted((ROOT / "docs").rglob("*.md"))]
FENCE = re.compile(r"^```(\w*)\n(.*?)^```", re.S | re.M)


def _blocks(language: str) -> list[tuple[str, str]]:
    return [
        (f"{path.relative_to(ROOT)}#{i}", m.group(2))
        for path in DOCUMENTS
        for i, m in enumerate(FENCE.finditer(path.read_text(encoding="utf-8")))
        if m.group(1) == language
    ]


def _numbers_script():
    spec = importlib.util.spec_from_file_location("docs_numbers", ROOT / "scripts/docs_numbers.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_readme_is_short_and_self_contained():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    assert len(text.splitlines()) <= 250
    assert "make demo" in text and "make test" in text and "pip install -e ." in text
    assert ".venv/bin/wearlife" in text and "source .venv/bin/activate" in text


@pytest.mark.parametrize("path", DOCUMENTS, ids=lambda p: str(p.relative_to(ROOT)))
def test_links_stay_inside_the_repository(path):
    text = path.read_text(encoding="utf-8")
    assert "../shared" not in text and "/work/" not in text
    # the papers are named by their authors, not as "seed 1/seed 2"
    assert not re.search(r"\bseed[- ][12]\b(?!\d)", text, re.I), "name the source papers"
    for target in re.findall(r"\]\(([^)#]+)(?:#[^)]*)?\)", text):
        if target.startswith(("http://", "https://")):
            continue
        resolved = (path.parent / target).resolve()
        assert resolved.is_relative_to(ROOT), target
        docs_pages_of_others = {
            "hydrodynamics.md",
            "wec_model.md",
            "reliability.md",
            "diesel.md",
            "ring_film.md",
            "robustness.md",
        }
        if resolved.parent == ROOT / "docs" and resolved.name in docs_pages_of_others:
            continue  # written on other branches; linked from the index before they land
        assert resolved.exists(), target


# slow: a check of the documents (runs their cases, a free decay, BEM loads); what the code
# blocks call has fast tests of its own (test_fast_loop checks every module has one)
@pytest.mark.slow
def test_python_snippets_run(tmp_path, monkeypatch):
    """Every ```python block of README and docs runs, in order per file, in one namespace each."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "examples").symlink_to(ROOT / "examples")
    blocks = _blocks("python")
    assert len(blocks) >= 5
    namespaces: dict[str, dict] = {}
    for where, code in blocks:
        namespace = namespaces.setdefault(where.split("#")[0], {"__name__": "__docs__"})
        try:
            exec(compile(code, where, "exec"), namespace)
        except Exception as exc:  # pragma: no cover - the failure message is the point
            pytest.fail(f"{where}: {exc.__class__.__name__}: {exc}")


def _commands() -> list[list[str]]:
    out = []
    for _, block in _blocks("bash"):
        for line in block.replace("\\\n", " ").splitlines():
            line = line.split("#")[0].strip()
            for prefix in (".venv/bin/wearlife ", "wearlife "):
                if line.startswith(prefix):
                    out.append(shlex.split(line[len(prefix) :].replace("[", " ").replace("]", " ")))
    return out


def test_shell_commands_exist_with_their_options(capsys):
    """Each `wearlife SUB ...` line of the docs names a command, and options that its --help has."""
    commands = _commands()
    assert len(commands) >= 10
    helps: dict[tuple[str, ...], str] = {}
    for words in commands:
        if words[0].startswith("-"):
            path: tuple[str, ...] = ()
        else:
            path = (words[0], words[1]) if words[0] in ("hydro", "rii") else (words[0],)
        if path not in helps:
            capsys.readouterr()
            assert main([*path, "--help"]) == 0, path
            helps[path] = capsys.readouterr().out
        for option in (w.split("=")[0] for w in words if w.startswith("--")):
            if option not in ("--help", "--version", "--verbose", "--debug"):
                assert option in helps[path], (path, option)


def test_quoted_numbers_are_the_generated_ones():
    """Every <!--n:KEY-->TEXT<!--/n--> equals docs/numbers.json (run scripts/docs_numbers.py)."""
    script = _numbers_script()
    numbers = json.loads(script.NUMBERS.read_text())
    quoted = script.quoted()
    assert len(quoted) >= 20
    for path, key, text in quoted:
        assert key in numbers, f"{path.name}: {key} not in docs/numbers.json"
        assert text == numbers[key]["text"], (
            f"{path.name}: {key} quotes {text!r}, numbers.json has {numbers[key]['text']!r}; "
            "run python scripts/docs_numbers.py"
        )


def _compare_fresh(group: str) -> None:
    script = _numbers_script()
    stored = json.loads(script.NUMBERS.read_text())
    fresh = script.GROUPS[group]()
    assert fresh
    drift = [
        f"{k}: docs {stored[k]['value']:.6g}, fresh run {v['value']:.6g}"
        for k, v in fresh.items()
        if k not in stored or not np.isclose(v["value"], stored[k]["value"], rtol=0.01, atol=1e-12)
    ]
    assert not drift, "run python scripts/docs_numbers.py:\n" + "\n".join(drift)


def test_quoted_run_numbers_match_fresh_runs():
    _compare_fresh("runs")


@pytest.mark.slow
@pytest.mark.parametrize("group", ["seeds", "long_term", "control", "diesel", "flap"])
def test_quoted_sweep_and_seed_numbers_match_fresh_runs(group):
    _compare_fresh(group)
