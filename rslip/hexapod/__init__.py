"""An RHex-style hexapod in MuJoCo, run open-loop on a gait file (section 7's anchor).

Modules, one concern each (this package imports none of them, so the light ones load without
MuJoCo):

* :mod:`rslip.hexapod.design`: the simulated robot's modelling choices (:class:`~rslip.hexapod.design.HexapodSpec`)
  and its leg and body geometry (numpy only).
* :mod:`rslip.hexapod.terrain`: a rough floor (a height field of seeded node heights; numpy only).
* :mod:`rslip.hexapod.build`: the MuJoCo model, built with ``mujoco.MjSpec`` (plane or height field).
* :mod:`rslip.hexapod.command`: the hip command of a gait file at any time.
* :mod:`rslip.hexapod.simulate`: the run (:func:`~rslip.hexapod.simulate.simulate`), open loop on
  the gait file or under a feedback command (:mod:`rslip.feedback`).
* :mod:`rslip.hexapod.stats`: the run's summary and its profiles over model periods.
* :mod:`rslip.hexapod.video`: rendering a run to .mp4 or .gif.
* :mod:`rslip.hexapod.warn`: MuJoCo's warnings as errors (no MUJOCO_LOG.TXT).

Units: SI (s, m, kg, N, rad); summaries in degrees where the key says ``_deg``.
"""
