"""``wearlife hydro sphere|import``: heave coefficients, K(t) and the radiation state-space fit."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import typer

from wearlife.cli import diagnostics
from wearlife.cli.app import Typer, app, console
from wearlife.constants import RHO_SEAWATER
from wearlife.errors import InputError, check_positive, check_range

if TYPE_CHECKING:
    from wearlife.hydro.coefficients import HeaveCoefficients
    from wearlife.hydro.state_space import RadiationStateSpace
    from wearlife.outdir import OutputFolder

#: ``--order``'s word for the lowest order within the fit limits (the fit's ``AUTO``)
AUTO = "auto"

hydro_app = Typer(help="Buoy hydrodynamic coefficients (SI units).", no_args_is_help=True)
app.add_typer(hydro_app, name="hydro")


@hydro_app.command()
def sphere(
    radius: float = typer.Option(..., "--radius", help="Sphere radius r [m], in [0.1, 100]."),
    draft: float | None = typer.Option(
        None,
        "--draft",
        help="Draft [m]; default r (hemisphere, shipped table). Other drafts need the "
        "'hydro' extra (live capytaine).",
    ),
    order: int = typer.Option(5, "--order", help="State-space radiation order (2-10)."),
    output: Path = typer.Option(..., "--output", "-o", help="Output folder for the results."),
    overwrite: bool = typer.Option(False, "--overwrite", help="Replace a non-empty folder."),
) -> None:
    """Write heave A(omega), B(omega), F(omega), K(t) and the state-space fit (NetCDF + PNG)."""
    from wearlife.outdir import claim_output

    radius = check_range("--radius", radius, 0.1, 100.0, "m")
    with claim_output(output, command="hydro sphere", overwrite=overwrite) as folder:
        written = _sphere(radius, draft, order, folder)
    console.print(f"[green]wrote {len(written)} files to {folder.path}[/green]")


def _sphere(radius: float, draft: float | None, order: int, folder: OutputFolder) -> list[Path]:
    import numpy as np

    from wearlife.hydro import bem
    from wearlife.hydro.coefficients import hemisphere

    if draft is None or abs(draft - radius) <= 1e-9 * radius:
        coeffs = hemisphere(radius)
    else:
        draft = check_positive("--draft", draft, "m")
        if draft > 2 * radius:
            raise InputError("--draft", draft, f"must be <= 2 radius = {2 * radius:g} m")
        table = hemisphere(radius)
        zc = radius - draft
        diagnostics.adopt_logger("capytaine")  # its repeated mesh warnings: once, then a count
        coeffs = bem.heave_coefficients(
            bem.truncated_sphere(radius, draft),
            table.omega[::2],
            waterplane_area=np.pi * max(radius**2 - zc**2, 0.0),
        )
    head = {"sphere": {"radius": radius, "draft": radius if draft is None else draft}}
    return _write(coeffs, order, head, folder)


def _write(
    coeffs: HeaveCoefficients,
    order: int,
    head: dict,
    folder: OutputFolder,
    rad: RadiationStateSpace | None = None,
) -> list[Path]:
    """Fit the radiation state space and write coefficients, K(t), the fit and figures.

    ``rad`` is the fit when already made (a BEM file's, :func:`wearlife.hydro.buoy.file_fit`);
    else the whole table is fitted with ``order`` states.
    """
    from wearlife.hydro.report import hydro_datasets
    from wearlife.hydro.state_space import fit_radiation_state_space
    from wearlife.plots import wec as plots_wec
    from wearlife.results import CaseResult, annotate

    if rad is None:
        if not (isinstance(order, int) and 2 <= order <= 10):
            raise InputError("--order", order, "must be an integer in [2, 10]")
        rad = fit_radiation_state_space(coeffs, order)
    data = {k: annotate(v) for k, v in hydro_datasets(coeffs, rad).items()}
    errors = {"frequency": rad.frequency_error, "time": rad.time_error}
    summary = {
        **head,
        "source": coeffs.source,
        "added_mass_inf": coeffs.added_mass_inf,
        "stiffness": coeffs.stiffness,
        "radiation": {
            "order": rad.order,
            "frequency_error": rad.frequency_error,
            "time_error": rad.time_error,
            "a": rad.a.tolist(),
            "b": rad.b.tolist(),
            "c": rad.c.tolist(),
            "d": rad.d,
        },
    }
    result = CaseResult(
        summary=summary,
        datasets=data,
        figures={
            "coefficients": lambda: plots_wec.coefficients(data["coefficients"]),
            "retardation": lambda: plots_wec.retardation(data["retardation"], errors),
            "state_space_fit": lambda: plots_wec.state_space_fit(data["coefficients"], errors),
        },
    )
    folder.replace_contents()
    written = folder.write(result)
    console.print(
        f"A_inf = {coeffs.added_mass_inf:.4g} kg, C = {coeffs.stiffness:.4g} N/m; "
        f"state-space order {rad.order}: frequency error {rad.frequency_error:.2%}, "
        f"time error {rad.time_error:.2%}",
        highlight=False,
    )
    return written


#: frequencies of a live ``--mesh`` solve: MESH_POINTS from MESH_OMEGA_MIN to MESH_OMEGA_MAX [rad/s]
MESH_OMEGA_MIN, MESH_OMEGA_MAX, MESH_POINTS = 0.05, 4.0, 80


@hydro_app.command("import")
def import_file(
    path: Path | None = typer.Argument(
        None, help="BEM file: capytaine .nc or WAMIT .out (or give --mesh)."
    ),
    output: Path = typer.Option(..., "--output", "-o", help="Output folder for the results."),
    body: str | None = typer.Option(None, "--body", help="Body of a multi-body file."),
    dof: str = typer.Option("Heave", "--dof", help="Mode or full DOF name (body__Mode)."),
    rho: float | None = typer.Option(
        None, "--rho", help="Water density [kg/m^3]; WAMIT default 1025, capytaine the file's."
    ),
    order: str = typer.Option(
        AUTO,
        "--order",
        help="State-space radiation order (2-10), or 'auto': the lowest within 3 % "
        "(frequency) and 5 % (time) error.",
    ),
    omega_max: float | None = typer.Option(
        None,
        "--omega-max",
        help="Highest frequency of the fit [rad/s]; default where B falls below 1 % of its peak.",
    ),
    accept_poor_fit: bool = typer.Option(
        False, "--accept-poor-fit", help="Write the fit even above 10 % / 20 % error."
    ),
    mesh: Path | None = typer.Option(
        None, "--mesh", help="Mesh file for a live capytaine heave solve (needs the hydro extra)."
    ),
    overwrite: bool = typer.Option(False, "--overwrite", help="Replace a non-empty folder."),
) -> None:
    """Write A(omega), B(omega), F(omega), K(t) and the state-space fit of one DOF of a file."""
    from wearlife.hydro.buoy import file_fit
    from wearlife.hydro.dataset import MODES, bodies, resolve_dof
    from wearlife.hydro.dataset import heave_coefficients as dataset_heave_coefficients
    from wearlife.hydro.fit_quality import check_fits
    from wearlife.hydro.load import load_hydrodynamics
    from wearlife.outdir import claim_output

    if (path is None) == (mesh is None):
        raise InputError("FILE", path, "give exactly one of a BEM file or --mesh")
    fit_order = _order(order)
    if omega_max is not None:
        check_positive("--omega-max", omega_max, "rad/s")
    if mesh is not None:
        coeffs = _live_mesh(mesh, rho)
        head = {"mesh": str(mesh)}
    else:
        ds = load_hydrodynamics(path, body=body, rho=rho)
        if body is None and len(bodies(ds)) > 1 and dof in MODES:
            raise InputError("--body", None, f"{path.name} holds several: {', '.join(bodies(ds))}")
        coeffs = dataset_heave_coefficients(ds, dof)
        head = {"file": str(path), "body": body, "dof": resolve_dof(ds, dof)}
    rad = file_fit(coeffs, fit_order, omega_max)
    check_fits([(coeffs.source or "fit", rad)], accept=accept_poor_fit, field="--accept-poor-fit")
    inputs = [p for p in (path, mesh) if p is not None]
    with claim_output(output, command="hydro import", overwrite=overwrite, inputs=inputs) as folder:
        written = _write(coeffs, rad.order, head, folder, rad)
    console.print(f"[green]wrote {len(written)} files to {folder.path}[/green]")


def _order(text: str) -> int | str:
    """``--order``: ``"auto"`` (the fit's own word for it) or an integer in [2, 10]."""
    from wearlife.hydro import state_space

    if text == AUTO:
        return state_space.AUTO
    try:
        value = int(text)
    except ValueError:
        value = None
    if value is None or not 2 <= value <= 10:
        raise InputError("--order", text, "must be 'auto' or an integer in [2, 10]")
    return value


def _live_mesh(mesh: Path, rho: float | None) -> HeaveCoefficients:
    """Heave coefficients of the body of ``mesh`` by capytaine at ``MESH_OMEGA``.

    The mesh is cut at the still-water plane; C = rho g S from its waterplane area S; no lid
    (irregular frequencies are not removed, unlike the shipped table).
    """
    import numpy as np

    from wearlife.hydro import bem

    try:
        import capytaine as cpt
    except ImportError:
        raise InputError(
            "--mesh", str(mesh), 'live BEM needs the hydro extra: pip install "wearlife[hydro]"'
        ) from None
    if not mesh.is_file():
        raise InputError("--mesh", str(mesh), "file not found")
    rho = RHO_SEAWATER if rho is None else check_positive("--rho", rho, "kg/m^3")
    hull = cpt.load_mesh(str(mesh)).immersed_part()
    floating = cpt.FloatingBody(mesh=hull, dofs=cpt.rigid_body_dofs(only=["Heave"]))
    area = abs(float(hull.waterplane_area))
    omega = np.linspace(MESH_OMEGA_MIN, MESH_OMEGA_MAX, MESH_POINTS)
    return bem.heave_coefficients(floating, omega, waterplane_area=area, rho=rho)
