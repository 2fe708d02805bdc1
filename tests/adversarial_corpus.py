"""The adversarial corpus of issue 18: bad values, absurd sizes, file-system faults, broken
schedulers, concurrent writers, injected faults; and of issue 28: manifests that point out of
their folder, outputs that are inputs, malformed BEM files, control tables, CSV, TOML and
summaries, implausible scatter and regular-wave states, undamped resonance, the Diesel cost
(shared by tests/test_adversarial.py and scripts/adversarial.py).

Each :class:`Case` builds its files in a fresh folder and names the command line, the exit
status it must end with (2 for what the user caused, 1 for an injected internal fault, 130 for
an interrupt, 0 where the input is legitimate and must be accepted) and, for status 0, a check
of the output. A case is *clean* when the status is the expected one, stderr is at most one
line without a traceback, the folder holds exactly what it held before (for a refused
command) and the command ends within its time bound.

Only the standard library and ``wearlife.cli.main`` are imported, so the corpus runs against
any source tree (``scripts/adversarial.py --src`` compares the tree of an older commit).
"""

from __future__ import annotations

import fcntl
import json
import math
import os
import re
import shutil
import socket
import sys
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "src" / "wearlife" / "data"
EXAMPLES = ROOT / "examples"


@dataclass
class Scenario:
    """What a case runs: the command line, plus the state it must leave."""

    argv: list[str]
    expect: int = 2
    check: Callable[[str], bool] | None = None  # of stdout, for expect == 0
    inject: tuple[str, str, str] | None = None  # (module, attribute, corpus function name)
    block_import: tuple[str, ...] = ()  # modules made unimportable (a missing extra)
    context: Callable[[], object] | None = None  # a context manager kept open during the run
    timeout_s: float = 60.0


@dataclass(frozen=True)
class Case:
    """One adversarial input: its class (issue 18's headings) and how to build it."""

    name: str
    kind: str
    build: Callable[[Path], Scenario]
    subprocess_only: bool = False
    tags: tuple[str, ...] = field(default_factory=tuple)


# --- base cases --------------------------------------------------------------------------


def _edit(text: str, key: str, value: str) -> str:
    """Replace the value of the first ``key = ...`` line (comments kept out)."""
    pattern = re.compile(rf"^{re.escape(key)}\s*=.*$", re.MULTILINE)
    assert pattern.search(text), key
    return pattern.sub(f"{key} = {value}", text, count=1)


def record_case(
    tmp: Path, edits: dict[str, str] | None = None, csv_text: str | None = None
) -> Path:
    """The bundled wear_record example (seed 1's sea state record) with ``edits``."""
    shutil.copy(DATA / "example_record.csv", tmp / "example_record.csv")
    if csv_text is not None:
        (tmp / "example_record.csv").write_text(csv_text, encoding="utf-8")
    text = (DATA / "example_record.toml").read_text()
    for key, value in (edits or {}).items():
        text = _edit(text, key, value)
    path = tmp / "case.toml"
    path.write_text(text, encoding="utf-8")
    return path


def _case_file(source: Path, tmp: Path, edits: dict[str, str]) -> Path:
    text = source.read_text()
    for key, value in edits.items():
        text = _edit(text, key, value)
    path = tmp / "case.toml"
    path.write_text(text, encoding="utf-8")
    return path


def wec_linear_case(tmp: Path, **edits: str) -> Path:
    return _case_file(EXAMPLES / "wec_linear.toml", tmp, edits)


def wec_case(tmp: Path, **edits: str) -> Path:
    return _case_file(DATA / "wec_sphere.toml", tmp, edits)


def buoy_case(tmp: Path, **edits: str) -> Path:
    """The long-term linear_buoy example, frequency-domain (fast), with a 2-state scatter."""
    edits = {"method": '"spectral"', **edits}
    (tmp / "scatter.csv").write_text(
        "Hs,period,period_kind,probability\n1.5,8.0,Tz,0.6\n2.5,9.0,Tz,0.4\n", encoding="utf-8"
    )
    return _case_file(EXAMPLES / "long_term_linear_buoy.toml", tmp, edits)


def _run(case: Path, out: Path, *extra: str) -> list[str]:
    return ["run", str(case), "-o", str(out), *extra]


