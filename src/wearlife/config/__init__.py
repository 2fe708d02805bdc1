"""Case files: TOML validated by pydantic schemas, one schema per case kind.

``load_case(path)`` reads a TOML file, picks the schema named by ``[case] kind`` and returns a
:class:`LoadedCase`. Any problem (unreadable file, bad TOML, unknown kind, missing or unknown
key, wrong type, value out of range) raises :class:`wearlife.errors.InputError` whose message
names the field path, the value and what is allowed.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from pathlib import Path

from pydantic import BaseModel, ValidationError

from wearlife.config import diesel, guards, linear_buoy, record, wec, wec_bodies, wec_linear
from wearlife.config.base import CaseMeta, Model, to_input_error
from wearlife.config.inputs import input_files
from wearlife.config.paths import case_file_path
from wearlife.errors import InputError

#: The table of a design study in a case file, not part of the case itself.
STUDY_TABLE = "study"

#: Case kind -> schema. A new case kind adds one entry here.
SCHEMAS: dict[str, type[BaseModel]] = {
    record.KIND: record.RecordCase,
    diesel.KIND: diesel.DieselCase,
    wec.KIND: wec.WecCase,
    wec_linear.KIND: wec_linear.WecLinearCase,
    wec_bodies.KIND: wec_bodies.WecBodiesCase,
    linear_buoy.KIND: linear_buoy.LinearBuoyCase,
}


@dataclass(frozen=True)
class LoadedCase:
    """A validated case and the file it came from (relative paths resolve against its folder)."""

    kind: str
    config: BaseModel
    path: Path

    def resolve(self, relative: str, field: str = "path") -> Path:
        """Absolute path of a file named in the case (relative to its folder, or ``wearlife:``)."""
        return case_file_path(relative, self.path.parent, field)


def case_inputs(loaded: LoadedCase) -> list[Path]:
    """The case file and every file it reads (an output folder must hold none of them)."""
    return [loaded.path, *input_files(loaded.config, loaded.path.parent)]


def parse_case(data: dict, path: Path) -> LoadedCase:
    """Validate an already-parsed case table (see :func:`load_case`).

    A ``[study]`` table (a design study, read by ``wearlife study``,
    :mod:`wearlife.study.spec`) is not part of the case and is left out here.
    """
    data = {k: v for k, v in data.items() if k != STUDY_TABLE}
    meta = data.get("case")
    if not isinstance(meta, dict):
        raise InputError("case", meta, "missing table [case] with kind = " + _kinds())
    kind = meta.get("kind")
    if kind not in SCHEMAS:
        raise InputError("case.kind", kind, "must be one of " + _kinds())
    schema = SCHEMAS[kind]
    try:
        config = schema.model_validate(data)
    except ValidationError as exc:
        raise to_input_error(exc, schema) from None
    if hasattr(config, "resolve_paths"):  # file paths in the case are relative to it
        config = config.resolve_paths(path.resolve().parent)
    guards.check_case(kind, config)
    return LoadedCase(kind=kind, config=config, path=path.resolve())


def load_case(path: str | Path) -> LoadedCase:
    """Read and validate a TOML case file."""
    return parse_case(read_case_file(path), Path(path))


def read_case_file(path: str | Path) -> dict:
    """The tables of a TOML case file, not yet validated (InputError naming ``CASE``)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")  # a UTF-8 byte-order mark is tolerated
    except FileNotFoundError:
        raise InputError("CASE", str(path), "file not found") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError("CASE", str(path), f"cannot be read ({exc.__class__.__name__})") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise InputError("CASE", str(path), f"is not valid TOML ({exc})") from None
    except RecursionError:
        raise InputError("CASE", str(path), "is nested too deeply to be a case file") from None
    return data


def _kinds() -> str:
    return ", ".join(repr(k) for k in SCHEMAS)


__all__ = [
    "SCHEMAS",
    "STUDY_TABLE",
    "CaseMeta",
    "LoadedCase",
    "Model",
    "load_case",
    "parse_case",
    "read_case_file",
]
