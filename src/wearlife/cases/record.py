"""The ``wear_record`` case: the wear-and-life chain on a given motion record.

record (time, position[, normal force]) -> :func:`wearlife.reliability.motion_life.analyse_motion`
(sliding statistics, contact pressure, Archard wear, time to the wear limit).
"""

from __future__ import annotations

from wearlife.config import LoadedCase
from wearlife.config.record import KIND, RecordCase
from wearlife.records import read_motion_record
from wearlife.reliability.motion_life import MotionWearAnalysis, analyse_motion
from wearlife.results import CaseResult
from wearlife.wear.motion import SlidingFit, fit_sliding_speed

__all__ = ["KIND", "MotionWearAnalysis", "SlidingFit", "analyse_motion", "fit_sliding_speed", "run"]


def run(loaded: LoadedCase) -> CaseResult:
    """Run a ``wear_record`` case."""
    cfg: RecordCase = loaded.config  # type: ignore[assignment]
    rec = read_motion_record(
        loaded.resolve(cfg.record.path, "record.path"),
        time_column=cfg.record.time_column,
        position_column=cfg.record.position_column,
        normal_force_column=cfg.record.normal_force_column,
    )
    result = analyse_motion(
        rec.time, rec.position, cfg.wear, cfg.analysis, normal_force=rec.normal_force
    )
    window = cfg.analysis.window or (float(rec.time[0]), float(rec.time[-1]))
    summary = {
        "case": {"kind": KIND, "name": cfg.case.name, "file": str(loaded.path)},
        "record": {
            "path": str(loaded.resolve(cfg.record.path, "record.path")),
            "samples": int(rec.time.size),
            "duration_s": float(rec.time[-1] - rec.time[0]),
            "window_s": list(window),
        },
        **result.summary(),
    }
    ds = result.timeseries.assign_attrs(case_kind=KIND, case_name=cfg.case.name)
    return CaseResult(summary=summary, datasets={"timeseries": ds}, figures=result.figures())
