"""DEMCONCRETE post-processing and calibration helpers."""
__version__ = "0.1.0"
