"""The shape checks the learners share: one sample or a stream of samples as C-contiguous
float64 2-D arrays, with errors that name the expected shapes."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

Array = NDArray[np.float64]


def checked_xy(X: ArrayLike, Y: ArrayLike, n_in: int, n_out: int,
               single: bool) -> tuple[Array, Array]:
    """(X, Y) as (t, n_in) and (t, n_out) C-contiguous float64 arrays; ``single``: one sample,
    x of shape (n_in,) and y of shape (n_out,) (a scalar y when n_out is 1), returned as t = 1.
    Finiteness is left to the caller."""
    X = np.ascontiguousarray(X, dtype=np.float64)
    Y = np.ascontiguousarray(Y, dtype=np.float64)
    if single:
        if X.shape != (n_in,):
            raise ValueError(f"x must have shape ({n_in},), got {X.shape}")
        if Y.ndim == 0 and n_out == 1:
            Y = Y.reshape(1)
        if Y.shape != (n_out,):
            raise ValueError(f"y must have shape ({n_out},), got {Y.shape}")
        return X.reshape(1, -1), Y.reshape(1, -1)
    if X.ndim != 2 or X.shape[1] != n_in:
        raise ValueError(f"X must have shape (t, {n_in}), got {X.shape}")
    if Y.ndim == 1 and n_out == 1:
        Y = Y.reshape(-1, 1)
    if Y.shape != (X.shape[0], n_out):
        raise ValueError(f"Y must have shape ({X.shape[0]}, {n_out}), got {Y.shape}")
    return X, Y
