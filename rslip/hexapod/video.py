"""Rendering a run to .mp4 or .gif, frame by frame (frames are streamed to the file, not held).

Needs OpenGL: MUJOCO_GL=egl (the default set by :mod:`rslip.hexapod.build` without a display) or
osmesa; .mp4 needs the imageio-ffmpeg package.
"""
from __future__ import annotations

import importlib.util
import os
from pathlib import Path

import imageio.v2 as iio

from rslip.hexapod.build import mujoco

#: the video formats, by file suffix
SUFFIXES = (".mp4", ".gif")


class VideoError(RuntimeError):
    """The video cannot be written (suffix, codec or OpenGL); the message says why."""


def check_video_path(path) -> Path:
    """The video path, if its suffix is one of :data:`SUFFIXES` and its encoder is installed."""
    p = Path(path)
    if p.suffix.lower() not in SUFFIXES:
        raise VideoError(f"{path}: a video must end in .mp4 or .gif")
    if p.suffix.lower() == ".mp4":
        if importlib.util.find_spec("imageio_ffmpeg") is None:  # checked before any work
            raise VideoError("writing .mp4 needs the imageio-ffmpeg package (pip install imageio-ffmpeg); "
                             "or write a .gif")
    return p


class Recorder:
    """Renders the ``side`` camera of ``model`` into ``path`` at ``fps`` frames per second.

    Args:
        model: the MuJoCo model. path: .mp4 or .gif. size: (width, height), pixels (.mp4: multiples
            of 16). fps: frames per second of simulated time.

    Use :meth:`capture` with the data each frame and :meth:`close` at the end (or ``with``).
    """

    def __init__(self, model, path, *, size: tuple[int, int] = (640, 368), fps: int = 30):
        self.path = check_video_path(path)
        w, h = size
        try:
            self.renderer = mujoco.Renderer(model, height=h, width=w)
        except Exception as e:  # noqa: BLE001 - any GL failure
            raise VideoError(f"no OpenGL context ({type(e).__name__}: {e}); set MUJOCO_GL=egl or MUJOCO_GL=osmesa "
                             f"before mujoco is first imported (MUJOCO_GL is {os.environ.get('MUJOCO_GL')!r})"
                             ) from None
        self.camera = model.camera("side").id
        self.fps = fps
        self.frames = 0
        self.path.parent.mkdir(parents=True, exist_ok=True)
        kw = {"duration": 1000.0 / fps, "loop": 0} if self.path.suffix.lower() == ".gif" else {"fps": fps}
        self.writer = iio.get_writer(self.path, **kw)

    def capture(self, data) -> None:
        """Render the current state and append it to the file."""
        self.renderer.update_scene(data, camera=self.camera)
        self.writer.append_data(self.renderer.render())
        self.frames += 1

    def close(self) -> None:
        """Finish the file and free the renderer."""
        self.writer.close()
        self.renderer.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
