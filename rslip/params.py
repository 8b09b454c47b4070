"""Model parameters: frozen, validated dataclasses, dimensionless groups and robot presets.

Units: the dataclasses hold physical values in any consistent unit system; the dimensionless
analysis of the paper (section 4.3) is the special case m = g = 1 and l0 = 2r = 1 (R-SLIP) or
l0 = 1 (SLIP). Dimensionless groups: k̃_t = k_t/(m g l0), k̃ = k l0/(m g), ṽ = v/sqrt(g l0),
and the R-SLIP's equivalent linear stiffness k10% (eq. 18-20).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: the robot's bar-to-radius ratio (table 3: l = 0.082 m, r = 0.075 m), the default l/r
DEFAULT_L_OVER_R = 0.082 / 0.075
#: standard gravity used for the robot presets, m/s²
G_SI = 9.81


def _positive(name: str, value) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None
    if not math.isfinite(v) or v <= 0:
        raise ValueError(f"{name} must be a positive finite number, got {value!r}")
    return v


def check_angle(name: str, value: float, *, degrees: bool = False) -> float:
    """Validate a touchdown or landing angle in [0, π/2] (or [0°, 90°] with ``degrees``)."""
    v = float(value)
    hi = 90.0 if degrees else math.pi / 2
    unit = "°" if degrees else " rad"
    if not math.isfinite(v) or v < 0 or v > hi + 1e-12:
        raise ValueError(f"{name} must lie in [0, {hi:g}]{unit}, got {value!r}")
    return v


def k10_per_kt(l: float, r: float) -> float:
    """k10% / k_t for a rim radius r and bar length l (eq. 18-20), in 1/length².

    Raises ValueError when the k10% configuration of figure 4 does not exist for l/r.
    """
    l0 = 2 * r
    if not 0 < l < l0:
        raise ValueError(f"l/r must lie in (0, 2) for the k10% rule, got {l / r!r}")
    la = math.sqrt(l0**2 - l**2)
    lb = 0.9 * l0
    c = (l**2 + la**2 - lb**2) / (2 * l * la)
    if not -1 < c < 1:
        raise ValueError(f"the k10% configuration (eq. 18) does not exist for l/r = {l / r:.4g}")
    phi10 = math.acos(c)
    f_per_kt = lb * (math.pi / 2 - phi10) / (l * la * math.sin(phi10))  # eq. (19)
    return f_per_kt / (0.1 * l0)  # eq. (20)


@dataclass(frozen=True)
class RSlipParams:
    """R-SLIP parameters (figure 1(a)): mass m, gravity g, rim radius r, bar length l, torsion
    stiffness k_t [torque/rad]. Validated at construction: all positive, l/r < 2."""

    m: float
    g: float
    r: float
    l: float
    k_t: float
    model = "rslip"
    label = "R-SLIP"
    figure_k_name = "k10_tilde"  # the stiffness on the paper's figure axes
    figure_k_tex = r"$\tilde k_{10\%}$"

    def __post_init__(self):
        for f in ("m", "g", "r", "l", "k_t"):
            object.__setattr__(self, f, _positive(f, getattr(self, f)))
        if self.l >= 2 * self.r:
            raise ValueError("l/r must be below 2 (the mass cannot lie on the rim otherwise), "
                             f"got {self.l / self.r:.10g}")

    @classmethod
    def dimensionless(cls, *, kt_tilde: float | None = None, k10_tilde: float | None = None,
                      l_over_r: float = DEFAULT_L_OVER_R) -> "RSlipParams":
        """m = g = 1, l0 = 2r = 1, from k̃_t or k̃10% (exactly one) and l/r."""
        l_over_r = _positive("l_over_r", l_over_r)
        if l_over_r >= 2:
            raise ValueError(f"l_over_r must be below 2 (no natural configuration otherwise), got {l_over_r:g}")
        r = 0.5
        l = l_over_r * r
        if (kt_tilde is None) == (k10_tilde is None):
            raise ValueError("give exactly one stiffness: k10_tilde (k) or kt_tilde")
        if kt_tilde is not None:
            kt = _positive("kt_tilde", kt_tilde)
        else:
            kt = _positive("k10_tilde", k10_tilde) / k10_per_kt(l, r)
        return cls(m=1.0, g=1.0, r=r, l=l, k_t=kt)

    @classmethod
    def from_figure_k(cls, k: float | None, *, kt_tilde: float | None = None,
                      l_over_r: float | None = None) -> "RSlipParams":
        """Dimensionless parameters from the stiffness on the paper's figure axes (k̃10%), or
        from k̃_t directly."""
        kw = {} if l_over_r is None else {"l_over_r": l_over_r}
        return cls.dimensionless(k10_tilde=k, kt_tilde=kt_tilde, **kw)

    @property
    def l0(self) -> float:
        """Rest length of the equivalent linear spring, l0 = 2r."""
        return 2 * self.r

    @property
    def l_over_r(self) -> float:
        return self.l / self.r

    @property
    def phi0(self) -> float:
        """Natural spring angle, cos φ0 = l/(2r), rad."""
        return math.acos(self.l / (2 * self.r))

    @property
    def kt_tilde(self) -> float:
        return self.k_t / (self.m * self.g * self.l0)

    @property
    def k10(self) -> float:
        """Equivalent linear stiffness k10% (eq. 18-20), force/length."""
        return self.k_t * k10_per_kt(self.l, self.r)

    @property
    def k10_tilde(self) -> float:
        return self.k10 * self.l0 / (self.m * self.g)

    @property
    def figure_k(self) -> float:
        """The stiffness on the paper's figure axes: k̃10%."""
        return self.k10_tilde

    def vector(self, names) -> np.ndarray:
        return _vector(self, names)


