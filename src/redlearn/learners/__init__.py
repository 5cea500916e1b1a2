"""Learners of the thesis: LWPR (§2.1.4) and XCSF (§2.1.5), behind one estimator API.

Both learn incrementally (``update`` one sample, ``partial_fit`` a stream in order), predict
(``predict``) and give Jacobians (``predict_J``), and save/load without pickle.
"""


# LWPR, imported lazily (its module loads the numba kernels). Chains any __getattr__ defined
# above, so other learners can export themselves the same way.
def _lwpr_getattr(name: str, _previous=globals().get("__getattr__")):  # noqa: B008
    if name == "LWPR":
        from redlearn.learners.lwpr import LWPR

        return LWPR
    if _previous is not None:
        return _previous(name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


__getattr__ = _lwpr_getattr


# XCSF, imported lazily too (its modules load numba kernels); chains the __getattr__ above.
def _xcsf_getattr(name: str, _previous=globals().get("__getattr__")):  # noqa: B008
    if name == "XCSF":
        from redlearn.learners.xcsf import XCSF

        return XCSF
    if _previous is not None:
        return _previous(name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


__getattr__ = _xcsf_getattr
