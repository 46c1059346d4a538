"""Sweeps: one toolbox scenario over a parameter grid or random draws and seeds, run in parallel.

``masc sweep SPEC.yaml --out DIR`` (see docs/sweeps.md): :mod:`masc.sweeps.spec` reads and expands the spec,
:mod:`masc.sweeps.worker` runs one run through the toolbox registry, :mod:`masc.sweeps.executors` runs them
on a local process pool or a Dask cluster, :mod:`masc.sweeps.engine` writes the resumable table and
:mod:`masc.sweeps.summary` the per-field statistics and figures.
"""
