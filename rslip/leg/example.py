r"""Synthetic force-deflection data for :func:`rslip.leg.fit.fit_leg`: the shipped example.

``rslip/data/leg_example.csv`` (:data:`EXAMPLE_CSV`) is :func:`example_data` with its defaults,
written by :func:`write_example_csv` (``python -m rslip.leg``): the forward model
:func:`rslip.leg.compliance.rslip_deflection` with the leg of table 3's robot (r = 0.075 m,
l = 0.082 m, k_t = 22.8/3 N m/rad: the tripod's stiffness shared by three legs), θ_t = 90°…180°
in 15° steps, forces 2.5-10 N, and Gaussian deflection noise of 0.02 mm (seed 20140723).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from rslip.leg.compliance import rslip_deflection
from rslip.leg.fit import CSV_COLUMNS
from rslip.robot import robot

#: the shipped example file
EXAMPLE_CSV = Path(__file__).resolve().parent.parent / "data" / "leg_example.csv"
#: the robot whose leg the example measures; k_t per leg is a third of its tripod's
_ROBOT = robot("rhex2014")
#: contact angles of the example, degrees (180° first)
EXAMPLE_THETA_T_DEG = tuple(range(180, 89, -15))


def example_data(*, k_t: float = _ROBOT.k_t / 3, l: float = _ROBOT.bar, r: float = _ROBOT.radius,
                 theta_t_deg=EXAMPLE_THETA_T_DEG, forces=(2.5, 5.0, 7.5, 10.0), noise_m: float = 2e-5,
                 seed: int = 20140723) -> np.ndarray:
    """Synthetic force-deflection data, (n, 3) of theta_t_deg, force_N, deflection_m.

    :func:`rslip.leg.compliance.rslip_deflection` with torsion stiffness ``k_t`` [N m/rad], bar
    ``l`` and radius ``r`` [m] at every pair of ``theta_t_deg`` [deg] (outer loop) and ``forces``
    [N], plus Gaussian noise of standard deviation ``noise_m`` [m] from ``seed``.
    Defaults: the robot's leg (r = 0.075 m, l = 0.082 m, k_t = 22.8/3 N m/rad), 0.02 mm noise.
    """
    rng = np.random.default_rng(seed)
    th, f = np.meshgrid(np.asarray(theta_t_deg, dtype=float), np.asarray(forces, dtype=float), indexing="ij")
    th, f = th.ravel(), f.ravel()
    d = rslip_deflection(np.radians(th), f, k_t, l, r) + rng.normal(0.0, noise_m, th.shape)
    return np.column_stack([th, f, d])


def write_example_csv(path=EXAMPLE_CSV) -> Path:
    """Write :func:`example_data` (defaults) as CSV at ``path`` (default: the shipped example)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    data = example_data()
    lines = [
        "# R-SLIP leg force-deflection data (format: rslip/leg/fit.py docstring). Synthetic, written by",
        "# `python -m rslip.leg`: rslip_deflection with r = 0.075 m, l = 0.082 m, k_t = 22.8/3 N m/rad,",
        "# Gaussian deflection noise 0.02 mm, seed 20140723. Force along contact->hip, deflection along it.",
        ",".join(CSV_COLUMNS),
    ]
    lines += [f"{t:g},{f:g},{d:.6e}" for t, f, d in data]
    path.write_text("\n".join(lines) + "\n")
    return path
