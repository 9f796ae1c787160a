"""DEMCONCRETE post-processing and calibration helpers."""
__version__ = "0.1.0"

from .analysis import breaks_by_mode, crack_map, damaged_volume, energy_balance  # noqa: F401
from .io import read_breaks, read_dump, read_log  # noqa: F401