def _sweep(case: Path, tmp: Path, *extra: str) -> list[str]:
    return [
        "sweep",
        str(case),
        "--scatter",
        str(tmp / "scatter.csv"),
        "-o",
        str(tmp / "out"),
        "--no-progress",
        *extra,
    ]


# --- injected faults and helpers -----------------------------------------------------------


def fault(*args, **kwargs):
    """An internal fault: what a bug in a model would raise."""
    raise RuntimeError("injected fault")


def interrupt(*args, **kwargs):
    """Ctrl-C in the middle of the run."""
    raise KeyboardInterrupt


def bad_residual_case(loaded):
    """A wec run whose energy balance does not close (a diverged solver)."""
    from wearlife.results import CaseResult

    return CaseResult(summary={"energy": {"balance_residual": 0.3}, "life": {"hours": 5.0}})


@contextmanager
def silent_server() -> Iterator[str]:
    """A TCP server on 127.0.0.1 that accepts and never answers; yields its address."""
    server = socket.socket()
    server.bind(("127.0.0.1", 0))
    server.listen(16)
    held: list[socket.socket] = []
    stop = threading.Event()

    def accept() -> None:
        server.settimeout(0.2)
        while not stop.is_set():
            try:
                held.append(server.accept()[0])
            except OSError:
                continue

    thread = threading.Thread(target=accept, daemon=True)
    thread.start()
    try:
        yield f"tcp://127.0.0.1:{server.getsockname()[1]}"
    finally:
        stop.set()
        thread.join()
        for conn in held:
            conn.close()
        server.close()


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextmanager
def held_lock(folder: Path) -> Iterator[None]:
    """Another process writing ``folder``: its lock file held with flock."""
    fd = os.open(folder / ".wearlife.lock", os.O_CREAT | os.O_RDWR)
    fcntl.flock(fd, fcntl.LOCK_EX)
    try:
        yield
    finally:
        (folder / ".wearlife.lock").unlink()
        os.close(fd)


def _strict_json(stdout: str) -> bool:
    def refuse(name: str) -> float:
        raise ValueError(name)

    try:
        data = json.loads(stdout, parse_constant=refuse)
    except ValueError:
        return False
    return data.get("hours") is None or math.isfinite(data["hours"])


def _ran(stdout: str) -> bool:
    return "wrote" in stdout or "results in" in stdout


# --- the corpus --------------------------------------------------------------------------