@dataclass(frozen=True)
class SlipParams:
    """SLIP parameters (figure 1(b)): mass m, gravity g, leg rest length l0, stiffness k."""

    m: float
    g: float
    l0: float
    k: float
    model = "slip"
    label = "SLIP"
    figure_k_name = "k_tilde"
    figure_k_tex = r"$\tilde k$"

    def __post_init__(self):
        for f in ("m", "g", "l0", "k"):
            object.__setattr__(self, f, _positive(f, getattr(self, f)))

    @classmethod
    def dimensionless(cls, *, k_tilde: float) -> "SlipParams":
        """m = g = l0 = 1 and k̃."""
        return cls(m=1.0, g=1.0, l0=1.0, k=_positive("k_tilde", k_tilde))

    @classmethod
    def from_figure_k(cls, k: float | None, **kw) -> "SlipParams":
        """Dimensionless parameters from the stiffness on the paper's figure axes (k̃)."""
        extra = [name for name, v in kw.items() if v is not None]
        if extra:
            raise ValueError(f"the SLIP has no parameter {', '.join(extra)}; give its stiffness k")
        if k is None:
            raise ValueError("the SLIP needs its stiffness k (k̃)")
        return cls.dimensionless(k_tilde=k)

    @property
    def k_tilde(self) -> float:
        return self.k * self.l0 / (self.m * self.g)

    @property
    def figure_k(self) -> float:
        return self.k_tilde

    def vector(self, names) -> np.ndarray:
        return _vector(self, names)


Params = RSlipParams | SlipParams
PARAMS = {"rslip": RSlipParams, "slip": SlipParams}


def _vector(params, names) -> np.ndarray:
    try:
        return np.array([getattr(params, n) for n in names], dtype=float)
    except AttributeError as e:
        raise ValueError(f"{type(params).__name__} has no parameter {e.name!r} that the model needs") from None


def params_for(model: str, k: float | None, **kw) -> Params:
    """Dimensionless parameters of ``model`` from the figure-axis stiffness k (k̃10% or k̃);
    model-specific keywords (R-SLIP: ``kt_tilde``, ``l_over_r``) are passed on."""
    if model not in PARAMS:
        raise ValueError(f"unknown model {model!r}; available: {', '.join(PARAMS)}")
    return PARAMS[model].from_figure_k(k, **kw)


def speed_scale(params: Params) -> float:
    """sqrt(g l0): the speed unit of ṽ."""
    return math.sqrt(params.g * params.l0)


def time_scale(params: Params) -> float:
    """sqrt(l0/g): the time unit of the dimensionless analysis."""
    return math.sqrt(params.l0 / params.g)


def beta_slip_from_rslip(beta_rslip):
    """SLIP landing angle with the R-SLIP's touchdown geometry (section 4.2), rad."""
    return np.pi / 4 + np.asarray(beta_rslip) / 2


def beta_rslip_from_slip(beta_slip):
    """Inverse of :func:`beta_slip_from_rslip`, rad."""
    return 2 * (np.asarray(beta_slip) - np.pi / 4)


@dataclass(frozen=True)
class Robot:
    """An RHex-style robot (table 3), SI units: kg, m, N m/rad.

    ``k_t`` is the model's torsion stiffness: three times one leg's (one tripod), section 7.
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
        for f in ("mass", "body_length", "body_width", "body_height", "radius", "bar", "k_t", "g"):
            object.__setattr__(self, f, _positive(f, getattr(self, f)))

    def rslip(self) -> RSlipParams:
        return RSlipParams(m=self.mass, g=self.g, r=self.radius, l=self.bar, k_t=self.k_t)

    def slip(self) -> SlipParams:
        """The SLIP template of the robot: leg l0 = 2r with the R-SLIP's k10%."""
        p = self.rslip()
        return SlipParams(m=self.mass, g=self.g, l0=p.l0, k=p.k10)

    def params(self, model: str) -> Params:
        templates = {"rslip": self.rslip, "slip": self.slip}
        if model not in templates:
            raise ValueError(f"unknown model {model!r} for a robot; available: {', '.join(templates)}")
        return templates[model]()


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
