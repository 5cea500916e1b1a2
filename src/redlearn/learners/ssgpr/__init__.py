"""SSGPR, incremental sparse spectrum Gaussian process regression (Gijsberts & Metta 2013): the
estimator (:mod:`.model`), its numba kernels (:mod:`.kernels`), the marginal-likelihood fit of
its hyperparameters (:mod:`.hyper`) and the file format (:mod:`.io`)."""

from redlearn.learners.ssgpr.model import SSGPR

__all__ = ["SSGPR"]
