"""LWPR (thesis §2.1.4): the estimator (:mod:`.model`), its numba kernels (:mod:`.kernels`), the
receptive-field record layout they share (:mod:`.layout`) and the file format (:mod:`.io`)."""

from redlearn.learners.lwpr.model import LWPR

__all__ = ["LWPR"]
