"""What a run leaves for people to read: the demo's report, plots, animations, benchmarks and sweeps.

:mod:`~harness.outputs.report` (the demo, with :mod:`~harness.outputs.model_report`
and :mod:`~harness.outputs.platform_report`), :mod:`~harness.outputs.plots` and
:mod:`~harness.outputs.platform_plots`, :mod:`~harness.outputs.animate` (the HTML
player) and :mod:`~harness.outputs.animation_gif`, :mod:`~harness.outputs.bench`
(with its MuJoCo peer, :mod:`~harness.outputs.mujoco_models`) and
:mod:`~harness.outputs.sweep` (parameter studies on Dask).
"""
