"""The compiled kernels (:mod:`estimator._kernels`, Cython), or None when they are not built.

``pip install`` builds them (setuptools runs Cython; a C compiler is needed). Run from a source tree
that was not installed, or with ``REPLAY_PURE_PYTHON=1``, the estimator uses the numpy references
instead: the same results (the tests pin the two together), only slower.
"""

from __future__ import annotations

import logging
import os
from types import ModuleType

log = logging.getLogger(__name__)


def _load() -> ModuleType | None:
    if os.environ.get("REPLAY_PURE_PYTHON"):
        return None
    try:
        from estimator import _kernels
    except ModuleNotFoundError:
        log.warning("the compiled estimator kernels are not built (pip install -e .): the numpy "
                    "reference path runs instead, same results, slower")
        return None
    return _kernels


kernels: ModuleType | None = _load()