def _scenarios() -> list[Case]:
    cases: list[Case] = []

    def add(name: str, kind: str, subprocess_only: bool = False):
        def register(build: Callable[[Path], Scenario]) -> Callable[[Path], Scenario]:
            cases.append(Case(name, kind, build, subprocess_only))
            return build

        return register

    # error boundary: files and faults
    @add("output is a file", "boundary")
    def _(tmp):
        (tmp / "out").write_text("x")
        return Scenario(_run(record_case(tmp), tmp / "out"))

    @add("output is a dangling symlink", "boundary")
    def _(tmp):
        (tmp / "out").symlink_to(tmp / "nowhere")
        return Scenario(_run(record_case(tmp), tmp / "out"))

    @add("output below a file", "boundary")
    def _(tmp):
        (tmp / "f").write_text("x")
        return Scenario(_run(record_case(tmp), tmp / "f" / "out"))

    @add("empty record CSV", "boundary")
    def _(tmp):
        return Scenario(_run(record_case(tmp, csv_text=""), tmp / "out"))

    @add("record CSV with a header only", "boundary")
    def _(tmp):
        return Scenario(_run(record_case(tmp, csv_text="time,position\n"), tmp / "out"))

    @add("case file is a folder", "boundary")
    def _(tmp):
        (tmp / "c.toml").mkdir()
        return Scenario(_run(tmp / "c.toml", tmp / "out"))

    @add("internal fault in the model", "boundary")
    def _(tmp):
        return Scenario(
            _run(record_case(tmp), tmp / "out"),
            expect=1,
            inject=("wearlife.cases", "run_case", "fault"),
        )

    @add("Ctrl-C during the run", "boundary")
    def _(tmp):
        return Scenario(
            _run(record_case(tmp), tmp / "out"),
            expect=130,
            inject=("wearlife.cases", "run_case", "interrupt"),
        )

    @add("missing extra: openturns", "boundary")
    def _(tmp):
        case = buoy_case(tmp)
        return Scenario(
            ["reliability", str(case), "--from", str(tmp), "-o", str(tmp / "out")],
            block_import=("openturns",),
        )

    @add("missing extra: capytaine", "boundary")
    def _(tmp):
        return Scenario(
            ["hydro", "sphere", "--radius", "5", "--draft", "3", "-o", str(tmp / "out")],
            block_import=("capytaine",),
        )

    @add("missing extra: dask", "boundary")
    def _(tmp):
        return Scenario(
            _sweep(buoy_case(tmp), tmp, "--workers", "2"),
            block_import=("distributed", "dask.distributed"),
        )

    @add("--debug after the command", "boundary")
    def _(tmp):
        return Scenario(
            _run(record_case(tmp), tmp / "out", "--debug"),
            expect=0,
            check=_ran,
        )

    # resolution and residual guards
    @add("wec dt = 20 s", "resolution")
    def _(tmp):
        return Scenario(
            _run(wec_case(tmp, dt="20.0", output_dt="20.0", excitation_dt="20.0"), tmp / "out")
        )

    @add("wec_linear dt = 20 s", "resolution")
    def _(tmp):
        return Scenario(_run(wec_linear_case(tmp, dt="20.0", output_dt="20.0"), tmp / "out"))

    @add("linear_buoy realisation time_step = 20 s", "resolution")
    def _(tmp):
        return Scenario(_run(buoy_case(tmp, method='"realisation"', time_step="20.0"), tmp / "out"))

    @add("wec energy balance residual 0.3", "resolution")
    def _(tmp):
        return Scenario(
            _run(wec_case(tmp), tmp / "out"),
            inject=("wearlife.cases", "run_case", "bad_residual_case"),
        )

    # units of records
    @add("NetCDF record position in furlong", "units")
    def _(tmp):
        return Scenario(_run(_netcdf_record(tmp, "furlong"), tmp / "out"))

    @add("CSV record position [parsec]", "units")
    def _(tmp):
        text = (
            (DATA / "example_record.csv")
            .read_text()
            .replace("time,position", "time,position [parsec]", 1)
        )
        return Scenario(_run(record_case(tmp, csv_text=text), tmp / "out"))

    @add("CSV record time in metres", "units")
    def _(tmp):
        text = (
            (DATA / "example_record.csv")
            .read_text()
            .replace("time,position", "time [m],position", 1)
        )
        return Scenario(_run(record_case(tmp, csv_text=text), tmp / "out"))

    # cost before work
    @add("n_harmonics = 1e7 (a float)", "cost")
    def _(tmp):
        return Scenario(_run(wec_linear_case(tmp, n_harmonics="1e7", d_omega="2e-7"), tmp / "out"))

    @add("wec_linear duration = 1e7 s", "cost")
    def _(tmp):
        return Scenario(_run(wec_linear_case(tmp, duration="1e7"), tmp / "out"))

    @add("wec dt = 1e-7 s", "cost")
    def _(tmp):
        return Scenario(_run(wec_case(tmp, dt="1e-7"), tmp / "out"))

    @add("diesel crank_angle_step = 4 pi / 2e8", "cost")
    def _(tmp):
        step = repr(4 * math.pi / 2e8)
        return Scenario(
            _run(
                _case_file(EXAMPLES / "diesel_12l.toml", tmp, {"crank_angle_step": step}),
                tmp / "out",
            )
        )

    @add("wear_record fit_interval = 1e-6 s", "cost")
    def _(tmp):
        return Scenario(_run(record_case(tmp, {"fit_interval": "1e-6"}), tmp / "out"))

    # output folders
    @add("concurrent writer holds the folder", "folders")
    def _(tmp):
        out = tmp / "out"
        out.mkdir()
        return Scenario(_run(record_case(tmp), out, "--overwrite"), context=lambda: held_lock(out))

    @add("--resume into a run's folder", "folders")
    def _(tmp):
        out = tmp / "out"
        out.mkdir()
        (out / "summary.json").write_text(
            json.dumps({"output": {"command": "run", "kind": "wear_record"}})
        )
        (out / "timeseries.nc").write_text("x")
        return Scenario(_sweep(buoy_case(tmp), tmp, "--resume"))

    @add("sweep --workers 0", "folders")
    def _(tmp):
        return Scenario(_sweep(buoy_case(tmp), tmp, "--workers", "0"))

    @add("sweep resumes over a corrupt state {}", "folders")
    def _(tmp):
        states = tmp / "out" / "states"
        states.mkdir(parents=True)
        (tmp / "out" / "scatter.csv").write_text(
            "Hs,period,period_kind,probability\n1.5,8.0,Tz,0.6\n2.5,9.0,Tz,0.4\n"
        )
        (states / "state_00000.json").write_text("{}")
        return Scenario(_sweep(buoy_case(tmp), tmp, "--resume"))

    # dask schedulers
    @add("scheduler address without port", "dask")
    def _(tmp):
        return Scenario(_sweep(buoy_case(tmp), tmp, "--scheduler", "tcp://127.0.0.1"))

    @add("scheduler address http://", "dask")
    def _(tmp):
        return Scenario(_sweep(buoy_case(tmp), tmp, "--scheduler", "http://127.0.0.1:8080"))

    @add("scheduler: nothing listening", "dask")
    def _(tmp):
        port = _free_port()
        return Scenario(
            _sweep(buoy_case(tmp), tmp, "--scheduler", f"tcp://127.0.0.1:{port}"),
            timeout_s=20,
        )

    @add("scheduler accepts and never answers", "dask")
    def _(tmp):
        server = silent_server()
        address = server.__enter__()
        return Scenario(
            _sweep(buoy_case(tmp), tmp, "--scheduler", address),  # default wait: 10 s
            context=lambda: _closing(server),
            timeout_s=20,
        )

    @add("scheduler accepts and never answers, 1 s wait", "dask")
    def _(tmp):
        server = silent_server()
        address = server.__enter__()
        return Scenario(
            _sweep(buoy_case(tmp), tmp, "--scheduler", address, "--connect-timeout", "1"),
            context=lambda: _closing(server),
            timeout_s=10,
        )

    # strict JSON, BOM, probability sums
    @add("life --json with an infinite life", "json")
    def _(tmp):
        return Scenario(
            [
                "life",
                "--wear-coefficient",
                "1e-30",
                "--contact-pressure",
                "1e-100",
                "--sliding-speed",
                "1e-100",
                "--allowed-wear",
                "1e100",
                "--json",
            ],
            expect=0,
            check=_strict_json,
        )

    @add("UTF-8 BOM in TOML and CSV", "json")
    def _(tmp):
        case = record_case(tmp)
        for path in (case, tmp / "example_record.csv"):
            path.write_bytes(b"\xef\xbb\xbf" + path.read_bytes())
        return Scenario(_run(case, tmp / "out"), expect=0, check=_ran)

    @add("scatter probabilities summing to 0.999", "json")
    def _(tmp):
        case = buoy_case(tmp)
        (tmp / "scatter.csv").write_text(
            "Hs,period,period_kind,probability\n1.5,8.0,Tz,0.599\n2.5,9.0,Tz,0.4\n"
        )
        return Scenario(_sweep(case, tmp), expect=0, check=_ran)

    # absurd numbers
    for name, build_case in (
        ("Hs = 1e308", lambda t: wec_linear_case(t, Hs="1e308")),
        ("radius = 1e308", lambda t: wec_linear_case(t, radius="1e308")),
        ("T2 = 1e-300", lambda t: wec_linear_case(t, T2="1e-300")),
        ("dt = 1e-9", lambda t: wec_linear_case(t, dt="1e-9", output_dt="1e-9")),
        ("radius = 1e-300", lambda t: wec_linear_case(t, radius="1e-300")),
        ("wear coefficient = 1e-320", lambda t: record_case(t, {"wear_coefficient": "1e-320"})),
        ("wec Hs = 1e308", lambda t: wec_case(t, Hs="1e308")),
    ):
        cases.append(Case(name, "absurd", lambda t, b=build_case: Scenario(_run(b(t), t / "out"))))

    @add("hydro sphere --radius 1e308", "absurd")
    def _(tmp):
        return Scenario(["hydro", "sphere", "--radius", "1e308", "-o", str(tmp / "out")])

    @add("life --wear-coefficient 1e-320", "absurd")
    def _(tmp):
        return Scenario(
            [
                "life",
                "--wear-coefficient",
                "1e-320",
                "--contact-pressure",
                "6e6",
                "--sliding-speed",
                "0.28",
                "--allowed-wear",
                "2e-4",
            ]
        )

    @add("rii --branching-ratio 1.5", "absurd")
    def _(tmp):
        return Scenario(
            [
                "rii",
                "particles",
                "--activity-uci",
                "10",
                "--half-life-s",
                "1e6",
                "--branching-ratio",
                "1.5",
            ]
        )

    _round_three(add)
    _malformed_inputs(add)
    _malformed_tables(add)
    _implausible_states(add)
    return cases


