"""Output folders: claimed before work, locked against other writers, tidy on failure.

:func:`claim_output` is the one way a command gets its output folder:

* the folder is checked before any work (not a file, not a dangling link, writable) and created
  if absent; a non-empty folder is refused unless ``overwrite`` (or ``resume`` for a sweep);
* an exclusive lock (``fcntl.flock`` on ``.wearlife.lock``, released by the kernel even when the
  process is killed) makes a second writer of the same folder fail at once with a message;
* every file a command writes is listed in the ``output`` table of the ``summary.json`` it
  writes last (with the command and the case kind), so ``overwrite`` removes exactly the files
  wearlife wrote there before, all of them (an older wearlife folder without that table: the
  files wearlife names ``summary.json``, ``*.nc``, ``*.png``, ``scatter.csv``,
  ``states/*.json``; a folder wearlife did not write: nothing but the files it writes), and
  ``resume`` is refused unless the folder is a sweep (or a design study) of the same case kind;
* the manifest is trusted only as far as it names files wearlife writes *inside* the folder
  (:func:`check_manifest`: a plain name ``*.json``/``*.nc``/``*.png``/``*.csv`` or one in a
  plain sub-folder, no ``..``, no absolute path, no link out of the folder); a folder received
  from somebody else cannot make ``overwrite`` remove anything outside it;
* an output folder that is, or contains, one of the command's inputs is refused;
* temporary files ``.*.tmp`` left by a killed write are removed;
* when the command fails or is interrupted (Ctrl-C, SIGTERM; also a signal that compiled code
  swallowed, :func:`wearlife.interrupts.raise_pending`), what it wrote is removed, and so is
  the folder if it created it; a sweep keeps its finished sea states for ``--resume``.
"""

from __future__ import annotations

import fcntl
import json
import os
import re
import shutil
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field, replace
from pathlib import Path

from wearlife import interrupts
from wearlife.errors import InputError
from wearlife.results import CaseResult, write_results

LOCK_FILE = ".wearlife.lock"
SUMMARY_FILE = "summary.json"
#: Files an older wearlife output folder (no ``output`` table; a summary with
#: ``wearlife_version`` or a sweep's states) may hold, cleared by ``overwrite``.
LEGACY_PATTERNS = ("summary.json", "*.nc", "*.png", "scatter.csv", "states/*.json")
_BOOKKEEPING = {LOCK_FILE}
#: Commands whose folders hold per-state files that ``resume`` keeps (a sweep, a design study).
RESUMABLE = ("sweep", "study")
#: A file name wearlife writes (datasets, figures, summaries, state records, the scatter).
_FILE_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]*\.(json|nc|png|csv)")
#: A sub-folder name wearlife writes (a sweep's ``states``).
_FOLDER_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_-]*")


@dataclass
class OutputFolder:
    """A claimed output folder (see :func:`claim_output`)."""

    path: Path
    command: str
    kind: str | None
    overwrite: bool
    folders: tuple[str, ...] = ()
    created: Path | None = None
    written: set[str] = field(default_factory=set)
    previous: dict | None = None

    def replace_contents(self) -> None:
        """With ``overwrite``: remove every file an earlier wearlife command wrote here."""
        if not self.overwrite:
            return
        names: set[str] = set()
        folders = {"states", *self.folders}
        if self.previous is not None:
            names |= set(self.previous.get("files", []))
            folders |= set(self.previous.get("folders", []))
        elif _written_by_wearlife(self.path):
            for pattern in LEGACY_PATTERNS:
                names |= {str(p.relative_to(self.path)) for p in self.path.glob(pattern)}
        else:
            folders = set()  # files of somebody else: only those this command writes change
        for folder in folders:
            if not (self.path / folder).is_symlink():
                names |= {
                    str(p.relative_to(self.path)) for p in (self.path / folder).glob("*.json")
                }
        root = self.path.resolve()
        for name in sorted(names - self.written):
            target = self.path / name
            if _inside(target, root) and (target.is_symlink() or target.is_file()):
                target.unlink()  # a link itself, never what it points to
        for folder in folders:
            if _inside(self.path / folder / "x", root):
                _remove_if_empty(self.path / folder)
        self.previous = None

    @property
    def previous_files(self) -> set[str]:
        """Files the folder's earlier summary lists (a resumed sweep), kept on failure."""
        return set(self.previous.get("files", [])) if self.previous else set()

    def record(self, paths: Iterable[Path]) -> None:
        """Note files written outside :meth:`write` (removed again if the command fails)."""
        for p in paths:
            self.written.add(str(Path(p).resolve().relative_to(self.path.resolve())))

    def write(self, result: CaseResult, extra: Iterable[Path] = ()) -> list[Path]:
        """Write ``result`` here; its summary lists every file the command wrote (``output``)."""
        self.record(extra)
        files = [f"{s}.nc" for s in result.datasets] + [f"{s}.png" for s in result.figures]
        files = sorted({*self.written, *files, SUMMARY_FILE})
        if self.previous is not None:  # a resumed sweep keeps the files listed before
            files = sorted({*files, *self.previous.get("files", [])})
        output = {"command": self.command, "kind": self.kind, "files": files}
        output["folders"] = list(self.folders)
        full = replace(result, summary={**result.summary, "output": output})
        self.written |= set(files) - {s for s in files if s in self.previous_files}
        written = write_results(full, self.path)
        self.record(written)
        return written


