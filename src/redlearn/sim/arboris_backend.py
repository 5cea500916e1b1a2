"""ARBORIS-style backend for torque-controlled planar arms, on Pinocchio (§4.1, Eq. 4.1).

The thesis's simulations ran in ARBORIS, which "uses time stepping and a semi-implicit Euler
integration scheme" (§4.1) on the model A(t) q̈(t+dt) + b(t) q̇(t+dt) = 0 (Eq. 4.1). This backend
integrates as ARBORIS's documented simulation loop does (arboris-python, doc/simulation.rst):

1. ``update_dynamic``: the mass matrix M(t), the viscosity matrix B(t) (zero: the arm's joints
   have no damping) and the non-linear effects matrix N(t), so that the unactuated model is
   M q̈(t+dt) + (N + B) q̇(t+dt) = 0. N(q, q̇) is Pinocchio's Coriolis matrix
   (``computeCoriolisMatrix``), N(q, q̇) q̇ = the Coriolis and centrifugal torques; on the
   planar arms it equals ARBORIS's own Σ_b J_bᵀ (M_b J̇_b + N_b J_b) (tests/test_arboris.py).
2. ``update_controllers``: every controller a gives a generalised force
   Γ_a(t) = Γ_0a(t) + Z_a(t) q̇(t+dt) as (Γ_0a, Z_a). Here: the controller's joint torques τ
   with an optional impedance Z (``step(tau, impedance=Z)``), gravity as ARBORIS's
   ``WeightController`` (Γ_0 = −g(q), Z = 0) and an optional world force at a point of a link
   (Γ_0 = J_pᵀ f, Z = 0).
3. With q̈(t+dt) = (q̇(t+dt) − q̇(t))/dt, the velocity solves

       (M/dt + N + B − Σ_a Z_a) q̇(t+dt) = (M/dt) q̇(t) + Σ_a Γ_0a,

4. ``integrate``: each revolute joint q(t+dt) = q(t) + dt q̇(t+dt).

Unlike PyBullet, which computes q̈ = M⁻¹(τ − N q̇ − g) from the velocity at t (explicit in the
Coriolis term), ARBORIS treats N q̇ implicitly; the two differ by O(dt²) a step, O(dt) over a
free or PD-driven run (less under the deadbeat velocity law of Algorithms 3-6, which corrects
each step's velocity error at the next one). ARBORIS's impedances make stiff controllers
stable at dt = 0.01 s: its PD controller returns Z = −(K_p dt + K_d).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pinocchio as pin
from numba import njit

from redlearn import numba_cache  # noqa: F401  (grouped cache stamp, first)
from redlearn.robots.analytic import AnalyticArm
from redlearn.robots.planar_arm import PlanarArm

_LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
_OK, _NON_FINITE_INPUT, _SINGULAR = 0, 1, 2


@njit(cache=True)
def _solve_velocity(M, N, B, Z, qd, gforce, dt, out) -> bool:
    """Write into ``out`` the q̇(t+dt) of (M/dt + N + B − Z) q̇(t+dt) = (M/dt) q̇ + Γ_0 (Gaussian
    elimination with partial pivoting). M is read from its upper triangle. False if the
    system is singular or the solution not finite (``out`` then holds no meaning)."""
    n = qd.shape[0]
    A = np.empty((n, n))
    b = np.empty(n)
    inv_dt = 1.0 / dt
    for i in range(n):
        s = 0.0
        for j in range(n):
            mij = M[i, j] if i <= j else M[j, i]
            A[i, j] = mij * inv_dt + N[i, j] + B[i, j] - Z[i, j]
            s += mij * qd[j]
        b[i] = s * inv_dt + gforce[i]
    for k in range(n):
        p = k
        amax = abs(A[k, k])
        for i in range(k + 1, n):
            a = abs(A[i, k])
            if a > amax:
                amax = a
                p = i
        if not amax > 0.0 or not np.isfinite(amax):
            return False
        if p != k:
            for j in range(k, n):
                A[k, j], A[p, j] = A[p, j], A[k, j]
            b[k], b[p] = b[p], b[k]
        pivot = A[k, k]
        for i in range(k + 1, n):
            f = A[i, k] / pivot
            if f != 0.0:
                for j in range(k + 1, n):
                    A[i, j] -= f * A[k, j]
                b[i] -= f * b[k]
    for i in range(n - 1, -1, -1):
        s = b[i]
        for j in range(i + 1, n):
            s -= A[i, j] * out[j]
        out[i] = s / A[i, i]
        if not np.isfinite(out[i]):
            return False
    return True


@njit(cache=True)
def _arboris_step(M, N, B, Z, tau, g, q, qd, dt, qd_new) -> int:
    """One ARBORIS step in place: Γ_0 = τ − g(q) (the torques and the weight controller), the
    velocity of ``_solve_velocity``, then q += dt q̇(t+dt). Checks τ and Z first and leaves
    (q, q̇) untouched unless it returns ``_OK``."""
    n = q.shape[0]
    gforce = np.empty(n)
    for i in range(n):
        if not np.isfinite(tau[i]):
            return _NON_FINITE_INPUT
        for j in range(n):
            if not np.isfinite(Z[i, j]):
                return _NON_FINITE_INPUT
        gforce[i] = tau[i] - g[i]
    if not _solve_velocity(M, N, B, Z, qd, gforce, dt, qd_new):
        return _SINGULAR
    for i in range(n):
        qd[i] = qd_new[i]
        q[i] += dt * qd_new[i]
    return _OK


def arboris_velocity(
    M: np.ndarray,
    N: np.ndarray,
    B: np.ndarray | None,
    Z: np.ndarray | None,
    qd: np.ndarray,
    gforce: np.ndarray,
    dt: float,
) -> np.ndarray:
    """q̇(t+dt) of ARBORIS's actuated first-order model (doc/simulation.rst; thesis Eq. 4.1):

        (M/dt + N + B − Z) q̇(t+dt) = (M/dt) q̇(t) + Γ_0.

    Args:
        M: (n, n) symmetric mass matrix (its upper triangle is read).
        N: (n, n) non-linear effects matrix, N q̇ = Coriolis and centrifugal torques.
        B: (n, n) viscosity matrix, or None for 0.
        Z: (n, n) sum of the controllers' impedances Σ_a Z_a, or None for 0.
        qd: (n,) velocity q̇(t).
        gforce: (n,) sum of the controllers' constant forces Σ_a Γ_0a (weight included).
        dt: time step (s).

    Raises:
        ValueError: on a shape mismatch, a non-positive dt or non-finite input.
        numpy.linalg.LinAlgError: if the system is singular.
    """
    qd = np.ascontiguousarray(qd, dtype=float)
    n = qd.shape[0]
    if qd.shape != (n,):
        raise ValueError(f"qd must be a vector, got shape {qd.shape}")
    zero = np.zeros((n, n))
    mats = []
    for name, a in (("M", M), ("N", N), ("B", B), ("Z", Z)):
        a = zero if a is None else np.ascontiguousarray(a, dtype=float)
        if a.shape != (n, n):
            raise ValueError(f"{name} must have shape ({n}, {n}), got {a.shape}")
        mats.append(a)
    gforce = np.ascontiguousarray(gforce, dtype=float)
    if gforce.shape != (n,):
        raise ValueError(f"gforce must have shape ({n},), got {gforce.shape}")
    if not (np.isfinite(dt) and dt > 0):
        raise ValueError(f"dt must be positive and finite, got {dt}")
    if not all(np.all(np.isfinite(a)) for a in (*mats, qd, gforce)):
        raise ValueError("M, N, B, Z, qd and gforce must be finite")
    out = np.empty(n)
    if not _solve_velocity(*mats, qd, gforce, float(dt), out):
        raise np.linalg.LinAlgError("ARBORIS's impedance matrix M/dt + N + B - Z is singular")
    return out


class ArborisArm:
    """A planar arm integrated as ARBORIS does (thesis Eq. 4.1, arboris-python
    doc/simulation.rst), with Pinocchio's dynamics; the interface of
    :class:`redlearn.sim.pybullet_backend.PyBulletArm` plus controller impedances.

    Args:
        arm: the robot description (its URDF builds the Pinocchio model, gravity along −y).
        dt: integration step (s).
        q0, qd0: initial joint positions and velocities.
    """

    def __init__(
        self,
        arm: PlanarArm,
        dt: float = 0.01,
        q0: np.ndarray | None = None,
        qd0: np.ndarray | None = None,
    ) -> None:
        if not (np.isfinite(dt) and dt > 0):
            raise ValueError(f"dt must be positive, got {dt}")
        self.arm = arm
        self.dt = float(dt)
        self.n = arm.n_dof
        self.analytic = AnalyticArm(arm)
        self.model = self.analytic.model
        self._dyn = self.model.createData()  # crba, Coriolis matrix, gravity
        self._kin = self.model.createData()  # forward kinematics of the current state
        self.frame_index = dict(self.analytic.frame_ids)
        self._indices: dict[tuple[str, ...], list[int]] = {}
        n = self.n
        self._q = np.zeros(n)
        self._qd = np.zeros(n)
        self._qd_new = np.empty(n)
        self._zero = np.zeros((n, n))  # B (no joint viscosity) and the default Z
        self._kin_valid = False
        self.t = 0.0
        self.reset(np.zeros(n) if q0 is None else q0, qd0)

    # ---------------------------------------------------------------- state
    def reset(self, q: np.ndarray, qd: np.ndarray | None = None) -> None:
        q = np.asarray(q, dtype=float)
        qd = np.zeros(self.n) if qd is None else np.asarray(qd, dtype=float)
        if q.shape != (self.n,) or qd.shape != (self.n,):
            raise ValueError(f"q and qd must have shape ({self.n},)")
        if not (np.all(np.isfinite(q)) and np.all(np.isfinite(qd))):
            raise ValueError("q and qd must be finite")
        self._q[:] = q
        self._qd[:] = qd
        self._kin_valid = False
        self.t = 0.0

    def state(self) -> tuple[np.ndarray, np.ndarray]:
        """Joint positions and velocities (q, q̇), fresh arrays."""
        return self._q.copy(), self._qd.copy()

    def _frame_ids(self, frames: Sequence[str]) -> list[int]:
        """Pinocchio's frame ids of the named frames (kept per sequence of names)."""
        key = tuple(frames)
        idx = self._indices.get(key)
        if idx is None:
            idx = self._indices[key] = [self.frame_index[f] for f in key]
        return idx

    def _kinematics(self) -> None:
        """Forward kinematics (placements and velocities) of the current state, once per
        change of it."""
        if not self._kin_valid:
            pin.forwardKinematics(self.model, self._kin, self._q, self._qd)
            pin.updateFramePlacements(self.model, self._kin)
            self._kin_valid = True

    def frame_positions(self, frames: Sequence[str]) -> np.ndarray:
        """(k, 2) x-y positions of the named frames (Pinocchio's forward kinematics)."""
        idx = self._frame_ids(frames)
        self._kinematics()
        oMf = self._kin.oMf
        out = np.empty((len(idx), 2))
        for i, fid in enumerate(idx):
            out[i] = oMf[fid].translation[:2]
        return out

    def frame_velocities(self, frames: Sequence[str]) -> np.ndarray:
        """(k, 2) x-y linear velocities of the named frames (J(q) q̇)."""
        return self.frame_positions_velocities(frames)[1]

    def frame_positions_velocities(self, frames: Sequence[str]) -> tuple[np.ndarray, np.ndarray]:
        """``frame_positions`` and ``frame_velocities`` from one kinematics pass."""
        idx = self._frame_ids(frames)
        self._kinematics()
        model, kin = self.model, self._kin
        oMf = kin.oMf
        pos = np.empty((len(idx), 2))
        vel = np.empty((len(idx), 2))
        for i, fid in enumerate(idx):
            pos[i] = oMf[fid].translation[:2]
            vel[i] = pin.getFrameVelocity(model, kin, fid, _LWA).linear[:2]
        return pos, vel

    def point_world(self, link: int, point: np.ndarray) -> np.ndarray:
        """World position (3,) of a point given in the local frame of ``link`` (0-based)."""
        return self.analytic.point_position(self._q, link, point)

    # ---------------------------------------------------------------- stepping
    def step(
        self,
        tau: np.ndarray,
        impedance: np.ndarray | None = None,
        force: np.ndarray | None = None,
        force_link: int = -1,
        force_point: np.ndarray | None = None,
    ) -> None:
        """One ARBORIS step (doc/simulation.rst, thesis Eq. 4.1).

        Args:
            tau: the controller's constant generalised force Γ_0 (joint torques, (n,)).
            impedance: the controller's impedance Z ((n, n)): its force is
                τ + Z q̇(t+dt). None is Z = 0 (a plain torque controller).
            force: optional world force (fx, fy) or (fx, fy, fz), held for this step, acting
                as Γ_0 = J_pᵀ f at ``force_point`` (local coordinates, default the end) of
                link ``force_link`` (0-based, negative from the end).

        Gravity is ARBORIS's weight controller (Γ_0 = −g(q), Z = 0). Then
        (M/dt + N − Z) q̇(t+dt) = (M/dt) q̇(t) + τ + J_pᵀ f − g(q) and q(t+dt) = q(t) + dt q̇(t+dt).

        Raises:
            ValueError: wrong shapes or non-finite τ, Z or force (the state is unchanged).
            numpy.linalg.LinAlgError: a singular M/dt + N − Z (the state is unchanged).
        """
        n = self.n
        tau = np.asarray(tau, dtype=float)
        if tau.shape != (n,):
            raise ValueError(f"torques must be {n} finite values, got {tau}")
        if impedance is None:
            Z = self._zero
        else:
            Z = np.asarray(impedance, dtype=float)
            if Z.shape != (n, n):
                raise ValueError(f"the impedance must have shape ({n}, {n}), got {Z.shape}")
        q, qd = self._q, self._qd
        if force is not None:
            f = np.asarray(force, dtype=float)
            if f.shape not in ((2,), (3,)) or not np.all(np.isfinite(f)):
                raise ValueError(f"the force must be 2 or 3 finite values, got {force}")
            f3 = np.zeros(3)
            f3[: f.shape[0]] = f
            point = None
            if force_point is not None:
                point = np.asarray(force_point, dtype=float)
                if point.shape != (3,) or not np.all(np.isfinite(point)):
                    raise ValueError(f"force_point must be 3 finite values, got {force_point}")
            tau = tau + self.analytic.external_torque(q, f3, force_link, point)
        model, dyn = self.model, self._dyn
        M = pin.crba(model, dyn, q)
        N = pin.computeCoriolisMatrix(model, dyn, q, qd)
        g = pin.computeGeneralizedGravity(model, dyn, q)
        status = _arboris_step(M, N, self._zero, Z, tau, g, q, qd, self.dt, self._qd_new)
        if status != _OK:
            if status == _NON_FINITE_INPUT:
                raise ValueError(f"torques and impedance must be finite, got {tau} and {Z}")
            raise np.linalg.LinAlgError(
                "ARBORIS's impedance matrix M/dt + N - Z is singular or the velocity not finite"
            )
        self._kin_valid = False
        self.t += self.dt

    # ---------------------------------------------------------------- lifetime
    def close(self) -> None:
        """Nothing to release (no simulator client)."""

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        self.close()