def _manifest_folder(tmp: Path, output: dict) -> Path:
    """A results folder received from somebody else: its summary.json lists ``output``."""
    out = tmp / "out"
    out.mkdir()
    (out / "summary.json").write_text(json.dumps({"wearlife_version": "0", "output": output}))
    (tmp / "victim.txt").write_text("not wearlife's")
    return out


def _report_folder(tmp: Path, summary: object | bytes) -> list[str]:
    out = tmp / "res"
    out.mkdir()
    data = summary if isinstance(summary, bytes) else json.dumps(summary).encode()
    (out / "summary.json").write_bytes(data)
    return ["report", str(out), "-o", str(tmp / "page.html")]


def _swept(tmp: Path) -> Path:
    """A finished two-state sweep of the linear_buoy case in ``tmp/out``."""
    from wearlife.cli import main

    case = buoy_case(tmp)
    assert main(_sweep(case, tmp)) == 0
    return case


def _round_three(add) -> None:
    """Issue 28's cases: --overwrite and its manifest, outputs that are inputs, the report."""

    for label, output in (
        ("a '../victim.txt' entry", {"files": ["summary.json", "../victim.txt"]}),
        ("an absolute entry", {"files": ["{tmp}/victim.txt"]}),
        ("folders = ['..']", {"files": ["summary.json"], "folders": [".."]}),
        ("a non-string entry", {"files": [["summary.json"]]}),
        ("files that is a string", {"files": "summary.json"}),
        ("an entry of another name", {"files": ["victim.txt"]}),
    ):

        def build(tmp, output=output):
            text = json.dumps(output).replace("{tmp}", str(tmp))
            out = _manifest_folder(tmp, json.loads(text))
            return Scenario(_run(record_case(tmp), out, "--overwrite"))

        add(f"--overwrite with a manifest holding {label}", "folders")(build)

    @add("--overwrite with states linked out of the folder", "folders")
    def _(tmp):
        out = _manifest_folder(tmp, {"files": ["summary.json"], "folders": []})
        (tmp / "elsewhere").mkdir()
        (tmp / "elsewhere" / "mine.json").write_text("{}")
        (out / "states").symlink_to(tmp / "elsewhere")
        case = buoy_case(tmp)
        return Scenario(
            _sweep(case, tmp, "--overwrite"),
            expect=0,
            check=lambda stdout: _ran(stdout) and (tmp / "elsewhere" / "mine.json").is_file(),
        )

    @add("run -o the case's own folder --overwrite", "folders")
    def _(tmp):
        return Scenario(_run(record_case(tmp), tmp, "--overwrite"))

    @add("reliability --from DIR -o DIR --overwrite", "folders")
    def _(tmp):
        case = _swept(tmp)
        out = str(tmp / "out")
        return Scenario(["reliability", str(case), "--from", out, "-o", out, "--overwrite"])

    @add("report DIR -o DIR/summary.json --overwrite", "report")
    def _(tmp):
        case = record_case(tmp)
        from wearlife.cli import main

        assert main(_run(case, tmp / "out")) == 0
        out = tmp / "out"
        return Scenario(["report", str(out), "-o", str(out / "summary.json"), "--overwrite"])

    @add("report -o an existing folder", "report")
    def _(tmp):
        argv = _report_folder(tmp, {"case": {"kind": "wear_record"}})
        (tmp / "page.html").mkdir()
        return Scenario(argv)

    @add("report -o into a missing folder", "report")
    def _(tmp):
        argv = _report_folder(tmp, {"case": {"kind": "wear_record"}})
        return Scenario([*argv[:-1], str(tmp / "missing" / "page.html")])

    for label, summary in (
        ("a JSON list", [1, 2]),
        ("not UTF-8", b'{"case": "\xff\xfe"}'),
        ("a string life", {"long_term": {"life": {"hours": "long"}}, "sweep": {}}),
        (
            "an energy table lacking keys",
            {"case": {"kind": "wec"}, "energy": {"generator_mean_power": 1.0}},
        ),
        ("case a string", {"case": "wec"}),
    ):
        add(f"report on a summary.json that is {label}", "report")(
            lambda tmp, summary=summary: Scenario(_report_folder(tmp, summary))
        )


