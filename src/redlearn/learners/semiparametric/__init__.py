"""A semiparametric inverse dynamics (Camoriano et al. 2016): the rigid-body model with its
inertial parameters learnt by recursive least squares (:mod:`.kernels`), plus an SSGPR of the
residual (:mod:`.model`), saved without pickle (:mod:`.io`)."""

from redlearn.learners.semiparametric.model import SemiparametricID

__all__ = ["SemiparametricID"]
