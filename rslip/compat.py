"""Deprecated spellings of earlier releases: one warning helper, so each old name keeps working
for one release and says what replaces it (a :class:`DeprecationWarning` at the caller's line)."""
from __future__ import annotations

import warnings


class RslipDeprecationWarning(DeprecationWarning):
    """A deprecated spelling of rslip's own API (the tests turn it into an error, pyproject.toml)."""


#: marks a keyword that was not given (None is a valid value of some keywords)
UNSET = object()


def deprecated(message: str, *, stacklevel: int = 3) -> None:
    """Warn that a spelling is deprecated (``stacklevel`` 3: the caller of the deprecated API)."""
    warnings.warn(message, RslipDeprecationWarning, stacklevel=stacklevel)


def renamed(func: str, old: str, new: str, old_value, new_value, default):
    """The value of keyword ``new`` of ``func``, also given by its old name ``old`` (deprecated).

    ``old_value`` is :data:`UNSET` when the old name was not used; ``new_value`` is ``default``
    when the new name was not given. Giving both is an error naming them.
    """
    if old_value is UNSET:
        return new_value
    deprecated(f"{func}({old}=...) is deprecated; use {new}=...", stacklevel=4)
    if new_value is not default and new_value != default:
        raise TypeError(f"{func}: give {new} or {old} (deprecated), not both")
    return old_value