def _wamit(tmp: Path, edit: Callable[[list[str]], list[str]]) -> list[str]:
    """``hydro import`` of the shipped WAMIT RM3 file with its lines edited."""
    lines = (DATA / "rm3_wamit.out").read_text().splitlines()
    (tmp / "rm3.out").write_text("\n".join(edit(lines)) + "\n")
    return ["hydro", "import", str(tmp / "rm3.out"), "--body", "float", "-o", str(tmp / "out")]


def _replace_line(lines: list[str], start: str, new: str) -> list[str]:
    k = next(i for i, line in enumerate(lines) if line.strip().startswith(start))
    return [*lines[:k], new, *lines[k + 1 :]]


def _cut_in_last_excitation(lines: list[str]) -> list[str]:
    """The file cut two rows into the exciting forces of its last period."""
    last = max(i for i, line in enumerate(lines) if "DIFFRACTION EXCITING" in line)
    row = next(i for i in range(last, len(lines)) if lines[i].strip()[:1].isdigit())
    return lines[: row + 2]


def _capytaine(tmp: Path, edit: Callable | None = None) -> list[str]:
    """``hydro import`` of a small capytaine-layout heave dataset (``edit`` applied)."""
    import numpy as np
    import xarray as xr

    w = np.linspace(0.2, 3.0, 15)
    dof = ["Heave"]
    a = (1e5 + 2e4 / (1 + w**2))[:, None, None]
    b = (5e4 * w**2 * np.exp(-(w**2)))[:, None, None]
    f = np.stack([1e5 * np.exp(-w / 2), 1e4 * w])[:, :, None, None]  # (complex, omega, dir, dof)
    ds = xr.Dataset(
        {
            "added_mass": (("omega", "radiating_dof", "influenced_dof"), a),
            "radiation_damping": (("omega", "radiating_dof", "influenced_dof"), b),
            "hydrostatic_stiffness": (("influenced_dof", "radiating_dof"), [[7.9e5]]),
            "inertia_matrix": (("influenced_dof", "radiating_dof"), [[2.7e5]]),
            "excitation_force": (("complex", "omega", "wave_direction", "influenced_dof"), f),
        },
        coords={
            "omega": w,
            "radiating_dof": dof,
            "influenced_dof": dof,
            "wave_direction": [0.0],
            "complex": ["re", "im"],
            "rho": 1025.0,
            "g": 9.81,
            "water_depth": np.inf,
        },
    )
    if edit is not None:
        ds = edit(ds)
    ds.to_netcdf(tmp / "bem.nc", engine="h5netcdf")
    # a crude synthetic table: the reader is under test here, not the radiation fit
    return [
        "hydro", "import", str(tmp / "bem.nc"), "-o", str(tmp / "out"), "--order", "2",
        "--accept-poor-fit",
    ]  # fmt: skip