def _inside(target: Path, root: Path) -> bool:
    """Whether ``target``'s folder is ``root`` or a real (not linked) sub-folder of it."""
    parent = target.parent
    while parent != root and parent.resolve() != root:
        if parent.is_symlink() or parent == parent.parent:
            return False
        parent = parent.parent
    return True


def check_manifest(folder: Path, manifest: dict) -> None:
    """Refuse a manifest that names anything but files wearlife writes inside ``folder``.

    Raises
    ------
    InputError
        An entry of ``output.files`` or ``output.folders`` that is not a string, is absolute,
        holds ``..``, is not a name wearlife writes (``*.json``, ``*.nc``, ``*.png``,
        ``*.csv``, in the folder or one plain sub-folder), or lies behind a symbolic link.
    """
    where = f"{folder / SUMMARY_FILE} output"
    allowed = (
        "must name files wearlife writes inside the folder (NAME.json/.nc/.png/.csv or "
        "FOLDER/NAME.json; no '..', no absolute path, no link); refusing to replace it"
    )
    folders = manifest.get("folders", [])
    files = manifest.get("files", [])
    if not isinstance(folders, list):
        raise InputError(f"{where}.folders", folders, allowed)
    if not isinstance(files, list):
        raise InputError(f"{where}.files", files, allowed)
    for entry in folders:
        if not (isinstance(entry, str) and _FOLDER_NAME.fullmatch(entry)):
            raise InputError(f"{where}.folders", entry, allowed)
        if (folder / entry).is_symlink():
            raise InputError(f"{where}.folders", entry, allowed)
    for entry in files:
        parts = entry.split("/") if isinstance(entry, str) else []
        if not (
            1 <= len(parts) <= 2
            and _FILE_NAME.fullmatch(parts[-1])
            and all(_FOLDER_NAME.fullmatch(p) for p in parts[:-1])
        ):
            raise InputError(f"{where}.files", entry, allowed)
        if len(parts) == 2 and (folder / parts[0]).is_symlink():
            raise InputError(f"{where}.files", entry, allowed)


def check_not_input(out: Path, inputs: Iterable[Path]) -> None:
    """Refuse an output folder that is, or contains, one of the command's inputs."""
    root = out.resolve()
    for given in inputs:
        path = Path(given).resolve()
        if path == root or root in path.parents:
            raise InputError(
                "--output",
                str(out),
                f"is or contains the input {given}; choose a folder apart from the inputs",
            )


