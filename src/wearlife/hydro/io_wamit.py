r"""Reader of WAMIT ``.out`` files (the FORCE output: added mass, damping, exciting forces).

WAMIT reports coefficients non-dimensional (WAMIT User Manual, sec. 4, "Definitions of
output quantities"), with length scale L (``ULEN``, 1 in most files) and k the number of
rotational indices among (i, j):

.. math:: A_{ij} = \rho L^{3+k}\bar A_{ij},\quad B_{ij} = \rho\omega L^{3+k}\bar B_{ij},\quad
          X_i = \rho g L^{2+k}\bar X_i,\quad C_{ij} = \rho g L^{2+k}\bar C_{ij}.

``A(I,J)`` is the force in mode I due to motion in mode J, i.e. entry
[radiating = J, influenced = I] of the dataset. Blocks read:

* "Wave period = infinite" (omega = 0) -> ``added_mass_zero``;
* "Wave period = zero" (omega = inf) -> ``added_mass_inf``;
* each "Wave period (sec) = T" -> A, B at omega = 2 pi / T, and the "DIFFRACTION EXCITING
  FORCES" (else "HASKIND") for every wave heading: X = Mod exp(i Pha), Pha in degrees.
  WAMIT's time convention is exp(+i omega t), wearlife's: no conversion. WAMIT prints the
  phase rounded to whole degrees in these files (phase resolution 1 deg).

The body parameters give each body's volume V (mass rho V, the displaced mass) and the
hydrostatic restoring C(3..5, 3..6) (filled symmetric), and the radii of gyration r_g
(rotational inertia rho V r_g^2, zero where the file gives 0). Bodies are named by their
geometry file's stem (``float.gdf`` -> ``float``). Entries WAMIT omits are zero.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import xarray as xr

from wearlife.constants import RHO_SEAWATER
from wearlife.errors import InputError, check_positive
from wearlife.hydro.dataset import MODES, build_dataset, dof_name

CODE = "WAMIT"
_NUM = r"(?:[-+]?\d*\.?\d+(?:[EeDd][-+]?\d+)?|[-+]?NaN|[-+]?Infinity)"
_PERIOD = re.compile(r"Wave period \(sec\) =\s*(" + _NUM + ")")
_HEADING = re.compile(r"Wave Heading \(deg\) :\s*(" + _NUM + ")")
_ROW = re.compile(r"^\s*(\d+)\s+(\d+)\s+(" + _NUM + r")(?:\s+(" + _NUM + r"))?\s*$")
_FORCE_ROW = re.compile(r"^\s*(\d+)\s+(" + _NUM + r")\s+(" + _NUM + r")\s*$")
_SECTION = re.compile(r"[A-Z]{4,}")
_GDF_MANY = re.compile(r"N=\s*(\d+)\s+(\S+?)\.gdf", re.IGNORECASE)
_GDF_ONE = re.compile(r"Input from Geometric Data File:\s+(\S+?)\.gdf", re.IGNORECASE)


def _float(text: str) -> float:
    return float(text.replace("D", "E").replace("d", "e"))


def _rotations(i: int, j: int | None = None) -> int:
    """Number of rotational modes among the (1-based) indices."""
    return sum(1 for k in (i, j) if k is not None and (k - 1) % 6 >= 3)


class _Parse:
    """Line-by-line state of the ``.out`` parser."""

    def __init__(self, lines: list[str], field: str) -> None:
        self.lines = lines
        self.field = field
        self.gravity: float | None = None
        self.length = 1.0
        self.depth = math.inf
        self.volumes: list[float] = []
        self.restoring: list[dict[tuple[int, int], float]] = []
        self.gyration: list[list[float]] = []
        self.names: dict[int, str] = {}
        self.single_name: str | None = None
        self.periods: list[float] = []
        self.a: list[dict] = []
        self.b: list[dict] = []
        self.diffraction: list[dict] = []
        self.haskind: list[dict] = []
        self.a_zero: dict = {}
        self.a_inf: dict = {}

    def malformed(self, n: int) -> InputError:
        """The error of line ``n`` (0-based) that lacks a number or holds a non-number."""
        text = self.lines[n].strip() if n < len(self.lines) else "(end of file)"
        return InputError(
            self.field,
            text,
            f"line {n + 1} is malformed or truncated (a number is missing or not a number)",
        )

    def header(self) -> None:
        for n, line in enumerate(self.lines):
            try:
                self._header_line(n, line)
            except (IndexError, ValueError):
                raise self.malformed(n) from None

    def _header_line(self, n: int, line: str) -> None:
        if m := _GDF_MANY.search(line):
            self.names.setdefault(int(m.group(1)), m.group(2))
        elif m := _GDF_ONE.search(line):
            self.single_name = Path(m.group(1)).name
        if line.strip().startswith("Gravity:"):
            parts = line.split()
            self.gravity = _float(parts[1])
            if "Length scale:" in line:
                self.length = _float(line.split("Length scale:")[1].split()[0])
        elif line.strip().startswith("Water depth:"):
            value = line.split(":", 1)[1].split()[0]
            self.depth = math.inf if value.lower().startswith("infinite") else _float(value)
        elif "Volumes (VOLX,VOLY,VOLZ):" in line:
            self.volumes.append(_float(line.split(":")[1].split()[2]))
            self.restoring.append({})
        elif line.strip().startswith("C(") and self.restoring:
            head, values = line.split(":", 1)
            keys = re.findall(r"C\((\d),(\d)\)", head)
            for (i, j), v in zip(keys, values.split(), strict=False):
                self.restoring[-1][(int(i), int(j))] = _float(v)
        elif "Radii of gyration:" in line:
            if n + 2 >= len(self.lines):
                raise self.malformed(len(self.lines))
            rows = [line.split(":", 1)[1], self.lines[n + 1], self.lines[n + 2]]
            self.gyration.append([_float(r.split()[k]) for k, r in enumerate(rows)])

    def blocks(self) -> None:
        current = None  # dict of the frequency block being read
        section = None
        heading = None
        for n, line in enumerate(self.lines):
            try:
                current, section, heading = self._block_line(line, current, section, heading)
            except (IndexError, ValueError):
                raise self.malformed(n) from None

    def _block_line(
        self, line: str, current: dict | None, section: str | None, heading: float | None
    ) -> tuple[dict | None, str | None, float | None]:
        """Read one line of the frequency blocks; the parser state after it."""
        text = line.strip()
        if text.startswith("*****"):
            return None, None, heading
        if text.startswith("Wave period = infinite"):
            return {"kind": "zero"}, section, heading
        if text.startswith("Wave period = zero"):
            return {"kind": "inf"}, section, heading
        if m := _PERIOD.search(line):
            self.periods.append(_float(m.group(1)))
            for store in (self.a, self.b, self.diffraction, self.haskind):
                store.append({})
            return {"kind": "period"}, section, heading
        if current is None:
            return current, section, heading
        if "ADDED-MASS" in text:
            return current, "radiation", heading
        if "DIFFRACTION EXCITING" in text:
            return current, "diffraction", heading
        if "HASKIND EXCITING" in text:
            return current, "haskind", heading
        if text.isupper() and _SECTION.search(text):  # any other section (RAOs, drift)
            return current, None, heading
        if m := _HEADING.search(line):
            return current, section, _float(m.group(1))
        if section == "radiation" and (m := _ROW.match(line)):
            i, j = int(m.group(1)), int(m.group(2))
            if current["kind"] == "zero":
                self.a_zero[(i, j)] = _float(m.group(3))
            elif current["kind"] == "inf":
                self.a_inf[(i, j)] = _float(m.group(3))
            else:
                self.a[-1][(i, j)] = _float(m.group(3))
                self.b[-1][(i, j)] = _float(m.group(4) or "0")
        elif section in ("diffraction", "haskind") and (m := _FORCE_ROW.match(line)):
            store = self.diffraction if section == "diffraction" else self.haskind
            i = int(m.group(1))
            value = _float(m.group(2)) * np.exp(1j * math.radians(_float(m.group(3))))
            store[-1][(heading, i)] = value
        return current, section, heading

    def check_complete(self, forces: list[dict]) -> None:
        """Refuse a file whose frequency blocks do not all hold the same entries.

        WAMIT prints the same radiation and exciting-force entries at every period; a block
        with fewer is a file cut short (or edited), whose missing values would read as 0.
        """
        for name, store in (("added-mass/damping", self.a), ("exciting-force", forces)):
            reference = set(store[0])
            for k, block in enumerate(store):
                if set(block) != reference:
                    raise InputError(
                        self.field,
                        "",
                        f"is truncated or incomplete: the block of period {self.periods[k]:g} s "
                        f"holds {len(block)} {name} entries, the first block "
                        f"{len(reference)}",
                    )


def _matrix(entries: dict, n: int, scale) -> np.ndarray:
    """[radiating J, influenced I] matrix from WAMIT's {(I, J): value}."""
    out = np.zeros((n, n))
    for (i, j), v in entries.items():
        if i <= n and j <= n:
            out[j - 1, i - 1] = scale(i, j) * v
    return out