def _malformed_inputs(add) -> None:
    """Issue 28's malformed BEM files, control tables, CSV, TOML and JSON inputs."""
    for label, edit in (
        ("truncated inside the last frequency block", _cut_in_last_excitation),
        (
            "truncated after 'Radii of gyration:'",
            lambda ls: ls[: next(i for i, x in enumerate(ls) if "Radii of gyration:" in x) + 1],
        ),
        ("with 'Gravity:' a non-number", lambda ls: _replace_line(ls, "Gravity:", " Gravity: g")),
        (
            "with a Volumes line of one number",
            lambda ls: _replace_line(ls, "Volumes", " Volumes (VOLX,VOLY,VOLZ):   725.833"),
        ),
        (
            "with a NaN restoring coefficient",
            lambda ls: _replace_line(ls, "C(3,3)", " C(3,3): NaN"),
        ),
    ):
        add(f"WAMIT .out {label}", "malformed")(lambda tmp, edit=edit: Scenario(_wamit(tmp, edit)))

    @add("BEM file path that is a folder", "malformed")
    def _(tmp):
        (tmp / "bem.nc").mkdir()
        return Scenario(["hydro", "import", str(tmp / "bem.nc"), "-o", str(tmp / "out")])

    @add("capytaine NetCDF, well-formed (accepted)", "malformed")
    def _(tmp):
        return Scenario(_capytaine(tmp), expect=0, check=_ran)

    for label, edit in (
        ("without rho", lambda ds: ds.drop_vars("rho")),
        (
            "with added_mass on the wrong dimensions",
            lambda ds: ds.assign(
                added_mass=(("omega", "wave_direction", "influenced_dof"), ds.added_mass.values)
            ),
        ),
        (
            "with an excitation without wave_direction",
            lambda ds: ds.assign(
                excitation_force=(
                    ("complex", "omega", "influenced_dof"),
                    ds.excitation_force.values[:, :, 0, :],
                )
            ),
        ),
    ):
        add(f"capytaine NetCDF {label}", "malformed")(
            lambda tmp, edit=edit: Scenario(_capytaine(tmp, edit))
        )


