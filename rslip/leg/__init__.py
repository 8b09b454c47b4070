r"""The half-circular leg (section 2) and the R-SLIP leg that stands for it (section 7).

Modules:

* :mod:`rslip.leg.compliance`: the arc's compliance and principal stiffness (eq. 1-7, read from
  generated/arc.py) and the R-SLIP leg's statics (read from generated/rslip_leg.py): the spring
  angle, the moment arm and the deflection along the contact->hip direction.
* :mod:`rslip.leg.fit`: least-squares fit of the R-SLIP leg's k_t and l to force-deflection
  data, and the CSV format of that data.
* :mod:`rslip.leg.example`: synthetic force-deflection data (the shipped
  ``rslip/data/leg_example.csv``; ``python -m rslip.leg`` rewrites it).

Geometry and units (all modules)
--------------------------------
Fixed axes as in eq. (4): the arc's center O at the origin, the hip P_H = (0, r) on top, the arc
on the +h side, h horizontal and v vertical (up). A point of the arc at angle ψ from P_H (about
O) is r (sin ψ, cos ψ); the contact point P_c is at ψ = θ_t (θ_t = π: the half circle's end P_E)::

        P_H  hip (clamped; the R-SLIP's mass)
        |'.
        |   * P_T  R-SLIP torsion spring on the rim, at ψ_T = 2 asin(l / 2r) (chord l from P_H)
        |    \
      O +     |
        |    /
        |   * P_c  contact point at ψ = θ_t, loaded by F
        |.'
        P_E  (θ_t = 180°)

Library angles are radians; CSV columns and table angles degrees. The package is the library's:
it never imports the paper's reproduction (rslip.paper) or the CLI.
"""
