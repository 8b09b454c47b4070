"""The outcome of a stride: one enum for the accurate stride, the batched engine, its C kernel,
the fixed-point solvers, the controllers and every file and JSON output.

:class:`Status` is an :class:`enum.IntEnum`. Its integer values are the codes of the batched
engine's arrays, of the C kernel and of the NetCDF ``reason`` variables (``flag_values`` /
``flag_meanings``); its ``str()`` is the lowercase reason written in JSON and text outputs
(``"ok"``, ``"spring_tension"``, …). The members are in the order the checks run: spring
tension at touchdown, then the singular leg and the missing lift-off in stance, then the
backward lift-off (eq. 15) and the low apex (eq. 16) in flight (docs/conventions.md); the
last, a ground that would pull at touchdown (a torqued model's second touchdown check, after
the spring tension), came later and keeps the earlier members' codes.
"""
from __future__ import annotations

import enum
import warnings

from rslip.compat import RslipDeprecationWarning


class Status(enum.IntEnum):
    """Why a stride (or a run of strides) ended.

    ``Status(2)``, ``Status("singular_leg")`` and ``Status.SINGULAR_LEG`` are the same member;
    ``int(s)`` is the code, ``str(s)`` and ``s.reason`` the lowercase reason.
    """

    #: the stride succeeded (for a run of strides: the cap was reached)
    OK = 0
    #: the touchdown would stretch the spring
    SPRING_TENSION = 1
    #: a leg guard reached zero (figure 3(c)/(d); for the SLIP the mass at the ground), a stall,
    #: or rates beyond bound
    SINGULAR_LEG = 2
    #: no lift-off within the stance time limit
    NO_LIFTOFF = 3
    #: lift-off with no forward speed (eq. 15)
    BACKWARD_LIFTOFF = 4
    #: the flight's apex does not clear the next touchdown height (eq. 16)
    APEX_TOO_LOW = 5
    #: the touchdown would need the ground to pull on the foot: a hip torque's reaction makes the
    #: vertical ground force negative (or about to turn negative) at touchdown; a touchdown check,
    #: after the spring tension (its code follows the earlier members')
    GROUND_PULL = 6

    @property
    def reason(self) -> str:
        """The lowercase reason, as written in JSON, text and NetCDF ``flag_meanings``."""
        return self.name.lower()

    @property
    def ok(self) -> bool:
        """Whether this is :attr:`OK`."""
        return self is Status.OK

    def __str__(self) -> str:
        return self.reason

    def __format__(self, spec: str) -> str:
        return format(self.reason, spec)

    def _equals(self, other):
        if isinstance(other, str):  # the reason strings of earlier releases, for one release
            warnings.warn(f"comparing a Status with the string {other!r} is deprecated; compare with "
                          f"Status.{self.name} or use str(status)", RslipDeprecationWarning, stacklevel=3)
            return self.reason == other
        return int.__eq__(self, other)

    def __eq__(self, other):
        return self._equals(other)

    def __ne__(self, other):
        eq = self._equals(other)
        return eq if eq is NotImplemented else not eq

    __hash__ = int.__hash__

    @classmethod
    def _missing_(cls, value):
        if isinstance(value, str):
            for member in cls:
                if member.reason == value:
                    return member
        return None

    @classmethod
    def reasons(cls) -> tuple[str, ...]:
        """The reasons in code order: ``reasons()[code]`` is the reason of ``code``."""
        return tuple(m.reason for m in cls)
