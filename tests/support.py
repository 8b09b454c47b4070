"""Helpers shared by the tests: the paper's dimensionless settings by model name."""
from rslip.model import load
from rslip.params import Params


def dimensionless(name: str, k=None, **given) -> Params:
    """``Params.dimensionless`` of the model ``name`` at figure stiffness ``k``."""
    return Params.dimensionless(load(name), figure_k=k, **given)
