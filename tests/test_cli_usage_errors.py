"""Usage errors of the command line: each exits 2 with one line naming what is wrong.

The corpus covers every kind of usage error the CLI framework raises (typer >= 0.29 raises its
own bundled copy of click's exceptions, older typer raises click's): an unknown command or
option, a missing option or argument, a value that is not a number, an option given the wrong
number of values, a value outside its choices, and options on the wrong side of the command.
"""

from pathlib import Path

import pytest

from wearlife.cli import main
from wearlife.cli.boundary import classify

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
CASE = str(EXAMPLES / "wec_sphere.toml")
LIFE = ["life", "--wear-coefficient", "1e-15", "--sliding-speed", "0.2", "--allowed-wear", "2e-4"]

#: (name, arguments, words the one line must contain)
CORPUS = [
    ("unknown command", ["runn", CASE], ["No such command 'runn'", "Did you mean 'run'"]),
    ("unknown subcommand", ["hydro", "respons"], ["No such command 'respons'"]),
    ("unknown option", ["life", "--frob", "1"], ["No such option: --frob"]),
    ("unknown global option", ["--frob", "life"], ["No such option: --frob"]),
    ("missing required option", ["run", CASE], ["Missing option '--output'"]),
    ("missing argument", ["run", "-o", "OUT"], ["Missing argument"]),
    (
        "not a number",
        [*LIFE, "--contact-pressure", "6MPa"],
        ["'--contact-pressure'", "valid number"],
    ),
    (
        "not an integer",
        ["sweep", CASE, "-o", "OUT", "--workers", "two"],
        ["'--workers'", "valid integer"],
    ),
    ("option without its value", [*LIFE, "--contact-pressure"], ["'--contact-pressure'"]),
    (
        "wrong number of values",
        ["hydro", "response", "f.out", "--between", "float"],
        ["'--between' requires 2 arguments"],
    ),
    ("global option after the command", ["run", CASE, "-o", "OUT", "--verbose"], ["--verbose"]),
    ("command option before the command", ["-o", "OUT", "run", CASE], ["No such option: -o"]),
    ("extra argument", [*LIFE, "--contact-pressure", "6e6", "surplus"], ["unexpected extra"]),
]


@pytest.mark.parametrize(("name", "args", "words"), CORPUS, ids=[c[0] for c in CORPUS])
def test_usage_error_exits_2_with_one_line(name, args, words, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(args) == 2
    err = capsys.readouterr().err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith("error: "), lines[0]
    assert "internal error" not in err and "Traceback" not in err
    for word in words:
        assert word in lines[0], lines[0]
    assert list(tmp_path.iterdir()) == []  # nothing left behind


def test_global_option_after_the_command_says_where_it_belongs(capsys):
    assert main(["run", CASE, "-o", "OUT", "--verbose"]) == 2
    assert "put it before the command (wearlife --verbose COMMAND" in capsys.readouterr().err


def test_global_options_before_the_command_are_accepted(capsys):
    assert main(["--verbose", *LIFE, "--contact-pressure", "6e6", "--json"]) == 0
    assert '"hours"' in capsys.readouterr().out


def test_usage_error_of_plain_click_is_a_usage_error():
    click = pytest.importorskip("click")
    status, line = classify(click.UsageError("No such option: --frob"))
    assert (status, line) == (2, "error: No such option: --frob")
    assert classify(click.exceptions.Abort())[0] == 130


def test_usage_error_of_typer_bundled_click_is_a_usage_error():
    import typer

    status, line = classify(typer.BadParameter("must be positive"))
    assert status == 2 and line == "error: Invalid value: must be positive"
    assert classify(typer.Abort())[0] == 130


def test_tested_framework_versions_are_pinned():
    from importlib.metadata import requires, version

    pins = [r for r in requires("wearlife") if r.startswith("typer")]
    assert pins == ["typer<0.30,>=0.29"] or pins == ["typer>=0.29,<0.30"], pins
    major, minor = (int(x) for x in version("typer").split(".")[:2])
    assert (major, minor) == (0, 29)


def _usage_lines(group, prefix: str):
    """(usage line, command) of every command under the click group ``group``."""
    import typer

    for name, command in group.commands.items():
        path = f"{prefix} {name}"
        if hasattr(command, "commands"):
            yield from _usage_lines(command, path)
        else:
            ctx = typer.Context(command, info_name=path)
            yield command.get_usage(ctx), command


def test_usage_lines_name_arguments_as_typed_not_in_braces():
    """``Usage: wearlife run [OPTIONS] CASE.toml``: a required argument plain, an optional one
    in brackets, never typer's ``{CASE.toml}``; and the names agree with the error lines."""
    import typer.core
    import typer.main

    from wearlife.cli.app import app
    from wearlife.cli.commands import COMMANDS, load

    for name in COMMANDS:
        load(name)
    seen = 0
    for usage, command in _usage_lines(typer.main.get_command(app), "wearlife"):
        assert "{" not in usage and "}" not in usage, usage
        for param in command.params:
            if isinstance(param, typer.core.TyperArgument):
                shown = param.metavar or param.name.upper()
                assert (shown if param.required else f"[{shown}]") in usage.split(), usage
                seen += 1
    assert seen >= 5  # run, sweep, reliability, wear, report, hydro import/response, ...


STUDY_CASE = str(EXAMPLES / "wec_sphere_study.toml")


@pytest.mark.parametrize(
    ("args", "words"),
    [
        (["--connect-timeout", "0"], ["error: --connect-timeout = 0.0", "> 0"]),
        (["--worker-timeout", "-5"], ["error: --worker-timeout = -5.0", "> 0"]),
        (["--connect-timeout", "soon"], ["'--connect-timeout'", "valid number"]),
        (["--workers", "0"], ["error: --workers = 0", ">= 1"]),
        (["--scheduler", "http://host:1"], ["error: --scheduler"]),
    ],
)
def test_study_checks_the_sweep_options_as_sweep_does(args, words, capsys, tmp_path, monkeypatch):
    """``study`` shares sweep's options: a bad value exits 2 with one line, before any work."""
    monkeypatch.chdir(tmp_path)
    for command in ("study", "sweep"):
        case = STUDY_CASE if command == "study" else CASE
        assert main([command, case, "-o", "OUT", *args]) == 2
        lines = capsys.readouterr().err.strip().splitlines()
        assert len(lines) == 1, lines
        for word in words:
            assert word in lines[0], lines[0]
    assert list(tmp_path.iterdir()) == []


def test_study_passes_its_timeouts_to_the_run(monkeypatch, tmp_path, capsys):
    """``--connect-timeout`` and ``--worker-timeout`` reach run_study (parsed as seconds)."""
    from wearlife.cli import study as study_cli
    from wearlife.errors import InputError

    seen = []

    def run_study(loaded, output, **kw):
        seen.append((kw["connect_timeout"], kw["worker_timeout"]))
        raise InputError("run", "stopped", "by the test")

    monkeypatch.setattr(study_cli, "run_study", run_study)
    args = ["study", STUDY_CASE, "-o", str(tmp_path / "out")]
    assert main([*args, "--connect-timeout", "2.5", "--worker-timeout", "30"]) == 2
    assert main(args) == 2
    assert seen == [(2.5, 30.0), (10.0, 60.0)]  # given; else sweep's defaults
    assert "by the test" in capsys.readouterr().err