def _control_table(tmp: Path, name: str, text: str | None) -> list[str]:
    """``run`` of the bundled wec case with a ``[control.table]`` file ``name`` (``text``)."""
    if text is None:
        (tmp / name).mkdir()
    else:
        (tmp / name).write_text(text)
    case = wec_case(tmp)
    case.write_text(case.read_text() + f'\n[control.table]\nfile = "{name}"\n')
    return _run(case, tmp / "out")


def _calibrate(history: Path) -> list[str]:
    return [
        "calibrate",
        str(history),
        "--mean-wear-power-w",
        "30",
        "--mean-piston-speed",
        "8",
    ]


def _malformed_tables(add) -> None:
    """Issue 28's malformed control tables, CSV cells, deep TOML and binary CSV files."""
    for label, name, text in (
        (
            "a setting given as a TOML table",
            "t.toml",
            "hs = [1, 2]\ntp = [5, 10]\ngenerator_damping = {a = 1}\n",
        ),
        (
            "an axis given as a TOML table",
            "t.toml",
            "hs = {a = 1}\ntp = [5, 10]\ngenerator_damping = [[1, 1], [1, 1]]\n",
        ),
        ("nested 50 000 deep", "t.toml", "hs = " + "[" * 50000 + "]" * 50000 + "\n"),
        ("that is a folder", "t.toml", None),
        (
            "with a cell over the CSV field limit",
            "t.csv",
            "hs,tp,generator_damping\n" + "1" * 200_000 + ",5,1\n",
        ),
    ):
        add(f"control table {label}", "malformed")(
            lambda tmp, name=name, text=text: Scenario(_control_table(tmp, name, text))
        )

    @add("case file nested 50 000 deep", "malformed")
    def _(tmp):
        case = tmp / "case.toml"
        case.write_text("x = " + "[" * 50000 + "]" * 50000 + "\n")
        return Scenario(_run(case, tmp / "out"))

    @add("record CSV header cell over the CSV field limit", "malformed")
    def _(tmp):
        return Scenario(_run(record_case(tmp, csv_text="x" * 200_000 + "\n1\n"), tmp / "out"))

    @add("scatter CSV cell over the CSV field limit", "malformed")
    def _(tmp):
        case = buoy_case(tmp)
        (tmp / "scatter.csv").write_text(
            "Hs,period,period_kind,probability\n" + "1" * 200_000 + ",8.0,Tz,1.0\n"
        )
        return Scenario(_sweep(case, tmp))

    @add("scatter path is a folder", "malformed")
    def _(tmp):
        case = buoy_case(tmp)
        (tmp / "scatter.csv").unlink()
        (tmp / "scatter.csv").mkdir()
        return Scenario(_sweep(case, tmp))

    @add("binary calibration history", "malformed")
    def _(tmp):
        (tmp / "h.csv").write_bytes(bytes(range(256)) * 8)
        return Scenario(_calibrate(tmp / "h.csv"))


