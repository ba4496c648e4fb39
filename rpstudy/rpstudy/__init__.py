"""Parameter studies of the RP manipulator FMUs on Dask distributed.

A study is a list of samples (start values by variable name); each sample is one co-simulation
run in FMPy, reduced to the peak |value| and the final value of the requested outputs. The FMU
reaches each Dask worker once (as bytes, through a worker plugin), is extracted there once, and
every worker process keeps one FMPy instance that it resets between samples.

Modules: `design` (grids, distributions, draws), `runner` (one FMPy instance running samples),
`cluster` (the worker plugin, the task, connecting to a scheduler), `study` (submitting a study,
writing and resuming its CSV), `claim` (the start-angle study of the README), `bench` (samples
per second), `cli` (``python -m rpstudy``).
"""

__version__ = "0.1.0"
