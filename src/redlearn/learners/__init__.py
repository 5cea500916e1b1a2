"""Learners of the thesis: LWPR (§2.1.4) and XCSF (§2.1.5), behind one estimator API, and the
wrappers that make them the task models (§3.1) and dynamics models (§3.2) of the control loop;
beside them SSGPR, incremental sparse spectrum GP regression (Gijsberts & Metta 2013; not in
the thesis), with the same estimator API.

The learners learn incrementally (``update`` one sample, ``partial_fit`` a stream in order),
predict (``predict``) and give Jacobians (``predict_J``), and save/load without pickle. Each is
a package (:mod:`redlearn.learners.lwpr`, :mod:`redlearn.learners.xcsf`,
:mod:`redlearn.learners.ssgpr`) whose numba kernels share one on-disk cache stamp mechanism
(:mod:`redlearn.numba_cache`). The names below are imported lazily: importing a
learner loads its compiled kernels.
"""

from redlearn.lazy import lazy_attributes

_LAZY = {
    "LWPR": "redlearn.learners.lwpr",
    "XCSF": "redlearn.learners.xcsf",
    "SSGPR": "redlearn.learners.ssgpr",
    "LWPRTaskModel": "redlearn.learners.kinematic_models",
    "ScaledLWPRTaskModel": "redlearn.learners.kinematic_models",
    "XCSFTaskModel": "redlearn.learners.kinematic_models",
    "LWPRDynamicsModel": "redlearn.learners.dynamics_models",
    "XCSFDynamicsModel": "redlearn.learners.dynamics_models",
}
__all__ = sorted(_LAZY)
__getattr__, __dir__ = lazy_attributes(__name__, _LAZY)
