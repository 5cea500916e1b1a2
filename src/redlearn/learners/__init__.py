"""Learners of the thesis: LWPR (§2.1.4) and XCSF (§2.1.5), behind one estimator API.

Both learn incrementally (``update`` one sample, ``partial_fit`` a stream in order), predict
(``predict``) and give Jacobians (``predict_J``), and save/load without pickle. They are
imported lazily: their modules compile numba kernels on first use.
"""

from importlib import import_module

_LAZY = {"LWPR": "redlearn.learners.lwpr", "XCSF": "redlearn.learners.xcsf"}

__all__ = sorted(_LAZY)


def __getattr__(name: str):
    if name in _LAZY:
        return getattr(import_module(_LAZY[name]), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
