"""rslip: reduced-order running models of legged robots (R-SLIP and SLIP)."""
__version__ = "0.1.0"
