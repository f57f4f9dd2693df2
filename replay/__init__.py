"""replay: turn a drive log into a Rerun recording of the extended HSS+HMM driver-behaviour estimate.

Notebook use: ``replay.estimate(path)`` (a pandas DataFrame per frame), ``replay.analyse(path)``
(every table of the drive), ``replay.open_drive(path)`` and ``replay.iter_frames(path)`` (see
:mod:`replay.api`).
They are loaded on first use so that ``import replay`` (and the CLI's start-up) stays light.
"""

from __future__ import annotations

import logging
from typing import Any

logging.getLogger(__name__).addHandler(logging.NullHandler())

__all__ = ["analyse", "estimate", "iter_blocks", "iter_frames", "open_drive"]


def __getattr__(name: str) -> Any:
    if name in __all__:
        from replay import api

        return getattr(api, name)
    raise AttributeError(f"module 'replay' has no attribute {name!r}")
