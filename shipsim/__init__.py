"""shipsim's application layer: the ``shipsim`` command line and the jobs it runs.

The packages below it do the work: :mod:`physics` (the plant and its kernels), :mod:`ship_env`
(the Gymnasium environments) and :mod:`agents` (baselines, training, evaluation). This package
only parses arguments, calls them and writes their results; nothing below imports it.
"""

from __future__ import annotations

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("shipsim")
except PackageNotFoundError:  # pragma: no cover - a source tree that is not installed
    __version__ = "0+unknown"

__all__ = ["__version__"]
