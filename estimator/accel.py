"""The compiled kernels (:mod:`estimator._kernels`, Cython), or None when they are not built.

``pip install`` builds them (setuptools runs Cython; a C compiler is needed). Run from a source tree
that was not installed, or with ``REPLAY_PURE_PYTHON=1``, the estimator uses the numpy references
instead: the same results (the tests pin the two together), only slower.
"""

from __future__ import annotations

import importlib
import logging
import os
from types import ModuleType

log = logging.getLogger(__name__)


def _load(name: str) -> ModuleType | None:
    if os.environ.get("REPLAY_PURE_PYTHON"):
        return None
    try:
        return importlib.import_module(f"estimator.{name}")
    except ModuleNotFoundError:
        log.warning("the compiled estimator kernel %s is not built (pip install -e .): the numpy "
                    "reference path runs instead, same results, slower", name)
        return None


#: The forward recursion and the carry posterior (estimator/_kernels.pyx).
kernels: ModuleType | None = _load("_kernels")
#: The CSS filter (estimator/_css_kernel.pyx).
css_kernel: ModuleType | None = _load("_css_kernel")
