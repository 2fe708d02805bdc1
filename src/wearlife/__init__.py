"""wearlife: wear life of seals and piston rings from the dynamics that wear them.

The package follows one chain for every case::

    operating state -> system dynamics -> contact history -> wear -> life

The public API is :func:`run`, :func:`load_case`, :func:`sweep` and :func:`reliability`
(:mod:`wearlife.api`). Each link of the chain is a plain function or dataclass in a module named
for its physics
(``wearlife.wear``, ``wearlife.reliability``, ...). Importing wearlife changes nothing
global: logging gets a ``NullHandler`` only, and no plotting back-end is selected.
"""

import importlib
import logging

#: The package version; pyproject.toml reads it from here (one source, no metadata look-up at
#: start-up: ``wearlife --version`` stays fast).
__version__ = "0.1.0"

logging.getLogger(__name__).addHandler(logging.NullHandler())

_API = ("ReliabilityResult", "Result", "SweepResult", "load_case", "reliability", "run", "sweep")


def __getattr__(name: str) -> object:
    """The public API of :mod:`wearlife.api`, imported on first use (keeps ``import`` light)."""
    if name in ("sweep", "reliability"):  # subpackages, callable as the API steps
        return importlib.import_module(f"wearlife.{name}")
    if name in _API:
        from wearlife import api

        return getattr(api, name)
    raise AttributeError(f"module 'wearlife' has no attribute {name!r}")


__all__ = [
    "ReliabilityResult",
    "Result",
    "SweepResult",
    "__version__",
    "load_case",
    "reliability",
    "run",
    "sweep",
]
