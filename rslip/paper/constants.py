"""The paper's settings and printed numbers, once (Huang et al. 2014).

Model names here are the paper's two templates; the library knows models only by their
declarations. Angles in degrees where the name says deg; speeds dimensionless (ṽ) unless m/s.
"""
from __future__ import annotations

import numpy as np

#: the paper's templates (derive/models/<name>.py)
RSLIP, SLIP = "rslip", "slip"
#: the table-3 robot preset (rslip.robot.ROBOTS)
ROBOT = "rhex2014"

#: figure 5: rows SLIP k̃ = 10, 20, 30 then R-SLIP k̃10% = 10, 20, 30; columns ṽ = 1, 1.5, 2, 2.5
FIG5_K, FIG5_V = (10.0, 20.0, 30.0), (1.0, 1.5, 2.0, 2.5)
#: figure 6: rows SLIP then R-SLIP; columns (k, ṽ) = (10, 1), (10, 2), (20, 1), (20, 2); β = 5°…85°
FIG6_PANELS = ((10.0, 1.0), (10.0, 2.0), (20.0, 1.0), (20.0, 2.0))
FIG6_BETAS = tuple(range(5, 90, 5))
#: figure 7: stiffnesses and speeds
FIG7_K = (5.0, 10.0, 15.0, 20.0, 25.0, 30.0)
FIG7_V = (1.0, 2.0, 3.0)
#: figure 9: the (k̃, ṽ) grid
FIG9_K = tuple(np.arange(5.0, 30.01, 2.5))
FIG9_V = tuple(np.arange(1.0, 3.01, 0.25))
#: figure 11: the robot's touchdown speeds, m/s
FIG11_SPEEDS = (1.0, 1.25, 1.5, 1.75, 2.0)
#: section 7's five running conditions: (speed m/s, α deg, the paper's model period s)
SECTION7 = ((1.0, 20.0, 0.223), (1.25, 20.0, 0.225), (1.25, 10.0, 0.183), (1.5, 10.0, 0.180), (1.75, 10.0, 0.174))
#: section 7's five gaits: (touchdown speed m/s, touchdown angle deg), and figure 12's model periods (s)
GAITS = tuple((v, a) for v, a, _ in SECTION7)
PAPER_PERIODS = tuple(t for _, _, t in SECTION7)
#: table 4: (roll mean, roll std, pitch mean, pitch std), deg, per gait of GAITS
PAPER_TABLE4 = ((-0.13, 1.99, 0.02, 1.39), (0.17, 1.99, -0.13, 1.96), (-0.43, 2.12, 0.59, 1.09),
                (-0.36, 1.78, 0.20, 1.07), (-0.58, 1.74, 0.29, 1.23))
#: section 7: flight time / period (mean, std over the experiments) of the model and the robot
PAPER_FLIGHT_SHARE = {"model": (0.235, 0.066), "robot": (0.242, 0.073)}
FLIGHT_SHARE_MODEL = PAPER_FLIGHT_SHARE["model"]
#: figure 13's conditions as we read them, and its printed "periods" (s) of (SLIP, R-SLIP); they
#: match the templates' stance durations at these conditions
FIGURE13 = (((1.25, 20.0), (0.134, 0.154)), ((1.5, 10.0), (0.116, 0.142)))
#: table 3's printed dimensionless groups and k10% (N/m)
TABLE3 = {"kt_tilde": 2.25, "k10": 4276.6, "k10_tilde": 9.50}


def beta_slip_from_rslip(beta_rslip):
    """SLIP landing angle with the R-SLIP's touchdown geometry (section 4.2), rad."""
    return np.pi / 4 + np.asarray(beta_rslip) / 2


def beta_rslip_from_slip(beta_slip):
    """Inverse of :func:`beta_slip_from_rslip`, rad."""
    return 2 * (np.asarray(beta_slip) - np.pi / 4)
