"""Quality check of the radiation state-space fits of a BEM file: report, warn, refuse.

Each fitted memory kernel (one per DOF pair) carries its relative RMS error in the frequency
domain (of H - K-hat over the fitted band) and the time domain (of the impulse response
against K(t) of Yang, Hals & Moan eq. 2), :mod:`wearlife.hydro.state_space`. A fit with a
frequency error above ``WARN_FREQUENCY`` or a time error above ``WARN_TIME`` is run with a
:class:`RadiationFitWarning`; above ``REFUSE_FREQUENCY`` or ``REFUSE_TIME`` the run is refused
(:class:`~wearlife.errors.InputError` naming ``hydrodynamics.accept_poor_fit``) unless the
user accepts it.
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence

from wearlife.errors import InputError
from wearlife.hydro.state_space import RadiationStateSpace

WARN_FREQUENCY = 0.03  # frequency error above which a fit is warned about
WARN_TIME = 0.05  # time error above which a fit is warned about
REFUSE_FREQUENCY = 0.10  # frequency error above which a fit is refused
REFUSE_TIME = 0.20  # time error above which a fit is refused


class RadiationFitWarning(UserWarning):
    """A radiation fit's error exceeds the warning bound (the run goes on)."""


def _describe(label: str, fit: RadiationStateSpace) -> str:
    return (
        f"{label} (order {fit.order}): frequency error {fit.frequency_error:.1%}, "
        f"time error {fit.time_error:.1%}"
    )


def check_fits(
    fits: Sequence[tuple[str, RadiationStateSpace]],
    *,
    accept: bool,
    field: str = "hydrodynamics.accept_poor_fit",
) -> None:
    """Warn about or refuse the poor fits among ``fits`` (label, fit), e.g. "float/float".

    Raises :class:`InputError` naming ``field`` when a fit exceeds ``REFUSE_FREQUENCY`` or
    ``REFUSE_TIME`` and ``accept`` is False; warns (:class:`RadiationFitWarning`) for each fit
    above ``WARN_FREQUENCY`` or ``WARN_TIME`` that is run.
    """
    refused = [
        _describe(label, fit)
        for label, fit in fits
        if fit.frequency_error > REFUSE_FREQUENCY or fit.time_error > REFUSE_TIME
    ]
    if refused and not accept:
        raise InputError(
            field,
            accept,
            f"radiation fit above {REFUSE_FREQUENCY:.0%} (frequency) or {REFUSE_TIME:.0%} "
            f"(time) error: {'; '.join(refused)}; lower the fit's highest frequency "
            "(hydrodynamics.fit_omega_max, --omega-max) below the file's unreliable "
            f"frequencies, change the radiation order, or set {field} = true",
        )
    for label, fit in fits:
        if fit.frequency_error > WARN_FREQUENCY or fit.time_error > WARN_TIME:
            warnings.warn(
                f"radiation fit {_describe(label, fit)}, above the {WARN_FREQUENCY:.0%} / "
                f"{WARN_TIME:.0%} the time-domain model is checked to",
                RadiationFitWarning,
                stacklevel=2,
            )
