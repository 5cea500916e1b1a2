"""XCSF (thesis §2.1.5): the estimator (:mod:`.model`) over numba kernels: population arrays
(:mod:`.population`), conditions (:mod:`.conditions`), RLS predictions (:mod:`.rls`), the
learning step (:mod:`.core`), GA (:mod:`.ga`), deletion (:mod:`.deletion`), compaction
(:mod:`.compaction`), the one-sample fast path (:mod:`.single`), parameters (:mod:`.params`),
random numbers (:mod:`.rng`), the file format (:mod:`.serialisation`) and the protocol the Java
XCSF was run on (:mod:`.protocol`)."""

from redlearn.learners.xcsf.model import XCSF

__all__ = ["XCSF"]
