"""Why a learnt inverse dynamics keeps or loses the arm: the stability margin of the joint
velocity loop of Algorithms 5-6, measured along a run (not in the thesis; issue 26).

Algorithms 5-6 command q̈* = K_v (q̇* − q̇) (K_v = 1/dt as printed: the loop is deadbeat) and
τ = ÎD(q, q̇, q̈*). If the model is locally τ̂ ≈ Â q̈ + b̂, one explicit step of the dynamics
(A q̈ + b = τ, q̇ ← q̇ + dt q̈; PyBullet's integration) gives for the velocity error e = q̇* − q̇

    e(t+dt) = (I − K_v dt A⁻¹Â) e(t) − dt A⁻¹(b̂ − b)                      (explicit)

so the loop is stable only if the spectral radius of I − K_v dt A⁻¹Â is below 1, i.e. every
eigenvalue λ of A⁻¹Â lies in the disc |1 − K_v dt λ| < 1 (for real λ: 0 < λ < 2/(K_v dt); a
learnt inertia more than twice the true one, or of the wrong sign, loses the arm at K_v = 1/dt).
In ARBORIS's convention (:class:`redlearn.sim.arboris_backend.ArborisArm`, the loop's
``impedance``) the controller returns Z = −K_v Â and the integration is implicit in q̇(t+dt):

    e(t+dt) = (A + K_v dt Â)⁻¹ A e(t) + ...                                 (impedance)

whose spectral radius is below 1 for any Â with eigenvalues of A⁻¹Â of positive real part.
ARBORIS also integrates the Coriolis term N q̇ implicitly ((M/dt + N − ΣZ) q̇(t+dt), Eq. 4.1):
with ``implicit_coriolis`` both laws read A + dt N(q, q̇) in place of A (exact for one step of
:class:`~redlearn.sim.arboris_backend.ArborisArm`; the difference is O(dt |N|/|A|)).

:class:`StabilityMonitor` records, every ``every`` control steps, Â = ``dynamics.inertia`` at
the command, A = the analytic mass matrix at q, the eigenvalues of A⁻¹Â and the spectral radius
of the iteration matrix of the run's law (and the explicit one beside it).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

#: the laws whose iteration matrix is computed
LAWS = ("explicit", "impedance")


def iteration_matrix(A: np.ndarray, A_hat: np.ndarray, kv_dt: float, law: str) -> np.ndarray:
    """The matrix that multiplies the joint-velocity error per step: I − K_v dt A⁻¹Â
    (explicit) or (A + K_v dt Â)⁻¹A (impedance), see the module docstring."""
    A = np.asarray(A, dtype=float)
    A_hat = np.asarray(A_hat, dtype=float)
    if law == "explicit":
        return np.eye(A.shape[0]) - kv_dt * np.linalg.solve(A, A_hat)
    if law == "impedance":
        return np.linalg.solve(A + kv_dt * A_hat, A)
    raise ValueError(f"law must be one of {LAWS}, got {law!r}")


def spectral_radius(M: np.ndarray) -> float:
    """max |eig(M)| (inf if M is not finite)."""
    M = np.asarray(M, dtype=float)
    if not np.all(np.isfinite(M)):
        return float("inf")
    return float(np.max(np.abs(np.linalg.eigvals(M))))


class StabilityMonitor:
    """Records the velocity loop's stability margin along a run (the loop's ``monitor``).

    Args:
        analytic: the robot's analytic model (``mass_matrix``), the true A.
        dt: the control step (s).
        velocity_gain: K_v of the run (None: 1/dt, Algorithms 5-6 as printed).
        law: "explicit" (Z = 0) or "impedance" (ARBORIS with Z = −K_v Â).
        every: record one command in ``every``.
        implicit_coriolis: the integration treats N q̇ implicitly (ARBORIS): the effective
            inertia of one step is A + dt N(q, q̇) (``analytic.coriolis_matrix``).
    """

    def __init__(self, analytic, dt: float, velocity_gain: float | None = None,
                 law: str = "explicit", every: int = 5, implicit_coriolis: bool = False) -> None:
        if law not in LAWS:
            raise ValueError(f"law must be one of {LAWS}, got {law!r}")
        if int(every) < 1:
            raise ValueError(f"every must be >= 1, got {every}")
        self.analytic = analytic
        self.dt = float(dt)
        kv = 1.0 / self.dt if velocity_gain is None else float(velocity_gain)
        self.kv_dt = kv * self.dt
        self.law = law
        self.implicit_coriolis = bool(implicit_coriolis)
        self.every = int(every)
        self.n = int(analytic.n)
        self._k = 0
        self._rows: list[np.ndarray] = []

    def record(self, t: float, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray,
               dynamics) -> None:
        """One command of the loop (every ``every``-th is kept)."""
        k = self._k
        self._k += 1
        if k % self.every:
            return
        n = self.n
        A = self.analytic.mass_matrix(q)
        # the inertia one step of the integration sees (ARBORIS: N q̇ implicit)
        A_step = A + self.dt * self.analytic.coriolis_matrix(q, qd) if self.implicit_coriolis \
            else A
        A_hat = np.asarray(dynamics.inertia(q, qd, qdd), dtype=float)
        row = np.full(3 + 2 * n + 2 * n * n, np.nan)
        row[0] = t
        if np.all(np.isfinite(A_hat)):
            lam = np.linalg.eigvals(np.linalg.solve(A_step, A_hat))
            lam = lam[np.lexsort((lam.imag, lam.real))]
            row[1] = spectral_radius(iteration_matrix(A_step, A_hat, self.kv_dt, self.law))
            row[2] = float(np.max(np.abs(1.0 - self.kv_dt * lam)))  # the explicit law's
            row[3:3 + n] = lam.real
            row[3 + n:3 + 2 * n] = lam.imag
        else:  # a model that predicts no finite inertia: the loop has no margin at all
            row[1] = row[2] = np.inf
        row[3 + 2 * n:3 + 2 * n + n * n] = A.ravel()
        row[3 + 2 * n + n * n:] = A_hat.ravel()
        self._rows.append(row)

    def columns(self) -> list[str]:
        n = self.n
        idx = [f"{i + 1}{j + 1}" for i in range(n) for j in range(n)]
        return (["t", "rho", "rho_explicit"] + [f"eig{i + 1}_re" for i in range(n)]
                + [f"eig{i + 1}_im" for i in range(n)] + [f"A{ij}" for ij in idx]
                + [f"Ahat{ij}" for ij in idx])

    def frame(self) -> pd.DataFrame:
        """One row per recorded command: t, ``rho`` (the run's law), ``rho_explicit``, the
        eigenvalues of A⁻¹Â (A + dt N with ``implicit_coriolis``; sorted by real part) and the
        entries of A (the mass matrix) and Â; ``kv_dt`` is the run's K_v dt (the band of the
        explicit law's stability is 0 < λ < 2 / (K_v dt))."""
        data = np.array(self._rows) if self._rows else np.empty((0, len(self.columns())))
        frame = pd.DataFrame(data, columns=self.columns())
        frame["kv_dt"] = self.kv_dt
        return frame
