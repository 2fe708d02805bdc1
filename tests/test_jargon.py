"""No internal words where a user looks: the README, docs, examples, bundled data, the package's
text (docstrings and messages) and what the command line prints.

The sources are cited by author (Yang, Hals & Moan; the MSU thesis), never by a project
nickname ("seed 1"), a tracker number ("issue 14") or a path outside the repository
(``../shared``, a machine's folder). A random-phase seed ("seed 2026", ``seed = 7``) is fine.
"""

import re
from pathlib import Path

import pytest
import typer.main

from short_cases import EXAMPLES
from wearlife.cli import main
from wearlife.cli.commands import COMMANDS, load

ROOT = Path(__file__).resolve().parents[1]
JARGON = re.compile(
    r"\bseed[ _-]?[12]\b|\bseed[12]|\bthe seed(?!s| of|\s*\d)"
    r"|(?<!-)\bseed (figs?|tables?|eqs?|sec)\.?\s*\(?\d|\bseed's|\bseed prints"
    r"|\bissues?\b|\.\./shared|/work/"
    r"|shared/reference|/home/|/tmp/",
    re.IGNORECASE,
)
TEXT = ("*.md", "*.toml", "*.py", "*.csv", "*.txt")


def _user_files() -> list[Path]:
    files = [ROOT / "README.md", ROOT / "Makefile"]
    for folder in ("docs", "examples", "src/wearlife"):
        for pattern in TEXT:
            files += (ROOT / folder).rglob(pattern)
    return sorted(p for p in files if "__pycache__" not in p.parts)


def _hits(text: str, where: str) -> list[str]:
    return [
        f"{where}:{n}: {line.strip()[:120]}"
        for n, line in enumerate(text.splitlines(), 1)
        if JARGON.search(line)
    ]


def test_the_pattern_finds_nicknames_and_spares_random_seeds():
    for bad in (
        "seed Fig. 10",
        "seed 1 eq. 24",
        "Seed 2's Table 4",
        "seed1_comparison",
        "the issue's 8 bands",
        "as the seed evaluates it",
        "the seed's printed eq. A.4",
        "seed prints 2.70e5",
    ):
        assert JARGON.search(bad), bad
    for good in (
        "phase seed 2026",
        "seed = 7",
        "ten seeds",
        "seed 12",
        "the ten-seed table",
        "the seed of the phases",
    ):
        assert not JARGON.search(good), good


def test_no_internal_words_in_files_a_user_reads():
    hits = [h for p in _user_files() for h in _hits(p.read_text(), str(p.relative_to(ROOT)))]
    assert hits == [], "\n".join(hits)


def _help_pages() -> list[list[str]]:
    for name in COMMANDS:
        load(name)
    from wearlife.cli.app import app

    pages = [["--help"]]
    for name, command in typer.main.get_command(app).commands.items():
        pages.append([name, "--help"])
        for sub in getattr(command, "commands", {}):
            pages.append([name, sub, "--help"])
    return pages


def test_no_internal_words_in_the_help_of_any_command(capsys):
    hits = []
    for page in _help_pages():
        assert main(page) == 0
        captured = capsys.readouterr()
        hits += _hits(captured.out + captured.err, " ".join(page))
    assert hits == [], "\n".join(hits)


def _shortened(name: str, folder: Path) -> Path:
    """The example ``name`` with its 1500 s records cut to 200 s (statistics over 50-200 s)."""
    text = (EXAMPLES / name).read_text()
    if "duration = 1500.0" in text:
        text = re.sub(r"duration = 1500\.0", "duration = 200.0", text)
        text = re.sub(r"window = \[200\.0, 1[45]00\.0\]", "window = [50.0, 200.0]", text)
        text = text.replace("fit_interval = 200.0", "fit_interval = 50.0")
    path = folder / name
    path.write_text(text)
    return path


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(p.name for p in EXAMPLES.glob("*.toml")))
def test_no_internal_words_in_what_running_an_example_prints(name, tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["run", str(_shortened(name, tmp_path)), "-o", str(out)]) == 0
    captured = capsys.readouterr()
    printed = captured.out + captured.err + (out / "summary.json").read_text()
    for own in (str(tmp_path), str(ROOT)):  # the user's own folders are not jargon
        printed = printed.replace(own, "<folder>")
    hits = _hits(printed, name)
    assert hits == [], "\n".join(hits)