def _written_by_wearlife(folder: Path) -> bool:
    """Whether ``folder`` holds an older wearlife output: its summary or a sweep's states."""
    try:
        summary = json.loads((folder / SUMMARY_FILE).read_text(encoding="utf-8-sig"))
        if isinstance(summary, dict) and "wearlife_version" in summary:
            return True
    except (OSError, ValueError):
        pass
    for state in (folder / "states").glob("*.json"):
        try:
            record = json.loads(state.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            continue
        return isinstance(record, dict) and "fingerprint" in record
    return False


def read_manifest(folder: Path) -> dict | None:
    """The ``output`` table of the folder's ``summary.json`` (what wearlife wrote), or None."""
    try:
        data = json.loads((folder / SUMMARY_FILE).read_text(encoding="utf-8-sig"))
    except (OSError, ValueError):
        return None
    output = data.get("output") if isinstance(data, dict) else None
    return output if isinstance(output, dict) else None


@contextmanager
def claim_output(
    path: str | Path,
    *,
    command: str,
    kind: str | None = None,
    overwrite: bool = False,
    resume: bool = False,
    folders: tuple[str, ...] = (),
    inputs: Iterable[Path] = (),
) -> Iterator[OutputFolder]:
    """Claim ``path`` as the output folder of ``command`` for the duration of the block.

    Parameters
    ----------
    path : str or pathlib.Path
        The folder (``--output``).
    command : str
        The wearlife command writing it (``run``, ``sweep``, ...), stored in the manifest.
    kind : str, optional
        Case kind, stored in the manifest; ``resume`` needs the same kind.
    overwrite : bool
        Accept a non-empty folder; :meth:`OutputFolder.replace_contents` then removes the files
        an earlier command wrote.
    resume : bool
        Accept a folder holding a sweep (a study) of the same case kind (``command`` in
        :data:`RESUMABLE`).
    folders : tuple of str
        Sub-folders whose ``*.json`` files the command writes itself (a sweep's ``states``);
        they are kept when the command fails.
    inputs : iterable of pathlib.Path
        Files and folders the command reads; an output that is or contains one is refused.

    Raises
    ------
    InputError
        The folder cannot be used: named by ``--output`` with the reason.
    """
    out = Path(path)
    _check_usable(out)
    check_not_input(out, inputs)
    created = None if out.exists() else _make_folder(out)
    try:
        lock = _lock(out)
    except BaseException:
        _discard(created)
        raise
    claimed = None
    try:
        manifest = read_manifest(out)
        if manifest is not None and (overwrite or resume):
            check_manifest(out, manifest)
        _check_contents(out, manifest, command, kind, overwrite=overwrite, resume=resume)
        _remove_temporaries(out, folders)
        claimed = OutputFolder(
            out,
            command,
            kind,
            overwrite,
            folders=folders,
            created=created,
            previous=manifest if resume or overwrite else None,
        )
        yield claimed
        interrupts.raise_pending()  # a signal that compiled code swallowed still fails the command
    except BaseException:
        _clean_after_failure(out, claimed, folders, created)
        _unlock(out, lock)
        _discard(created if not _has_results(out, folders) else None)
        raise
    _unlock(out, lock)


def _check_usable(out: Path) -> None:
    if out.is_symlink() and not out.exists():
        raise InputError("--output", str(out), "is a dangling symbolic link")
    if out.exists() and not out.is_dir():
        raise InputError("--output", str(out), "exists and is not a folder")
    ancestor = out
    while not ancestor.exists():
        ancestor = ancestor.parent
    if not ancestor.is_dir():
        raise InputError("--output", str(out), f"cannot be created: {ancestor} is not a folder")


def _make_folder(out: Path) -> Path | None:
    """Create ``out`` (and missing parents); return the topmost folder created, if any."""
    top = out
    while not top.parent.exists():
        top = top.parent
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        out.mkdir()
    except FileExistsError:
        return None if top == out else top  # created meanwhile by another process
    except OSError as exc:
        raise InputError(
            "--output", str(out), f"cannot be created ({exc.strerror or exc})"
        ) from None
    return top


def _lock(out: Path) -> int:
    target = out / LOCK_FILE
    for _ in range(5):
        try:
            fd = os.open(target, os.O_CREAT | os.O_RDWR, 0o644)
        except OSError as exc:
            raise InputError(
                "--output", str(out), f"cannot be written ({exc.strerror or exc})"
            ) from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(fd)
            raise InputError(
                "--output",
                str(out),
                "is being written by another wearlife process; wait for it or choose another "
                "folder",
            ) from None
        try:
            same = os.fstat(fd).st_ino == os.stat(target).st_ino
        except FileNotFoundError:
            same = False
        if same:  # the file was not removed by its previous holder meanwhile
            os.ftruncate(fd, 0)
            os.write(fd, f"{os.getpid()}\n".encode())
            return fd
        os.close(fd)
    raise InputError("--output", str(out), "could not be locked; try again")


def _unlock(out: Path, fd: int) -> None:
    (out / LOCK_FILE).unlink(missing_ok=True)
    os.close(fd)


def _check_contents(
    out: Path,
    manifest: dict | None,
    command: str,
    kind: str | None,
    *,
    overwrite: bool,
    resume: bool,
) -> None:
    entries = [p for p in out.iterdir() if p.name not in _BOOKKEEPING and not _is_temporary(p)]
    if resume:
        if command not in RESUMABLE:
            raise InputError("--resume", str(out), "only a sweep or a study can resume")
        if manifest is not None:
            if manifest.get("command") != command or manifest.get("kind") != kind:
                raise InputError(
                    "--resume",
                    str(out),
                    f"the folder holds a {manifest.get('kind')} {manifest.get('command')}, "
                    f"not a {command} of a {kind} case",
                )
        elif entries and not (out / "scatter.csv").is_file():
            raise InputError("--resume", str(out), f"the folder holds no {command} to resume")
        return
    if entries and not overwrite:
        raise InputError("--output", str(out), "folder is not empty; pass --overwrite to replace")


def _is_temporary(p: Path) -> bool:
    return p.name.startswith(".") and p.name.endswith(".tmp")


def _remove_temporaries(out: Path, folders: tuple[str, ...]) -> None:
    for folder in (out, *(out / f for f in (*folders, "states"))):
        for stale in folder.glob(".*.tmp"):
            stale.unlink(missing_ok=True)


def _has_results(out: Path, folders: tuple[str, ...]) -> bool:
    return any(any((out / f).glob("*.json")) for f in folders)


def _clean_after_failure(
    out: Path, claimed: OutputFolder | None, folders: tuple[str, ...], created: Path | None
) -> None:
    """Remove what this command wrote (a sweep's finished states excepted) and temporaries."""
    _remove_temporaries(out, folders)
    if claimed is None:
        return
    keep = _has_results(out, folders)
    for name in claimed.written:
        if not (keep and name == "scatter.csv"):
            (out / name).unlink(missing_ok=True)
    if not keep:
        for folder in folders:
            _remove_if_empty(out / folder)


def _remove_if_empty(folder: Path) -> None:
    if folder.is_dir() and not any(folder.iterdir()):
        folder.rmdir()


def _discard(created: Path | None) -> None:
    """Remove the folders this command created (only when nothing else was put in them)."""
    if created is None or not created.is_dir():
        return
    leftovers = [p for p in created.rglob("*") if p.is_file() and p.name not in _BOOKKEEPING]
    if not leftovers:
        shutil.rmtree(created, ignore_errors=True)
