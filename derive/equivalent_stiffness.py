"""The R-SLIP's equivalent linear stiffness k10% (section 4.3, eq. 18-20, figure 4), in sympy.

Compress the contact → mass distance of an R-SLIP leg from its rest length l0 = 2r to 0.9 l0
(the spring point P_T stays on the rim, the contact point fixed): the torsion spring turns from
its natural angle to φ10 and the force along the contact → mass line that holds it there,
divided by the compression 0.1 l0, is k10%. With l_a = sqrt(l0² − l²) the distance from P_T to
the contact point (Thales: the angle at P_T is right when the mass lies on the rim) and
l_b = 0.9 l0:

    cos φ10 = (l² + l_a² − l_b²) / (2 l l_a)                         (eq. 18)
    F = k_t (π/2 − φ10) l_b / (l l_a sin φ10)                         (eq. 19)
    k10% = F / (0.1 l0)                                               (eq. 20)

Used by the R-SLIP declaration (its figure stiffness k̃10%) and by the SLIP's robot mapping
(the robot's SLIP template carries the R-SLIP's k10%).
"""
from __future__ import annotations

import sympy as sp


def phi10(l, r) -> sp.Expr:
    """The spring angle at 10 % compression of the contact → mass distance (eq. 18), rad."""
    l0 = 2 * r
    la = sp.sqrt(l0**2 - l**2)
    lb = sp.Rational(9, 10) * l0
    return sp.acos((l**2 + la**2 - lb**2) / (2 * l * la))


def k10_per_kt(l, r) -> sp.Expr:
    """k10% / k_t for bar length l and rim radius r (eq. 18-20), 1/length²."""
    l0 = 2 * r
    la = sp.sqrt(l0**2 - l**2)
    lb = sp.Rational(9, 10) * l0
    p10 = phi10(l, r)
    force_per_kt = lb * (sp.pi / 2 - p10) / (l * la * sp.sin(p10))  # eq. (19)
    return force_per_kt / (sp.Rational(1, 10) * l0)  # eq. (20)
