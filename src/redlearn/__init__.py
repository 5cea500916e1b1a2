"""redlearn: learning models to control redundancy in robotics (Salaün, 2010), reproduced."""

from redlearn.blas import pin_core as _pin_blas_core
from redlearn.blas import pin_threads as _pin_blas_threads

# before numpy/scipy load OpenBLAS: one kernel set and one thread on every CPU (redlearn.blas)
_pin_blas_core()
_pin_blas_threads()

__version__ = "0.1.0"
