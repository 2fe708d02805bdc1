"""Time to a wear limit for one operating state (Yang, Hals & Moan, eq. 24).

.. math:: t_{max} = \\frac{\\Delta h}{K\\,p\\,v} + t_0, \\qquad \\Delta h = h_{max} - h_0 ,

where :math:`\\Delta h` is the wear depth allowed beyond the running-in depth :math:`h_0`,
:math:`K` the Archard coefficient [m^2/N], :math:`p` the contact pressure [Pa], :math:`v` the
mean sliding speed :math:`E[s]\\,\\nu` [m/s] and :math:`t_0` the end of running-in [s].
"""

from __future__ import annotations

from dataclasses import dataclass

from wearlife.constants import SECONDS_PER_HOUR
from wearlife.errors import check_nonnegative, check_positive
from wearlife.wear.archard import wear_rate


@dataclass(frozen=True, kw_only=True)
class LifeEstimate:
    """Time to the wear limit and the steady wear rate behind it.

    Attributes
    ----------
    seconds : float
        :math:`t_{max}` [s], running-in included.
    wear_rate : float
        Steady wear rate :math:`K p v` [m/s].
    running_in_time : float
        :math:`t_0` [s].
    """

    seconds: float
    wear_rate: float
    running_in_time: float

    @property
    def hours(self) -> float:
        """:math:`t_{max}` [h]."""
        return self.seconds / SECONDS_PER_HOUR

    @property
    def wear_rate_m_per_h(self) -> float:
        """Steady wear rate [m/h]."""
        return self.wear_rate * SECONDS_PER_HOUR

    def as_dict(self) -> dict[str, float]:
        """Plain-number summary: ``hours``, ``seconds``, ``wear_rate_m_per_h``."""
        return {
            "hours": self.hours,
            "seconds": self.seconds,
            "wear_rate_m_per_h": self.wear_rate_m_per_h,
        }


def time_to_wear_limit(
    *,
    allowed_wear: float,
    wear_coefficient: float,
    contact_pressure: float,
    sliding_speed: float,
    running_in_time: float = 0.0,
) -> LifeEstimate:
    """Time to reach the allowed wear depth, eq. (24).

    Parameters
    ----------
    allowed_wear : float
        :math:`\\Delta h = h_{max} - h_0` [m], > 0.
    wear_coefficient : float
        Archard coefficient :math:`K` [m^2/N], > 0.
    contact_pressure : float
        :math:`p` [Pa], > 0.
    sliding_speed : float
        Mean sliding speed :math:`v = E[s]\\,\\nu` [m/s], > 0.
    running_in_time : float, default 0
        :math:`t_0` [s], >= 0.

    Examples
    --------
    Yang, Hals & Moan's example: :math:`K = 10^{-17}`, :math:`p = 6` MPa, :math:`v = 0.28` m/s,
    :math:`\\Delta h = 0.2` mm gives 3307 h.

    >>> round(time_to_wear_limit(allowed_wear=0.2e-3, wear_coefficient=1e-17,
    ...                          contact_pressure=6e6, sliding_speed=0.28).hours)
    3307
    """
    dh = check_positive("allowed_wear", allowed_wear, "m")
    check_positive("contact_pressure", contact_pressure, "Pa")
    check_positive("sliding_speed", sliding_speed, "m/s")
    t0 = check_nonnegative("running_in_time", running_in_time, "s")
    rate = wear_rate(wear_coefficient, contact_pressure, sliding_speed)
    return LifeEstimate(seconds=dh / rate + t0, wear_rate=rate, running_in_time=t0)
