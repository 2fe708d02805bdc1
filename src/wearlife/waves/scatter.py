"""Scatter diagrams: the sea states of a site and how often they occur.

A scatter diagram is a list of sea states :math:`(H_s, T)` with probabilities of occurrence
:math:`q_i` (:math:`\\sum_i q_i = 1`). Three sources:

* a CSV with columns ``Hs`` [m], ``period`` [s], ``period_kind`` (Tp|Tz|T1|Te) and
  ``probability`` (:func:`read_scatter`; lines starting with ``#`` are comments);
* a 2-D CSV count table: the first row is ``Hs/<kind>`` then the period of each column [s];
  each following row is an :math:`H_s` [m] then the counts (normalised to probabilities);
* a parametric joint model discretised into bins (:func:`discretise_joint_model`): the
  3-parameter Weibull :math:`H_s` and lognormal :math:`T_p | H_s` of
  the joint model of Haver et al. (bundled as ``data/north_sea_joint_model.toml``),

.. math:: F_{H}(h) = 1 - \\exp\\left[-\\left(\\frac{h-\\gamma}{\\alpha}\\right)^\\beta\\right],
          \\qquad \\ln T_p \\mid H_s \\sim N\\big(\\mu(H_s), \\sigma^2(H_s)\\big),

.. math:: \\mu(h) = a_0 + a_1 h^{a_2}, \\qquad \\sigma^2(h) = b_0 + b_1 e^{b_2 h},

with bin probabilities :math:`q_{ij} = \\int_{h_i}^{h_{i+1}} f_H(h)\\,[F_{T|H}(t_{j+1}|h) -
F_{T|H}(t_j|h)]\\,dh` by Gauss-Legendre quadrature over :math:`u = F_H(h)` in each :math:`H_s`
bin (so each bin's :math:`H_s` marginal is exact). Each bin is
represented by its centre.

Probabilities must be >= 0 and sum to 1 within :data:`PROBABILITY_TOLERANCE` (relative, plus the
round-off of the summation, so a table written as decimals summing to 0.999 passes), which
admits published tables rounded to three or four decimals; they are then renormalised exactly.
"""

from __future__ import annotations

import csv
import math
import tomllib
from dataclasses import dataclass
from importlib.resources import files
from pathlib import Path

import numpy as np
from scipy import special

from wearlife.errors import InputError, check_nonnegative, check_positive
from wearlife.results import _atomic_write
from wearlife.waves.periods import PERIOD_KINDS, check_period_kind, convert_period

#: Allowed |sum of probabilities - 1| of a probability diagram.
PROBABILITY_TOLERANCE = 1e-3

#: The bundled example site model (northern North Sea, Haver et al.).
EXAMPLE_JOINT_MODEL = "north_sea_joint_model.toml"

#: A CSV line starting with this (after blanks) is a comment: the source of a bundled diagram.
COMMENT = "#"


@dataclass(frozen=True, kw_only=True)
class SeaState:
    """One short-term sea state.

    Attributes
    ----------
    hs : float
        Significant wave height [m].
    period : float
        Characteristic period [s] of kind ``period_kind``.
    period_kind : str
        ``"Tp"`` (peak), ``"Tz"`` (zero-crossing, = T2), ``"T1"`` (mean) or ``"Te"`` (energy).
    """

    hs: float
    period: float
    period_kind: str = "Tp"

    def period_as(self, kind: str) -> float:
        """The period converted to ``kind`` for a Pierson-Moskowitz sea [s]."""
        return float(convert_period(self.period, self.period_kind, kind))


