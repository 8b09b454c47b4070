"""MuJoCo's warnings as errors, and no MUJOCO_LOG.TXT in the working directory.

MuJoCo reports trouble (NaN, inf or huge values in the controls or accelerations, a full contact
buffer, bad inertia) by a warning: its default handler prints it and appends it to
MUJOCO_LOG.TXT in the working directory, and the simulation goes on (after a bad acceleration
it resets the state). :func:`mujoco_warnings_as_errors` installs a handler that collects the
messages instead, and the simulator stops at the first one with :class:`MujocoWarning`. A handler
must not raise (an exception inside MuJoCo's callback aborts the process), so the check is the
caller's: :meth:`Watch.check` after each step.

The handler is process-wide (MuJoCo has one); the previous one is restored on exit. Runs in
several threads of one process share it.
"""
from __future__ import annotations

import contextlib
import threading

import mujoco

_LOCK = threading.Lock()


class MujocoWarning(RuntimeError):
    """MuJoCo warned: the simulation is not to be trusted."""


class Watch:
    """The messages MuJoCo sent while the watch was installed."""

    def __init__(self, what: str):
        self.what = what
        self.messages: list[str] = []

    def check(self, when: str = "") -> None:
        """Raise :class:`MujocoWarning` with the first message, if there is one."""
        if self.messages:
            at = f" ({when})" if when else ""
            raise MujocoWarning(f"{self.what}: MuJoCo warned{at}: {self.messages[0]}")


@contextlib.contextmanager
def mujoco_warnings_as_errors(what: str):
    """Collect MuJoCo's warnings while the block runs; raise :class:`MujocoWarning` at the end if
    any came (and inside the block wherever the caller calls ``watch.check()``).

    Yields the :class:`Watch`.
    """
    watch = Watch(what)
    with _LOCK:
        previous = mujoco.get_mju_user_warning()
        mujoco.set_mju_user_warning(watch.messages.append)
    try:
        yield watch
        watch.check()
    finally:
        with _LOCK:
            mujoco.set_mju_user_warning(previous)
