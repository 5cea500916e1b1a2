"""redlearn: learning models to control redundancy in robotics (Salaün, 2010), reproduced."""

from redlearn.blas import pin_core as _pin_blas_core

# before numpy/scipy load OpenBLAS: one kernel set on every CPU (see redlearn.blas)
_pin_blas_core()

__version__ = "0.1.0"