@dataclass(frozen=True, kw_only=True)
class ScatterDiagram:
    """Sea states and their probabilities of occurrence.

    Attributes
    ----------
    hs : numpy.ndarray
        Significant wave heights [m].
    period : numpy.ndarray
        Periods [s], of kind ``period_kind``.
    period_kind : str
        Kind of ``period`` (one of :data:`wearlife.waves.periods.PERIOD_KINDS`).
    probability : numpy.ndarray
        Probabilities of occurrence, >= 0, summing to 1.
    source : str
        Where the diagram came from (file or model), for the summary.
    truncated_probability : float
        Probability of the parametric model outside the bins, removed by renormalisation.
    """

    hs: np.ndarray
    period: np.ndarray
    period_kind: str
    probability: np.ndarray
    source: str = ""
    truncated_probability: float = 0.0

    def __post_init__(self) -> None:
        hs = np.array(self.hs, dtype=float).ravel()
        period = np.array(self.period, dtype=float).ravel()
        prob = np.array(self.probability, dtype=float).ravel()
        check_period_kind(self.period_kind)
        if not (hs.size == period.size == prob.size) or hs.size == 0:
            raise InputError(
                "scatter",
                f"{hs.size}/{period.size}/{prob.size} values",
                "Hs, period and probability need the same, non-zero length",
            )
        for name, values in (("Hs", hs), ("period", period)):
            bad = np.flatnonzero(~np.isfinite(values) | (values <= 0.0))
            if bad.size:
                raise InputError(
                    f"scatter.{name}[{bad[0]}]",
                    float(values[bad[0]]),
                    "must be a finite number > 0 [m or s]",
                )
        prob = check_probabilities(prob)
        for name, values in (("hs", hs), ("period", period), ("probability", prob)):
            values.setflags(write=False)
            object.__setattr__(self, name, values)

    @property
    def size(self) -> int:
        """Number of sea states."""
        return int(self.hs.size)

    def states(self) -> list[SeaState]:
        """The sea states in order."""
        return [
            SeaState(hs=float(h), period=float(t), period_kind=self.period_kind)
            for h, t in zip(self.hs, self.period, strict=True)
        ]

    def with_period_kind(self, kind: str) -> ScatterDiagram:
        """The same diagram with its periods converted to ``kind`` (PM ratios)."""
        return ScatterDiagram(
            hs=self.hs,
            period=convert_period(self.period, self.period_kind, kind),
            period_kind=kind,
            probability=self.probability,
            source=self.source,
            truncated_probability=self.truncated_probability,
        )

    def without_rare_states(self, min_probability: float) -> ScatterDiagram:
        """The states of probability >= ``min_probability``, renormalised.

        The dropped probability is added to ``truncated_probability`` (as a share of the
        original climate). ``min_probability = 0`` returns the diagram itself.
        """
        check_nonnegative("long_term.min_probability", min_probability, "-")
        if min_probability == 0.0:
            return self
        keep = self.probability >= min_probability
        if not np.any(keep):
            raise InputError(
                "long_term.min_probability",
                min_probability,
                f"drops every state (largest probability {float(self.probability.max()):.3g})",
            )
        kept = float(np.sum(self.probability[keep]))
        return ScatterDiagram(
            hs=self.hs[keep],
            period=self.period[keep],
            period_kind=self.period_kind,
            probability=self.probability[keep] / kept,
            source=f"{self.source} (states with probability < {min_probability:g} dropped)",
            truncated_probability=1.0 - (1.0 - self.truncated_probability) * kept,
        )


def check_probabilities(
    prob: np.ndarray,
    *,
    field: str = "scatter.probability",
    tolerance: float = PROBABILITY_TOLERANCE,
) -> np.ndarray:
    """Reject negative or non-finite probabilities or a sum off 1 by more than ``tolerance``.

    Returns the probabilities renormalised to sum to 1 exactly (a new array).
    """
    p = np.array(prob, dtype=float)
    bad = np.flatnonzero(~np.isfinite(p) | (p < 0.0))
    if bad.size:
        raise InputError(
            f"{field}[{bad[0]}]", float(p[bad[0]]), "probabilities must be finite and >= 0"
        )
    total = float(np.sum(p))
    roundoff = p.size * np.finfo(float).eps * max(total, 1.0)  # of summing p.size decimals
    if abs(total - 1.0) > tolerance * max(total, 1.0) + roundoff:
        raise InputError(
            f"{field} (sum)", total, f"probabilities must sum to 1 within {tolerance:g}"
        )
    return p / total