def read_wamit(path: str | Path, *, rho: float = RHO_SEAWATER) -> xr.Dataset:
    """Dataset of :mod:`wearlife.hydro.dataset` from the WAMIT ``.out`` file at ``path``.

    Parameters
    ----------
    path : str or pathlib.Path
        The ``.out`` file.
    rho : float
        Water density [kg/m^3] used to dimensionalise (WAMIT's coefficients are per unit
        rho); default sea water 1025. g is the file's ("Gravity:").
    """
    path = Path(path)
    rho = check_positive("rho", rho, "kg/m^3")
    if not path.is_file():
        raise InputError("hydrodynamics", str(path), "file not found")
    try:
        lines = path.read_text(errors="replace").splitlines()
    except OSError as exc:
        raise InputError("hydrodynamics", str(path), f"cannot be read ({exc.strerror})") from None
    field = path.name
    p = _Parse(lines, field)
    p.header()
    p.blocks()
    if p.gravity is None or not p.periods:
        raise InputError(
            field, "", "is not a WAMIT .out file (no 'Gravity:' or 'Wave period (sec)')"
        )
    n_body = max(len(p.volumes), 1)
    if len(p.volumes) != n_body:
        raise InputError(field, "", "has no body parameters (Volumes)")
    if n_body == 1 and not p.names:
        names = [p.single_name or path.stem]
    else:
        names = [p.names.get(k + 1, f"body{k + 1}") for k in range(n_body)]
    n = 6 * n_body
    g, length = p.gravity, p.length
    omega = 2.0 * math.pi / np.array(p.periods)

    def mass_scale(i, j):
        return rho * length ** (3 + _rotations(i, j))

    def stiff_scale(i, j):
        return rho * g * length ** (2 + _rotations(i, j))

    amass = np.array([_matrix(e, n, mass_scale) for e in p.a])
    damp = np.array([_matrix(e, n, mass_scale) for e in p.b]) * omega[:, None, None]
    forces = p.diffraction if any(p.diffraction) else p.haskind
    if not any(forces):
        raise InputError(field, "", "has no DIFFRACTION or HASKIND exciting forces")
    p.check_complete(forces)
    headings = sorted({h for block in forces for (h, _) in block})
    exc = np.zeros((omega.size, len(headings), n), dtype=complex)
    for k, block in enumerate(forces):
        for (h, i), v in block.items():
            if i <= n:
                exc[k, headings.index(h), i - 1] = rho * g * length ** (2 + _rotations(i)) * v
    stiffness = np.zeros((n, n))
    inertia = np.zeros((n, n))
    mass = {}
    for b in range(n_body):
        off = 6 * b
        for (i, j), v in p.restoring[b].items():
            stiffness[off + i - 1, off + j - 1] = stiffness[off + j - 1, off + i - 1] = (
                stiff_scale(i, j) * v
            )
        m = rho * p.volumes[b] * length**3
        mass[names[b]] = m
        radii = p.gyration[b] if b < len(p.gyration) else [0.0, 0.0, 0.0]
        for k in range(3):
            inertia[off + k, off + k] = m
            inertia[off + 3 + k, off + 3 + k] = m * (radii[k] * length) ** 2
    dofs = [dof_name(name, mode) for name in names for mode in MODES]
    return build_dataset(
        omega=omega,
        dofs=dofs,
        wave_direction=np.radians(headings),
        added_mass=amass,
        radiation_damping=damp,
        excitation_force=exc,
        hydrostatic_stiffness=stiffness,
        inertia_matrix=inertia,
        mass=mass,
        added_mass_inf=_matrix(p.a_inf, n, mass_scale) if p.a_inf else None,
        added_mass_zero=_matrix(p.a_zero, n, mass_scale) if p.a_zero else None,
        rho=rho,
        g=g,
        water_depth=p.depth,
        source=path.name,
        code=CODE,
        field=field,
    )