def _regular_wave(tmp: Path, height: float, period: float) -> Path:
    """The wec_linear example in a regular wave of ``height`` [m] and ``period`` [s]."""
    case = wec_linear_case(tmp)
    sea = f'[sea_state]\nkind = "regular"\nheight = {height}\nperiod = {period}\n'
    case.write_text(case.read_text().replace("[sea_state]\n", sea, 1))
    return case


def _implausible_states(add) -> None:
    """Issue 28's sea states from a scatter diagram or a regular wave beyond a case's ranges."""
    for label, row in (("Hs = 5000 m", "5000.0,8.0"), ("a period of 1e4 s", "1.5,1e4")):

        def build(tmp, row=row):
            case = buoy_case(tmp)
            (tmp / "scatter.csv").write_text(
                f"Hs,period,period_kind,probability\n{row},Tz,0.5\n2.5,9.0,Tz,0.5\n"
            )
            return Scenario(_sweep(case, tmp))

        add(f"scatter state with {label}", "absurd")(build)

    for n_omega in ("200", "201", "1000"):
        add(f"undamped linear_buoy, spectral, n_omega = {n_omega}", "absurd")(
            lambda tmp, n=n_omega: Scenario(
                _run(
                    buoy_case(tmp, radiation_damping="0.0", pto_damping="0.0", n_omega=n),
                    tmp / "out",
                )
            )
        )

    @add("regular wave H = 1000 m, T = 8 s (steepness 10)", "absurd")
    def _(tmp):
        return Scenario(_run(_regular_wave(tmp, 1000.0, 8.0), tmp / "out"))


@contextmanager
def _closing(manager) -> Iterator[None]:
    try:
        yield
    finally:
        manager.__exit__(None, None, None)


def _netcdf_record(tmp: Path, unit: str) -> Path:
    import numpy as np
    import xarray as xr

    t = np.arange(0.0, 300.0, 0.1)
    ds = xr.Dataset(
        {"position": ("time", 0.5 * np.sin(2 * np.pi * 0.1 * t), {"units": unit})},
        coords={"time": ("time", t, {"units": "s"})},
    )
    ds.to_netcdf(tmp / "rec.nc", engine="h5netcdf")
    case = record_case(tmp, {"path": '"rec.nc"', "window": "[20.0, 280.0]", "fit_interval": "20.0"})
    return case


CASES: list[Case] = _scenarios()


def snapshot(folder: Path) -> set[str]:
    """Relative paths of everything below ``folder`` (links not followed)."""
    return {str(p.relative_to(folder)) for p in folder.rglob("*")}


def subprocess_main(name: str, tmp: str) -> None:
    """Entry of one case in a child process: apply its injection, run ``wearlife.cli.main``."""
    case = next(c for c in CASES if c.name == name)
    scenario = case.build(Path(tmp))
    apply(scenario, setattr_=setattr)
    from wearlife.cli import main

    with _context(scenario):
        sys.exit(main(scenario.argv))


@contextmanager
def _context(scenario: Scenario) -> Iterator[None]:
    if scenario.context is None:
        yield
        return
    with scenario.context():
        yield


def _setitem(mapping: dict, key: str, value: object) -> None:
    mapping[key] = value


def apply(scenario: Scenario, setattr_: Callable, setitem: Callable | None = None) -> None:
    """Apply the scenario's injection (``setattr_``/``setitem``: monkeypatch's or the builtins)."""
    import importlib

    for name in scenario.block_import:
        (setitem or _setitem)(sys.modules, name, None)
    if scenario.inject is not None:
        module, attribute, function = scenario.inject
        setattr_(importlib.import_module(module), attribute, globals()[function])
