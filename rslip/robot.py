"""Physical robots: RHex-style hexapods whose legs a template stands for (section 7).

A :class:`Robot` holds SI quantities; a model with a declared robot mapping turns it into its
parameters (:meth:`rslip.params.Params.from_robot`). ``k_t`` is the model's torsion stiffness:
one tripod's three legs in parallel, three times one leg's (section 7).
"""
from __future__ import annotations

from dataclasses import dataclass, fields

from rslip.params import positive

#: standard gravity used for the robot presets, m/s²
G_SI = 9.81


@dataclass(frozen=True)
class Robot:
    """An RHex-style robot, SI units: kg, m, N m/rad, m/s².

    Attributes:
        name: preset name.
        mass: body mass [kg]. body_length, body_width, body_height: body box [m].
        radius: leg rim radius r [m]. bar: bar length l from hip to spring point [m].
        k_t: torsion stiffness of one tripod [N m/rad]. g: gravity [m/s²].
    """

    name: str
    mass: float
    body_length: float
    body_width: float
    body_height: float
    radius: float
    bar: float
    k_t: float
    g: float = G_SI

    def __post_init__(self):
        for f in fields(self):
            if f.name != "name":
                object.__setattr__(self, f.name, positive(f"robot {self.name}: {f.name}", getattr(self, f.name)))
        if self.bar >= 2 * self.radius:
            raise ValueError(f"robot {self.name}: the bar ({self.bar:g} m) must be shorter than the rim's diameter "
                             f"({2 * self.radius:g} m)")

    @classmethod
    def preset(cls, name: str) -> Robot:
        """A robot preset by name (``"rhex2014"``: Huang et al. 2014, table 3); see :func:`robot`."""
        return robot(name)


ROBOTS = {
    # Huang et al. 2014, table 3
    "rhex2014": Robot(name="rhex2014", mass=6.884, body_length=0.47, body_width=0.23, body_height=0.17,
                      radius=0.075, bar=0.082, k_t=22.8),
}


def robot(name: str) -> Robot:
    """A robot preset by name; ValueError naming the preset when unknown."""
    if name not in ROBOTS:
        raise ValueError(f"unknown robot preset {name!r}; available: {', '.join(ROBOTS)}")
    return ROBOTS[name]
