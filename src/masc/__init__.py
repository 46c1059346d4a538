"""MASC: a toolbox for cooperative teams of UAVs.

Five toolboxes (formation control, VisDet vision, CBBA tasking, target search, air-net coverage) share one
simulation core: pure vehicle models, a network model that is the only code to see every position, one
run loop, and run folders that every face (CLI, UI, benchmarks) reads.
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("masc")
except PackageNotFoundError:  # running from a source tree that is not installed
    __version__ = "0.0.0+src"

__all__ = ["__version__"]
