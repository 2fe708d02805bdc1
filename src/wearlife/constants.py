"""Physical constants and unit conversions used across wearlife (SI)."""

from __future__ import annotations

#: Standard gravity [m/s^2].
G = 9.81
#: Sea-water density [kg/m^3].
RHO_SEAWATER = 1025.0
#: Standard atmospheric pressure [Pa].
P_ATM = 101_325.0
#: Seconds per hour [s/h].
SECONDS_PER_HOUR = 3600.0
#: A Julian year [s] (365.25 days), for rates per year.
SECONDS_PER_YEAR = 365.25 * 24.0 * SECONDS_PER_HOUR
#: Zero of the Celsius scale [K].
ZERO_CELSIUS = 273.15
#: One microcurie [Bq]: 1 Ci = 3.7e10 decays per second.
MICROCURIE = 3.7e4
