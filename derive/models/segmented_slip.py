r'''Segmented-leg SLIP: a point mass at the hip of a two-segment leg with a knee torsion spring
(Rummel and Seyfarth 2008, "Stable running with segmented legs", IJRR).

The point mass m sits at the hip of a massless leg of two rigid segments, thigh l1 (hip to knee)
and shank l2 (knee to foot), joined at the knee by a torsion spring of stiffness c that is at
rest at the knee angle phi0. The point foot pivots on the ground::

                    m   hip, (x, z) = (-L cos(psi), L sin(psi))
                   /:
              l1  / :
                 /  :  L: hip -> foot distance, L^2 = l1^2 + l2^2 - 2 l1 l2 cos(phi)
         knee   o   :
      (c, phi0)  \  :  phi: knee angle between thigh and shank (pi: stretched knee)
               l2 \ :
             psi   \:
      --------------*------- ground, point foot at the origin

The coordinates are the SLIP's: the hip -> foot distance L and the leg angle psi of the foot ->
hip line from the horizontal, behind the foot. The knee angle follows from L by the law of
cosines, phi(L) = acos((l1^2 + l2^2 - L^2) / (2 l1 l2)), and the spring energy is
c (phi(L) - phi0)^2 / 2, so the leg force along the foot -> hip line is
F(L) = c (phi0 - phi) dphi/dL with the knee leverage dphi/dL = L / (l1 l2 sin(phi)): a nonlinear
leg spring (softening for a bent rest knee, phi0 > pi/2), whose leverage is singular at the
stretched knee (phi = pi, L = l1 + l2) and at the folded knee (phi = 0, L = |l1 - l2|).
The ground force lies along the foot -> hip line (massless leg, pin joints, no hip torque).

Rest length l0 = sqrt(l1^2 + l2^2 - 2 l1 l2 cos(phi0)), the hip -> foot distance at the rest
knee angle. Touchdown: L = l0 (knee at phi0) and psi = beta, touchdown height l0 sin(beta).
Lift-off: L back at l0 while lengthening (the knee back at its rest angle, zero leg force).

Dimensionless analysis: m = g = 1 and the length scale is the stretched leg l1 + l2 = 1
(not l0, which moves with phi0); defaults l1 = l2 = 0.5 and phi0 = 2.5 rad (143 deg), a
moderately bent knee as in running legs: l0 = sin(1.25) = 0.949, far enough from the stretched
knee (sin(phi0) = 0.60) that the leverage stays moderate over a stance, bent enough that the
force-length curve is visibly nonlinear. The figure stiffness is the equivalent linear
stiffness at rest in the SLIP's units, k_tilde = k_eq l0 / (m g) with
k_eq = dF/dL at L = l0 = c (l0 / (l1 l2 sin(phi0)))^2; it sets c and equals the SLIP's k_tilde
for small compressions only: at the defaults the leg softens strongly, F / (k_eq (l0 - L)) is
0.79 at L = 0.93 and 0.31 at L = 0.76, so it runs at larger k_tilde than the SLIP.
'''
import sympy as sp

from derive.model import Group, Guard, Model, Quantity, Relation

L, psi = sp.symbols("L psi")
L_dot, psi_dot = sp.symbols("L_dot psi_dot")
m, g, l1, l2, c, phi0 = sp.symbols("m g l1 l2 c phi0", positive=True)
beta = sp.Symbol("beta")

knee = sp.acos((l1**2 + l2**2 - L**2) / (2 * l1 * l2))  # knee angle from L (law of cosines)
l0 = sp.sqrt(l1**2 + l2**2 - 2 * l1 * l2 * sp.cos(phi0))  # rest length: hip -> foot at phi0
lseg = l1 + l2  # the stretched leg, the length scale

x = -L * sp.cos(psi)
z = L * sp.sin(psi)

T = sp.Rational(1, 2) * m * (L_dot**2 + L**2 * psi_dot**2)
V = sp.Rational(1, 2) * c * (knee - phi0) ** 2 + m * g * L * sp.sin(psi)

k_eq = c * (l0 / (l1 * l2 * sp.sin(phi0))) ** 2  # dF/dL at rest, F = -dV/dL

MODEL = Model(
    name="segmented_slip",
    doc=__doc__,
    coordinates=(
        Quantity(L, "leg length, foot to hip (mass)", "length"),
        Quantity(psi, "leg angle (foot -> hip line) from the horizontal, behind the foot", "rad"),
    ),
    rates=(
        Quantity(L_dot, "rate of L", "length/time"),
        Quantity(psi_dot, "rate of psi", "rad/time"),
    ),
    params=(
        Quantity(m, "point mass", "mass", default=1.0),
        Quantity(g, "gravitational acceleration", "length/time^2", default=1.0),
        Quantity(l1, "thigh length, hip to knee", "length", default=0.5),
        Quantity(l2, "shank length, knee to foot", "length", default=0.5),
        Quantity(c, "knee torsion spring stiffness", "mass length^2/time^2/rad"),
        Quantity(phi0, "rest angle of the knee spring (pi: stretched)", "rad", default=2.5),
    ),
    mass=m,
    gravity=g,
    mass_position=(x, z),
    contact_x=sp.Integer(0),
    kinetic_energy=T,
    potential_energy=V,
    landing_angle=beta,
    touchdown_coordinates=(l0, beta),
    liftoff_guard=L - l0,
    leg_guards=(
        Guard(z / lseg, "height of the hip above the ground / (l1 + l2)"),
        # the knee leverage L / (l1 l2 sin(phi)) is singular where sin(phi) = 0:
        # 4 l1^2 l2^2 sin(phi)^2 = ((l1 + l2)^2 - L^2) (L^2 - (l1 - l2)^2)
        Guard((lseg - L) / lseg, "stretched knee: (l1 + l2 - L) / (l1 + l2)"),
        Guard((L**2 - (l1 - l2) ** 2) / lseg**2, "folded knee: (L^2 - (l1 - l2)^2) / (l1 + l2)^2"),
    ),
    label="segmented-leg SLIP",
    length_scale=lseg,
    relations=(Relation(sp.pi - phi0, "phi0 < pi (a bent rest knee)"),),
    groups=(
        Group("l0", l0, "length", "rest length, hip -> foot at the rest knee angle"),
        Group("c_tilde", c / (m * g * lseg), "1", "dimensionless knee stiffness c / (m g (l1 + l2))", sets=c),
        Group("k_eq", k_eq, "mass/time^2", "equivalent linear leg stiffness at rest, c (l0 / (l1 l2 sin phi0))^2"),
        Group("k_tilde", k_eq * l0 / (m * g), "1", "dimensionless equivalent stiffness k_eq l0 / (m g)", sets=c),
    ),
    figure_stiffness="k_tilde",
    figure_stiffness_tex=r"$\tilde k_{eq}$",
)
