"""The files a validated case reads, and digests of their content.

A case names its files by strings (``[buoy] hydrodynamics``, ``[[bodies]] hydrodynamics``,
``[record] path``, ``[long_term] scatter``, the Diesel pressure traces); after
:func:`wearlife.config.parse_case` they are absolute or relative to the case's folder. Every
string of the case that names an existing regular file is an input: an output folder must not
hold one, and a sweep's resume fingerprint covers each one's SHA-256, so a changed BEM file or
record is computed again rather than resumed.
"""

from __future__ import annotations

import hashlib
from collections.abc import Iterator
from pathlib import Path

from pydantic import BaseModel

#: (path, size, mtime_ns) -> SHA-256 hex digest of the content, so that a sweep of many
#: states hashes each file once.
_DIGESTS: dict[tuple[str, int, int], str] = {}


def input_files(config: BaseModel, folder: Path | None = None) -> list[Path]:
    """Absolute paths of the existing files named by the strings of ``config``.

    Parameters
    ----------
    config : pydantic.BaseModel
        A validated case.
    folder : pathlib.Path, optional
        The case file's folder, against which relative names resolve; without it only
        absolute names count.
    """
    return _named_files(config.model_dump(mode="json"), folder)


def input_digests(data: dict) -> dict[str, str]:
    """``{path: SHA-256}`` of every existing file named by an absolute path in ``data``.

    ``data`` is a case as ``model_dump(mode="json")`` gives it (or a part of one).
    """
    return {str(p): content_digest(p) for p in _named_files(data, None)}


def _named_files(data: object, folder: Path | None) -> list[Path]:
    found: set[Path] = set()
    for text in _strings(data):
        if not text or len(text) > 4096 or "\0" in text:
            continue
        candidate = Path(text).expanduser()
        if not candidate.is_absolute():
            if folder is None:
                continue
            candidate = folder / candidate
        try:
            if candidate.is_file():
                found.add(candidate.resolve())
        except OSError:
            continue
    return sorted(found)


def content_digest(path: Path) -> str:
    """SHA-256 of the content of ``path`` (cached while its size and mtime stay the same)."""
    stat = path.stat()
    key = (str(path), stat.st_size, stat.st_mtime_ns)
    digest = _DIGESTS.get(key)
    if digest is None:
        h = hashlib.sha256()
        with path.open("rb") as fh:
            for block in iter(lambda: fh.read(1 << 20), b""):
                h.update(block)
        digest = _DIGESTS[key] = h.hexdigest()
    return digest


def _strings(data: object) -> Iterator[str]:
    if isinstance(data, str):
        yield data
    elif isinstance(data, dict):
        for value in data.values():
            yield from _strings(value)
    elif isinstance(data, list | tuple):
        for value in data:
            yield from _strings(value)
