"""``wearlife report``: one self-contained HTML page for a run, sweep or reliability folder.

The command's body imports the page builder, so ``wearlife report --help`` loads none of the
numerical stack.
"""

from __future__ import annotations

from pathlib import Path

import typer

from wearlife.cli.app import app, console
from wearlife.errors import InputError


@app.command()
def report(
    folder: Path = typer.Argument(
        ..., metavar="DIR", help="Folder of a run, sweep or reliability."
    ),
    output: Path = typer.Option(
        Path("report.html"), "--output", "-o", help="HTML file to write (self-contained)."
    ),
    overwrite: bool = typer.Option(False, "--overwrite", help="Replace an existing file."),
) -> None:
    """Write one HTML page: summary tables, figures, energy budget and the PTO bond graph."""
    from wearlife.report.page import build_report
    from wearlife.results import atomic_write_text

    if output.is_dir():
        raise InputError("--output", str(output), "is a folder; name an .html file")
    if not output.absolute().parent.is_dir():
        raise InputError("--output", str(output), "its folder does not exist")
    if _inside(output, folder) and output.suffix.lower() != ".html":
        raise InputError(
            "--output",
            str(output),
            f"lies in the folder {folder} the page reads and is not an .html file; "
            "name an .html file",
        )
    if output.exists() and not overwrite:
        raise InputError("--output", str(output), "file exists; pass --overwrite to replace")
    page = build_report(folder)
    atomic_write_text(output, page)
    console.print(f"[green]wrote {output} ({len(page) / 1e6:.2f} MB)[/green]")


def _inside(path: Path, folder: Path) -> bool:
    """Whether ``path`` lies in ``folder`` or below it (links resolved)."""
    return folder.resolve() in path.resolve().parents
