"""Files a case names: a path relative to the case file, an absolute path, or a bundled file.

``wearlife:NAME`` names a file shipped with wearlife (``src/wearlife/data/NAME``: the RM3
WAMIT output, the example motion record, the North Sea joint model ...), so a case that uses
one runs from any folder, also when it is copied out of the repository.
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path

from wearlife.errors import InputError

#: Prefix of a bundled file's name in a case file.
BUNDLED = "wearlife:"


def bundled_folder() -> Path:
    """The folder of the files shipped with wearlife."""
    return Path(str(files("wearlife") / "data"))


def bundled_names() -> list[str]:
    """Names of the bundled files, as a case writes them after ``wearlife:``."""
    return sorted(p.name for p in bundled_folder().iterdir() if p.is_file())


def case_file_path(value: str, folder: Path, field: str) -> Path:
    """Absolute path of the file ``value`` that field ``field`` of a case in ``folder`` names.

    Raises
    ------
    InputError
        For ``wearlife:NAME`` where no bundled file is called ``NAME``.
    """
    if value.startswith(BUNDLED):
        name = value[len(BUNDLED) :]
        if name not in bundled_names():
            raise InputError(
                field, value, "no bundled file of that name; bundled: " + ", ".join(bundled_names())
            )
        return bundled_folder() / name
    path = Path(value).expanduser()
    return path if path.is_absolute() else (folder / path).resolve()
