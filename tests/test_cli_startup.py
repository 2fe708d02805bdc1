"""Start-up: ``--version``, ``--help`` and a mistyped command import none of the numerical stack,
and the command table that answers them lists exactly the commands, with their own help."""

import subprocess
import sys

import pytest
import typer.main

from wearlife.cli import main
from wearlife.cli.commands import COMMANDS, command_name, load

HEAVY = ("numpy", "scipy", "numba", "xarray", "matplotlib", "h5py")


def _modules_after(args: list[str]) -> tuple[int, set[str]]:
    code = (
        f"import sys; from wearlife.cli import main; status = main({args!r}); "
        f"print(status, ' '.join(m for m in {HEAVY!r} if m in sys.modules))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    ).stdout
    status, *loaded = out.strip().splitlines()[-1].split()
    return int(status), set(loaded)


@pytest.mark.parametrize("args", [["--version"], ["--help"], [], ["runn"], ["--verbose"]])
def test_no_command_imports_nothing_heavy(args):
    status, loaded = _modules_after(args)
    assert status in (0, 2)
    assert loaded == set(), loaded


#: commands whose help is answered from their signature alone (the body imports the library)
LIGHT_HELP = (
    ["life"],
    ["run"],
    ["demo"],
    ["wear"],
    ["report"],
    ["calibrate"],
    ["rii"],
    ["rii", "particles"],
    ["hydro"],
    ["hydro", "import"],
    ["hydro", "response"],
    ["sweep"],
    ["reliability"],
)


@pytest.mark.parametrize("command", LIGHT_HELP, ids=" ".join)
def test_a_commands_help_imports_nothing_heavy(command):
    status, loaded = _modules_after([*command, "--help"])
    assert status == 0
    assert loaded == set(), loaded


def test_the_light_signatures_use_the_librarys_own_words():
    """The words a light command names without importing the library are the library's."""
    from wearlife.cli import hydro, hydro_response
    from wearlife.config.bodies import FIXED
    from wearlife.hydro import state_space

    assert hydro.AUTO == state_space.AUTO
    assert hydro_response.SEA_BED == FIXED


def test_the_table_lists_every_command_with_its_own_help():
    for name in COMMANDS:
        assert load(name)
    from wearlife.cli.app import app

    group = typer.main.get_command(app)
    shown = {name for name, cmd in group.commands.items() if not cmd.hidden}
    assert shown == set(COMMANDS)
    for name, (_, text) in COMMANDS.items():
        first_paragraph = " ".join(group.commands[name].help.split("\n\n")[0].split())
        assert text == first_paragraph, name


def test_help_lists_the_commands_as_the_full_application_does(capsys):
    assert main(["--help"]) == 0
    listing = capsys.readouterr().out
    for name, (_, text) in COMMANDS.items():
        assert f"  {name} " in listing
        assert text.split()[0] in listing


def test_the_command_is_the_first_word_that_is_no_global_flag():
    assert command_name(["--verbose", "--debug", "run", "x.toml"]) == "run"
    assert command_name(["--version"]) is None
    assert not load("runn")
