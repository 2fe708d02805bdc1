"""The PTO of the bundled seed-1 case, as a test fixture (``data/wec_sphere.toml``)."""

from dataclasses import replace
from importlib.resources import as_file, files

from wearlife.config import load_case
from wearlife.config.wec import pto_from_config
from wearlife.hydraulics.pto import PTO


def paper_pto(**overrides: object) -> PTO:
    """The bundled case's PTO; keyword overrides replace whole parts (``seal=...``)."""
    with as_file(files("wearlife") / "data" / "wec_sphere.toml") as path:
        cfg = load_case(path).config
    return replace(pto_from_config(cfg.pto), **overrides)
