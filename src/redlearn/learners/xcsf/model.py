"""XCSF, the learning classifier system for function approximation of the thesis (§2.1.5), as
the Java XCSF of Stalph & Butz that the thesis used (§4.4) is designed
(``tests/reference/xcsf/SPEC.md``): rotating or axis-aligned hyperellipsoid conditions on a
condition input z ∈ [0, 1]^dz, linear RLS predictions on a separate prediction input x (with or
without offset), a steady-state GA in the match set, deletion by vote, and compaction.

The model learns ``M = XCSF_learn([z], [x], [y])`` (Eq. 2.18) and predicts
``ŷ = XCSF_predict(M, z, x) = Σ F_k ŷ_k(x) / Σ F_k`` over the match set (Eq. 2.16-2.17).

* Forward velocity kinematics (§3.1.2, Eq. 3.1-3.5): z = q (normalised), x = q̇, y = ν,
  ``offset=0``; each classifier's β is then a local Jacobian and :meth:`XCSF.predict_J` gives
  Ĵ(q) = Σ F_k β_k / Σ F_k (Eq. 3.2-3.3, with the fitness weights the Java code uses).
* Inverse dynamics (§3.2.2, Eq. 3.9-3.12): z = (q, q̇) normalised, x = q̈, y = τ, ``offset=1``,
  so β = [b | A] locally (Eq. 3.10) and ``predict(z, q̈)`` is Eq. 3.12.

All per-sample work (matching, prediction, update, GA, deletion, compaction) runs in numba
kernels over contiguous population arrays, a whole :meth:`XCSF.partial_fit` stream in one
compiled call. One sample given as 1-D float64 arrays (a control loop's ``update(q, q̇, ν)`` and
``predict_J(q)``) takes a one-sample kernel that costs a few microseconds
(:mod:`redlearn.learners.xcsf.single`) and gives the batch paths' numbers bit for bit. Runs are
deterministic per seed; evaluation uses its own random generator (for closest-classifier
tie-breaks) so that it never changes training.

Differences from the Java defaults, on purpose: compaction happens only if ``compaction_start``
is given, since an online learner has no final iteration to take 90 % of; at prediction time an
empty d² < 1 match set falls back to closest-classifier matching (the learner covers instead,
and prediction must not change the model). Not implemented: the Java ``sameInput`` mode
(x̃ = z − centre when no separate prediction input is given).

Details that decide faithfulness (measured with ``bench/bench_xcsf_faithfulness.py``): the
rotation of a condition composes its plane rotations in the Java order (see
:func:`redlearn.learners.xcsf.conditions.set_transforms`; the lexicographic order learns this
arm ~7 % better than the Java does); a mutation right after a crossover steps the centre along
the pre-crossover shape; the gain reset adds δ_rls to the diagonal; the error sums absolute
errors over outputs after the RLS step; iterations count from 1 as in the Java main loop.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike

from redlearn.learners.xcsf import params as P
from redlearn.learners.xcsf import serialisation as S
from redlearn.learners.xcsf import single as one
from redlearn.learners.xcsf.conditions import set_transforms
from redlearn.learners.xcsf.core import (
    check_inputs,
    jacobian_batch,
    learn_stream,
    predict_batch,
)
from redlearn.learners.xcsf.population import (
    CCM_ON,
    CONDENSE,
    ERR,
    EXP,
    FIT,
    ITER,
    N_COUNTERS,
    N_MACRO,
    N_MICRO,
    SETSIZE,
    TINV,
    TS,
    Pop,
    n_angles,
)
from redlearn.learners.xcsf.rng import EVAL_STREAM, make_state
from redlearn.learners.xcsf.single import OK, Model, alloc_model, model_views

__all__ = ["XCSF"]

# looked up once: the one-sample calls take a few microseconds, a global attribute ~50 ns
_NDARRAY = np.ndarray
_EMPTY = np.empty


class XCSF:
    """XCSF with hyperellipsoid conditions and linear RLS predictions (SPEC.md).

    Parameters
    ----------
    z_dim, x_dim, y_dim
        Dimensions of the condition input z, the prediction input x and the output y.
    max_pop
        Maximum number of micro-classifiers (Σ numerosities), Java ``maxPopSize``.
    eps0
        Error threshold ε₀ under which a classifier is accurate (κ = 1).
    offset
        Value of the constant input of the linear models (Java ``predictionOffsetValue``);
        0 means no offset (the local models are then linear, as a Jacobian needs).
    seed
        Seed of the training generator (the evaluation generator derives from it).
    z_low, z_high
        Optional bounds of z: if given, z is mapped to (z − z_low)/(z_high − z_low) ∈ [0, 1];
        otherwise z must already lie in [0, 1].
    condition
        ``"rotating"`` (default, rotating hyperellipsoids) or ``"axis"`` (axis-aligned).
    compaction_start
        The iteration, counted from 1, from which compaction is on (the Java
        ``startCompaction·maxLearningIterations``): it switches on once ``compaction_start − 1``
        samples have been learnt. None: never. ``compaction_type`` 1 switches to
        closest-classifier matching, 2 compacts greedily once, 3 does both, 0 neither; all
        condense (GA without crossover or mutation).
    rls_reset_at
        Iteration (from 1) of the RLS gain reset P_ii += δ_rls (None: ``compaction_start``).
    Others
        As in SPEC.md "Defaults" (see :data:`redlearn.learners.xcsf.params.DEFAULTS`).
    """

    def __init__(
        self,
        z_dim: int,
        x_dim: int,
        y_dim: int,
        *,
        max_pop: int = 6400,
        eps0: float = 0.01,
        offset: float = 1.0,
        seed: int = 0,
        z_low: ArrayLike | None = None,
        z_high: ArrayLike | None = None,
        condition: str = "rotating",
        min_stretch: float = 0.01,
        cover_range: float = 0.99,
        beta: float = 0.1,
        delta: float = 0.1,
        alpha: float = 1.0,
        nu: float = 5.0,
        theta_ga: int = 50,
        selection_tau: float = 0.4,
        p_mutation: float = 1.0,
        p_crossover: float = 1.0,
        theta_del: int = 20,
        theta_sub: int = 20,
        ga_subsumption: bool = True,
        error_reduction: float = 1.0,
        fitness_reduction: float = 0.1,
        error_ini: float = 0.0,
        fitness_ini: float = 0.01,
        rls_scale: float = 1000.0,
        rls_lambda: float = 1.0,
        closest_match: bool = False,
        n_closest: int = 20,
        compaction_type: int = 1,
        compaction_start: int | None = None,
        rls_reset_at: int | None = None,
    ) -> None:
        for name, v in (("z_dim", z_dim), ("x_dim", x_dim), ("y_dim", y_dim)):
            if isinstance(v, bool) or int(v) != v or int(v) < 1:
                raise ValueError(f"{name} must be a positive integer, got {v!r}")
        if isinstance(seed, bool) or int(seed) != seed:
            raise ValueError(f"seed must be an integer, got {seed!r}")
        given = locals()
        params = {k: given[k] for k in P.DEFAULTS}
        self._params = P.check(params)
        if self._params["max_pop"] < 2:
            raise ValueError("max_pop must be >= 2 (the GA inserts two offspring)")
        self.z_dim, self.x_dim, self.y_dim = int(z_dim), int(x_dim), int(y_dim)
        self.seed = int(seed)
        self._z_low, self._z_scale = self._bounds(z_low, z_high)
        par = P.to_vector(self._params)
        self._dp = self.x_dim + (1 if self._params["offset"] > 0 else 0)
        self._na = n_angles(self.z_dim, self._params["condition"] == "rotating")
        self._cap = self._params["max_pop"] + 2
        # every array a view into one block, which the one-sample kernels take as their state
        m = alloc_model(self._cap, self.z_dim, self.x_dim, self._na, self.y_dim, self._dp,
                        len(par), self._z_low is not None)  # fmt: skip
        self._bind(m)
        self._par[:] = par
        if self._z_low is not None:
            m.z_low[:] = self._z_low
            m.z_scale[:] = self._z_scale
        self._pop.rng[:] = make_state(self.seed)
        self._eval_state[:] = make_state(self.seed + EVAL_STREAM)
        self._no_rows = (np.zeros((0, self.x_dim)), np.zeros((0, self.y_dim)))
        self._j_shape = (self.y_dim, self.x_dim)

    def _bind(self, m: Model) -> None:
        """Take the arrays of ``m``: all are views into ``m.block``, which the one-sample calls
        pass to their kernels."""
        self._pop, self._work, self._eval_work, self._off = m.pop, m.work, m.eval_work, m.off
        self._par, self._eval_state, self._block = m.par, m.eval_state, m.block

    # pickle and copy.deepcopy copy arrays one by one, which would cut the views off the block:
    # keep the block only, and take the views again from it
    _VIEWS = ("_pop", "_work", "_eval_work", "_off", "_par", "_eval_state")

    def __getstate__(self) -> dict:
        return {k: v for k, v in self.__dict__.items() if k not in self._VIEWS}

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state)
        self._bind(model_views(self._block))

    # ------------------------------------------------------------------ properties
    @property
    def params(self) -> dict:
        """The parameters (a copy), keyword names of the constructor."""
        return dict(self._params)

    @property
    def n_macro(self) -> int:
        """Number of macro-classifiers (distinct rows)."""
        return int(self._pop.cnt[N_MACRO])

    @property
    def n_micro(self) -> int:
        """Number of micro-classifiers (Σ numerosity)."""
        return int(self._pop.cnt[N_MICRO])

    @property
    def iteration(self) -> int:
        """Number of samples learnt so far."""
        return int(self._pop.cnt[ITER])

    @property
    def condensing(self) -> bool:
        """True once compaction has started."""
        return bool(self._pop.cnt[CONDENSE])

    @property
    def closest_matching(self) -> bool:
        """True when the match set is found by closest-classifier matching."""
        return bool(self._pop.cnt[CCM_ON]) or self._params["closest_match"]

    def __repr__(self) -> str:
        return (
            f"XCSF(z_dim={self.z_dim}, x_dim={self.x_dim}, y_dim={self.y_dim}, "
            f"max_pop={self._params['max_pop']}, eps0={self._params['eps0']}, "
            f"offset={self._params['offset']}, seed={self.seed}; iteration={self.iteration}, "
            f"macro={self.n_macro}, micro={self.n_micro})"
        )

    # ------------------------------------------------------------------ input checks
    def _bounds(
        self, z_low: ArrayLike | None, z_high: ArrayLike | None
    ) -> tuple[np.ndarray | None, np.ndarray | None]:
        if z_low is None and z_high is None:
            return None, None
        if z_low is None or z_high is None:
            raise ValueError("give both z_low and z_high, or neither")
        lo = np.broadcast_to(np.asarray(z_low, dtype=float), (self.z_dim,)).copy()
        hi = np.broadcast_to(np.asarray(z_high, dtype=float), (self.z_dim,)).copy()
        if not (np.all(np.isfinite(lo)) and np.all(np.isfinite(hi)) and np.all(hi > lo)):
            raise ValueError(f"need finite z_low < z_high, got {z_low!r}, {z_high!r}")
        return lo, hi - lo

    @staticmethod
    def _as_float(a: ArrayLike, name: str) -> np.ndarray:
        try:
            arr = np.asarray(a, dtype=float)
        except (TypeError, ValueError) as exc:
            raise ValueError(f"{name} must be numeric: {exc}") from exc
        return arr

    def _rows(self, a: ArrayLike, dim: int, name: str) -> tuple[np.ndarray, bool]:
        """(2-D C-contiguous float64 array, was_single) of one sample or a batch."""
        arr = self._as_float(a, name)
        if arr.ndim == 1 and arr.shape[0] == dim:
            return np.ascontiguousarray(arr.reshape(1, dim)), True
        if arr.ndim == 2 and arr.shape[1] == dim:
            return np.ascontiguousarray(arr), False
        raise ValueError(f"{name} must have shape ({dim},) or (t, {dim}), got {arr.shape}")

    def _check(
        self, z: ArrayLike, x: ArrayLike | None = None, y: ArrayLike | None = None
    ) -> tuple[list[np.ndarray], bool]:
        """Shapes, NaN/inf and the range of (normalised) z; the arrays the kernels take."""
        Z, single = self._rows(z, self.z_dim, "z")
        if self._z_low is not None:
            Z = np.ascontiguousarray((Z - self._z_low) / self._z_scale)
        arrays = [Z]
        for a, dim, name in ((x, self.x_dim, "x"), (y, self.y_dim, "y")):
            if a is None:
                continue
            A, s = self._rows(a, dim, name)
            if s != single or A.shape[0] != Z.shape[0]:
                raise ValueError(
                    f"{name} has shape {np.shape(a)}, which does not pair with z of shape "
                    f"{np.shape(z)}"
                )
            arrays.append(A)
        X = arrays[1] if len(arrays) > 1 else self._no_rows[0]
        Y = arrays[2] if len(arrays) > 2 else self._no_rows[1]
        what, row, col = check_inputs(Z, X, Y)
        if what:
            where = f"(row {row}, column {col})"
            if what == 4:
                zname = "normalised z" if self._z_low is not None else "z"
                hint = "check z_low/z_high" if self._z_low is not None else "give z_low/z_high"
                raise ValueError(f"{zname} must lie in [0, 1] {where}; {hint} to normalise it")
            raise ValueError(f"{'zxy'[what - 1]} contains NaN or inf {where}")
        return arrays, single

    # ------------------------------------------------------------------ learning
    # The one-sample calls first try a compiled fast path (redlearn.learners.xcsf.single) that
    # takes 1-D C-contiguous writeable float64 arrays of the right lengths and gives the same
    # numbers as the general path; anything else (lists, batches, other dtypes or layouts,
    # bad values) goes the general path, which converts, checks and raises.
    def update(self, z: ArrayLike, x: ArrayLike, y: ArrayLike) -> np.ndarray:
        """Learn one sample; returns the prediction ŷ(z, x) made *before* the update."""
        if type(z) is _NDARRAY and type(x) is _NDARRAY and type(y) is _NDARRAY:
            out = _EMPTY(self.y_dim)
            try:
                if one.update_one(self._block, z, x, y, out) == OK:
                    return out
            except TypeError:  # not 1-D C-contiguous writeable float64
                pass
        (Z, X, Y), single = self._check(z, x, y)
        if not single:
            raise ValueError("update takes one sample; use partial_fit for a batch")
        out = np.zeros((1, self.y_dim))
        learn_stream(self._pop, self._work, self._off, self._par, Z, X, Y, out)
        return out[0]

    def partial_fit(
        self, Z: ArrayLike, X: ArrayLike, Y: ArrayLike, *, out: np.ndarray | None = None
    ) -> XCSF:
        """Learn a stream of samples in order (Eq. 2.18), in one compiled call.

        If ``out`` (shape (t, y_dim), float64, C-contiguous) is given, out[s] receives the
        prediction made before sample s was learnt (the online, "before update" error)."""
        (Zn, Xn, Yn), _ = self._check(Z, X, Y)
        if out is None:
            buf = np.zeros((Zn.shape[0], self.y_dim))
        else:
            if (
                not isinstance(out, np.ndarray)
                or out.shape != (Zn.shape[0], self.y_dim)
                or out.dtype != np.float64
                or not out.flags.c_contiguous
                or not out.flags.writeable
            ):
                raise ValueError(
                    f"out must be a writeable C-contiguous float64 array of shape "
                    f"{(Zn.shape[0], self.y_dim)}"
                )
            buf = out
        learn_stream(self._pop, self._work, self._off, self._par, Zn, Xn, Yn, buf)
        return self

    # ------------------------------------------------------------------ prediction
    def _eval_rng(self) -> np.ndarray:
        """A fresh copy of the evaluation generator: predictions are a pure function of the
        model and the query (the training generator is never touched)."""
        return self._eval_state.copy()

    def predict(self, z: ArrayLike, x: ArrayLike) -> np.ndarray:
        """ŷ = Σ F_k ŷ_k(x) / Σ F_k over the match set of z (Eq. 2.16-2.17, 3.12).

        One sample (shapes (z_dim,), (x_dim,)) gives (y_dim,); a batch gives (t, y_dim).
        The model is not changed."""
        if type(z) is _NDARRAY and type(x) is _NDARRAY and z.ndim == 1:
            out = _EMPTY(self.y_dim)
            try:
                if one.predict_one(self._block, z, x, out) == OK:
                    return out
            except TypeError:  # not 1-D C-contiguous writeable float64
                pass
        (Z, X), single = self._check(z, x)
        out = np.zeros((Z.shape[0], self.y_dim))
        predict_batch(self._pop, self._eval_work, self._par, Z, X, out, self._eval_rng())
        return out[0] if single else out

    def predict_J(self, z: ArrayLike) -> np.ndarray:
        """Ĵ(z) = Σ F_k β_k / Σ F_k over the match set, the offset column left out: the
        ``XCSF_predictJ`` of Eq. 3.3-3.5, with the fitness weights of the Java code (SPEC.md
        "System prediction"; the thesis' Eq. 3.2 writes activity weights). Unlike LWPR's
        Jacobian (Eq. 2.12-2.13, the derivative of its prediction), this is the fitted linear
        map from x to y itself. (y_dim, x_dim) for one z, (t, y_dim, x_dim) for a batch. The
        model is not changed."""
        if type(z) is _NDARRAY and z.ndim == 1:
            out = _EMPTY(self._j_shape)
            try:
                if one.jacobian_one(self._block, z, out) == OK:
                    return out
            except TypeError:  # not 1-D C-contiguous writeable float64
                pass
        (Z,), single = self._check(z)
        out = np.zeros((Z.shape[0], self.y_dim, self.x_dim))
        jacobian_batch(self._pop, self._eval_work, self._par, Z, out, self._eval_rng())
        return out[0] if single else out

    # ------------------------------------------------------------------ inspection
    def match_counts(self, z: ArrayLike) -> np.ndarray:
        """How many macro-classifiers match each z with d²(z) = |T⁻¹(z − c)|² < 1 (the hard
        matching of Eq. 2.14, SPEC.md "Matching"), the closest-classifier fallback left out:
        0 means z lies outside every condition, a region the model never covered. (t,) int
        for a batch, an int array of shape (1,) for one z. Vectorised numpy, the model is not
        changed (on the d² = 1 boundary the rounding may differ from the kernels')."""
        (Z,), _ = self._check(z)
        n, dz = self.n_macro, self.z_dim
        if n == 0:
            return np.zeros(Z.shape[0], dtype=np.int64)
        tinv = self._pop.tf[:n, TINV]  # (n, dz, dz)
        diff = Z[:, None, :] - self._pop.cond[None, :n, :dz]  # (t, n, dz)
        u = np.einsum("kij,tkj->tki", tinv, diff)
        return np.count_nonzero(np.einsum("tki,tki->tk", u, u) < 1.0, axis=1)

    def get_state(self) -> dict[str, np.ndarray]:
        """Copies of the live population arrays, counters and generator state (what
        :meth:`save` writes); equal states mean identical models."""
        n = self.n_macro
        st = {k: getattr(self._pop, k)[:n].copy() for k in S.ROW_ARRAYS}
        st["cnt"] = self._pop.cnt.copy()
        st["rng"] = self._pop.rng.copy()
        return st

    def population(self) -> pd.DataFrame:
        """One row per macro-classifier: center_i, stretch_i, angle_k, numerosity, fitness,
        error, experience, set_size, timestamp and the linear model beta_j_k (k = 'offset'
        for the offset column)."""
        n = self.n_macro
        p = self._pop
        dz = self.z_dim
        cols: dict[str, np.ndarray] = {}
        for i in range(dz):
            cols[f"center_{i}"] = p.cond[:n, i].copy()
        for i in range(dz):
            cols[f"stretch_{i}"] = p.cond[:n, dz + i].copy()
        for k in range(self._na):
            cols[f"angle_{k}"] = p.cond[:n, 2 * dz + k].copy()
        cols["numerosity"] = p.num[:n].copy()
        cols["fitness"] = p.stat[:n, FIT].copy()
        cols["error"] = p.stat[:n, ERR].copy()
        cols["experience"] = p.stat[:n, EXP].astype(np.int64)
        cols["set_size"] = p.stat[:n, SETSIZE].copy()
        cols["timestamp"] = p.stat[:n, TS].astype(np.int64)
        c0 = 1 if self._dp > self.x_dim else 0
        for j in range(self.y_dim):
            if c0:
                cols[f"beta_{j}_offset"] = p.beta[:n, j, 0].copy()
            for k in range(self.x_dim):
                cols[f"beta_{j}_{k}"] = p.beta[:n, j, k + c0].copy()
        return pd.DataFrame(cols)

    # ------------------------------------------------------------------ persistence
    def save(self, path: str | Path) -> None:
        """Write the model to ``path`` (an .npz archive, no pickle; see :meth:`load`)."""
        meta = {
            "z_dim": self.z_dim,
            "x_dim": self.x_dim,
            "y_dim": self.y_dim,
            "seed": self.seed,
            "params": self._params,
            "z_low": None if self._z_low is None else self._z_low.tolist(),
            "z_high": None if self._z_low is None else (self._z_low + self._z_scale).tolist(),
        }
        S.write(path, meta, self.get_state())

    @classmethod
    def load(cls, path: str | Path) -> XCSF:
        """Read a model written by :meth:`save`; ValueError if the file is not one."""
        header, arrays = S.read(path)
        try:
            model = cls(
                header["z_dim"],
                header["x_dim"],
                header["y_dim"],
                seed=header["seed"],
                z_low=header["z_low"],
                z_high=header["z_high"],
                **header["params"],
            )
        except (KeyError, TypeError, ValueError) as exc:
            raise ValueError(f"{path}: bad {S.FORMAT} header: {exc}") from exc
        model._set_state(arrays, str(path))
        return model

    def _set_state(self, arrays: dict[str, np.ndarray], where: str) -> None:
        cnt = arrays["cnt"]
        if cnt.shape != (N_COUNTERS,) or arrays["rng"].shape != (1,):
            raise ValueError(f"{where}: counters or generator state of the wrong shape")
        n = int(cnt[N_MACRO])
        p = self._pop
        if not 0 <= n <= self._cap:
            raise ValueError(f"{where}: {n} classifiers do not fit max_pop")
        for k in S.ROW_ARRAYS:
            a = arrays[k]
            want = (n, *getattr(p, k).shape[1:])
            if a.shape != want:
                raise ValueError(f"{where}: array {k!r} has shape {a.shape}, expected {want}")
            if a.dtype.kind == "f" and not np.all(np.isfinite(a)):
                raise ValueError(f"{where}: array {k!r} has NaN or inf")
        if int(arrays["num"].sum()) != int(cnt[N_MICRO]) or np.any(arrays["num"] < 1):
            raise ValueError(f"{where}: numerosities do not match the micro-classifier count")
        if np.any(arrays["cond"][:, self.z_dim : 2 * self.z_dim] <= 0):
            raise ValueError(f"{where}: non-positive stretches")
        for k in S.ROW_ARRAYS:
            getattr(p, k)[:n] = arrays[k]
        p.cnt[:] = cnt
        p.rng[:] = arrays["rng"]
        _derive_transforms(p, n)


def _derive_transforms(p: Pop, n: int) -> None:
    rot = np.zeros((p.tf.shape[2],) * 2)
    for i in range(n):
        set_transforms(p.cond, p.tf, i, rot)