def read_scatter(path: str | Path, *, period_kind: str | None = None) -> ScatterDiagram:
    """Read a scatter diagram CSV (long format or 2-D count table, see the module docstring).

    Parameters
    ----------
    path : str or pathlib.Path
        The CSV file.
    period_kind : str, optional
        Period kind of a 2-D table whose first cell does not name it (``Hs/Tz``).
    """
    path = Path(path)
    if path.is_dir():
        raise InputError("scatter", str(path), "is a folder, not a file")
    if not path.is_file():
        raise InputError("scatter", str(path), "file not found")
    try:
        with path.open(newline="", encoding="utf-8-sig") as fh:
            rows = [
                [c.strip() for c in row]
                for row in csv.reader(fh)
                if any(c.strip() for c in row) and not row[0].lstrip().startswith(COMMENT)
            ]
    except (OSError, UnicodeDecodeError, csv.Error) as exc:
        raise InputError("scatter", str(path), f"cannot be read ({exc})") from None
    if len(rows) < 2:
        raise InputError("scatter", str(path), "needs a header row and at least one data row")
    header = [c.lower() for c in rows[0]]
    if header[:1] == ["hs"] and "probability" in header:
        return _read_long(rows, path)
    return _read_table(rows, path, period_kind)


def _number(text: str, field: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise InputError(field, text, "must be a number") from None
    if not math.isfinite(value):
        raise InputError(field, text, "must be a finite number")
    return value


def _read_long(rows: list[list[str]], path: Path) -> ScatterDiagram:
    header = [c.lower() for c in rows[0]]
    for name in ("hs", "period", "period_kind", "probability"):
        if name not in header:
            raise InputError(
                "scatter.columns", rows[0], "must be Hs, period, period_kind, probability"
            )
    col = {name: header.index(name) for name in ("hs", "period", "period_kind", "probability")}
    hs, period, prob, kinds = [], [], [], set()
    for i, row in enumerate(rows[1:]):
        if len(row) < len(header):
            raise InputError(f"scatter row {i + 1}", row, f"needs {len(header)} columns")
        hs.append(_number(row[col["hs"]], f"scatter.Hs[{i}]"))
        period.append(_number(row[col["period"]], f"scatter.period[{i}]"))
        prob.append(_number(row[col["probability"]], f"scatter.probability[{i}]"))
        kinds.add(check_period_kind(row[col["period_kind"]], f"scatter.period_kind[{i}]"))
    if len(kinds) != 1:
        raise InputError("scatter.period_kind", sorted(kinds), "must be the same in every row")
    return ScatterDiagram(
        hs=np.array(hs),
        period=np.array(period),
        period_kind=kinds.pop(),
        probability=np.array(prob),
        source=str(path),
    )


def _read_table(rows: list[list[str]], path: Path, period_kind: str | None) -> ScatterDiagram:
    corner = rows[0][0].replace("\\", "/").replace("|", "/")
    named = corner.split("/")[1].strip() if "/" in corner else None
    kind = period_kind or named
    if kind is None:
        raise InputError(
            "scatter",
            rows[0][0],
            "first cell of a count table must be Hs/<kind>, kind in " + ", ".join(PERIOD_KINDS),
        )
    kind = check_period_kind(kind, "scatter.period_kind")
    periods = np.array([_number(c, f"scatter.period[{j}]") for j, c in enumerate(rows[0][1:])])
    hs, period, counts = [], [], []
    for i, row in enumerate(rows[1:]):
        if len(row) != periods.size + 1:
            raise InputError(f"scatter row {i + 1}", row, f"needs {periods.size + 1} columns")
        h = _number(row[0], f"scatter.Hs[{i}]")
        for j, cell in enumerate(row[1:]):
            count = _number(cell or "0", f"scatter.count[{i}][{j}]")
            if count < 0.0:
                raise InputError(f"scatter.count[{i}][{j}]", count, "counts must be >= 0")
            if count > 0.0:
                hs.append(h)
                period.append(periods[j])
                counts.append(count)
    total = float(np.sum(counts)) if counts else 0.0
    if total <= 0.0:
        raise InputError("scatter.count", total, "the table needs at least one count > 0")
    return ScatterDiagram(
        hs=np.array(hs),
        period=np.array(period),
        period_kind=kind,
        probability=np.array(counts) / total,
        source=str(path),
    )


def cell_edges(values: np.ndarray) -> np.ndarray:
    """Edges of the cells around the sorted unique ``values`` (midpoints, ends mirrored)."""
    v = np.unique(np.asarray(values, dtype=float))
    if v.size == 1:
        return np.array([0.5 * v[0], 1.5 * v[0]])
    mid = 0.5 * (v[1:] + v[:-1])
    return np.concatenate(([v[0] - (mid[0] - v[0])], mid, [v[-1] + (v[-1] - mid[-1])]))


def write_scatter(path: str | Path, diagram: ScatterDiagram) -> None:
    """Write ``diagram`` as a long-format CSV (Hs,period,period_kind,probability), atomically."""
    lines = ["Hs,period,period_kind,probability"]
    lines += [
        f"{float(h)!r},{float(t)!r},{diagram.period_kind},{float(q)!r}"
        for h, t, q in zip(diagram.hs, diagram.period, diagram.probability, strict=True)
    ]
    text = "\n".join(lines) + "\n"
    _atomic_write(Path(path), lambda tmp: tmp.write_text(text, encoding="utf-8"))


@dataclass(frozen=True, kw_only=True)
class JointModel:
    """Parametric joint model of :math:`H_s` and :math:`T_p` (module docstring).

    Attributes
    ----------
    hs_scale, hs_shape, hs_location : float
        Weibull :math:`\\alpha` [m], :math:`\\beta` [-], :math:`\\gamma` [m].
    tp_mu : (float, float, float)
        :math:`(a_0, a_1, a_2)` of :math:`\\mu(h) = a_0 + a_1 h^{a_2}` (h in m, ln of s).
    tp_sigma2 : (float, float, float)
        :math:`(b_0, b_1, b_2)` of :math:`\\sigma^2(h) = b_0 + b_1 e^{b_2 h}`.
    name : str
        Where the model comes from.
    """

    hs_scale: float
    hs_shape: float
    hs_location: float
    tp_mu: tuple[float, float, float]
    tp_sigma2: tuple[float, float, float]
    name: str = ""

    def __post_init__(self) -> None:
        check_positive("joint_model.hs_scale", self.hs_scale, "m")
        check_positive("joint_model.hs_shape", self.hs_shape)
        check_nonnegative("joint_model.hs_location", self.hs_location, "m")

    def hs_cdf(self, h: np.ndarray) -> np.ndarray:
        """:math:`F_H(h)`, 3-parameter Weibull."""
        x = np.clip((np.asarray(h, dtype=float) - self.hs_location) / self.hs_scale, 0.0, None)
        return -np.expm1(-(x**self.hs_shape))

    def hs_ppf(self, u: np.ndarray) -> np.ndarray:
        """Inverse of :math:`F_H` [m]."""
        u = np.asarray(u, dtype=float)
        return self.hs_location + self.hs_scale * (-np.log1p(-u)) ** (1.0 / self.hs_shape)

    def tp_parameters(self, h: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """:math:`\\mu(h)` and :math:`\\sigma(h)` of :math:`\\ln T_p \\mid H_s = h`."""
        h = np.asarray(h, dtype=float)
        a0, a1, a2 = self.tp_mu
        b0, b1, b2 = self.tp_sigma2
        return a0 + a1 * h**a2, np.sqrt(b0 + b1 * np.exp(b2 * h))

    def tp_cdf(self, t: np.ndarray, h: np.ndarray) -> np.ndarray:
        """:math:`F_{T_p|H_s}(t \\mid h)`."""
        mu, sigma = self.tp_parameters(h)
        with np.errstate(divide="ignore"):
            z = (np.log(np.asarray(t, dtype=float)) - mu) / sigma
        return special.ndtr(z)

    def sample(self, rng: np.random.Generator, n: int) -> tuple[np.ndarray, np.ndarray]:
        """``n`` draws of :math:`(H_s, T_p)` [m], [s]."""
        hs = self.hs_ppf(rng.random(n))
        mu, sigma = self.tp_parameters(hs)
        return hs, np.exp(mu + sigma * rng.standard_normal(n))


def load_joint_model(path: str | Path | None = None) -> JointModel:
    """Read a joint model TOML (table ``[joint_model]``); the bundled example when ``None``."""
    source = files("wearlife") / "data" / EXAMPLE_JOINT_MODEL if path is None else Path(path)
    try:
        data = tomllib.loads(source.read_text(encoding="utf-8-sig"))["joint_model"]
        return JointModel(
            hs_scale=float(data["hs_scale"]),
            hs_shape=float(data["hs_shape"]),
            hs_location=float(data["hs_location"]),
            tp_mu=tuple(float(v) for v in data["tp_mu"]),
            tp_sigma2=tuple(float(v) for v in data["tp_sigma2"]),
            name=str(data.get("name", "")),
        )
    except FileNotFoundError:
        raise InputError("joint_model", str(source), "file not found") from None
    except (KeyError, TypeError, ValueError, RecursionError, OSError, UnicodeDecodeError) as exc:
        raise InputError(
            "joint_model", str(source), f"is not a valid joint model ({exc})"
        ) from None


def _edges(field: str, edges: np.ndarray) -> np.ndarray:
    e = np.array(edges, dtype=float)
    if e.ndim != 1 or e.size < 2 or not np.all(np.isfinite(e)) or np.any(np.diff(e) <= 0.0):
        raise InputError(field, edges, "must be >= 2 finite, strictly increasing bin edges")
    if e[0] < 0.0:
        raise InputError(field, float(e[0]), "bin edges must be >= 0")
    return e


def discretise_joint_model(
    model: JointModel, hs_edges: np.ndarray, tp_edges: np.ndarray, *, quadrature_points: int = 16
) -> ScatterDiagram:
    """Bin a joint :math:`(H_s, T_p)` model into a scatter diagram (module docstring).

    Bins with zero probability are dropped. The probability outside the bin grid is reported
    as ``truncated_probability`` and removed by renormalising; choose edges that cover the
    climate (the bundled example loses < 1e-3).

    Parameters
    ----------
    model : JointModel
    hs_edges : numpy.ndarray
        :math:`H_s` bin edges [m], increasing.
    tp_edges : numpy.ndarray
        :math:`T_p` bin edges [s], increasing, > 0.
    quadrature_points : int, default 16
        Gauss-Legendre points per :math:`H_s` bin.
    """
    he = _edges("hs_edges", hs_edges)
    te = _edges("tp_edges", tp_edges)
    if te[0] <= 0.0:
        raise InputError("tp_edges", float(te[0]), "periods must be > 0 s")
    x, w = np.polynomial.legendre.leggauss(int(quadrature_points))
    prob = np.zeros((he.size - 1, te.size - 1))
    u_edges = model.hs_cdf(he)
    for i in range(he.size - 1):
        # integrate over u = F_H(h), so the Hs marginal of every bin is exact
        u0, u1 = u_edges[i], u_edges[i + 1]
        if u1 <= u0:
            continue
        u = 0.5 * (u1 - u0) * x + 0.5 * (u1 + u0)
        h = model.hs_ppf(u)
        cdf = model.tp_cdf(te[None, :], h[:, None])  # (quad, edges)
        prob[i] = (0.5 * (u1 - u0) * w) @ np.diff(cdf, axis=1)
    covered = float(prob.sum())
    if covered <= 0.0:
        raise InputError("hs_edges", list(he), "the bins hold no probability of the model")
    hc = 0.5 * (he[1:] + he[:-1])
    tc = 0.5 * (te[1:] + te[:-1])
    hh, tt = np.meshgrid(hc, tc, indexing="ij")
    keep = prob > 0.0
    return ScatterDiagram(
        hs=hh[keep],
        period=tt[keep],
        period_kind="Tp",
        probability=prob[keep] / covered,
        source=f"joint model: {model.name}" if model.name else "joint model",
        truncated_probability=max(0.0, 1.0 - covered),
    )
