"""Analytic models of a planar arm from Pinocchio: the ground truth every learnt model is
compared against.

Gives the position of any frame in the x-y plane (forward kinematics, Eq. 1.7), its 2×n
Jacobian (Eq. 1.12), the inverse dynamics (RNEA, Eq. 1.15-1.17), the mass matrix A(q) and the
forward dynamics (ABA), optionally with an external force at a point of a link (τ_ext = Jᵀ f).
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from redlearn.robots.planar_arm import PlanarArm

_LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED


class AnalyticArm:
    """Pinocchio model of a :class:`PlanarArm` built from the same URDF PyBullet loads."""

    def __init__(self, arm: PlanarArm) -> None:
        self.arm = arm
        self.model = pin.buildModelFromXML(arm.to_urdf())
        # Pinocchio's URDF loader puts gravity along -z; the thesis arm moves in the vertical
        # x-y plane with gravity along -y.
        self.model.gravity.linear = np.array([0.0, -arm.gravity, 0.0])
        self.data = self.model.createData()
        self.n = self.model.nv
        self.frame_ids = {name: self.model.getFrameId(name) for name in arm.frame_names}
        self.link_frame_ids = [self.model.getFrameId(f"link{i + 1}") for i in range(self.n)]
        self._q_kin: bytes | None = None

    # ---------------------------------------------------------------- kinematics
    def _check_q(self, q: np.ndarray) -> np.ndarray:
        q = np.asarray(q, dtype=float)
        if q.shape != (self.n,):
            raise ValueError(f"q must have shape ({self.n},), got {q.shape}")
        return q

    def _kinematics(self, q: np.ndarray) -> None:
        key = q.tobytes()
        if key != self._q_kin:
            pin.computeJointJacobians(self.model, self.data, q)
            pin.updateFramePlacements(self.model, self.data)
            self._q_kin = key

    def _frame_id(self, frame: str) -> int:
        try:
            return self.frame_ids[frame]
        except KeyError as exc:
            raise KeyError(f"unknown frame {frame!r}; known: {tuple(self.frame_ids)}") from exc

    def position(self, q: np.ndarray, frame: str = "ee") -> np.ndarray:
        """(x, y) of ``frame`` at configuration q (Eq. 1.7)."""
        q = self._check_q(q)
        self._kinematics(q)
        return self.data.oMf[self._frame_id(frame)].translation[:2].copy()

    def jacobian(self, q: np.ndarray, frame: str = "ee") -> np.ndarray:
        """2×n linear-velocity Jacobian of ``frame`` in the world frame (Eq. 1.12)."""
        q = self._check_q(q)
        self._kinematics(q)
        fid = self._frame_id(frame)
        return pin.getFrameJacobian(self.model, self.data, fid, _LWA)[:2, :].copy()

    def position_jacobian(self, q: np.ndarray, frame: str = "ee") -> tuple[np.ndarray, np.ndarray]:
        """Both (x, y) and the 2×n Jacobian of ``frame``, from one kinematics pass."""
        return self.position_jacobian_id(q, self._frame_id(frame))

    def position_jacobian_id(self, q: np.ndarray, fid: int) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`position_jacobian` of the frame of Pinocchio id ``fid`` (``frame_ids``)."""
        J = self.jacobian_id(q, fid)  # the kinematics of q are in data now
        return self.data.oMf[fid].translation[:2].copy(), J

    def jacobian_id(self, q: np.ndarray, fid: int) -> np.ndarray:
        """:meth:`jacobian` of the frame of Pinocchio id ``fid``: the control loop's hot path
        (no frame-name lookup; the kinematics computed once per q for every frame)."""
        q = self._check_q(q)
        self._kinematics(q)
        return pin.getFrameJacobian(self.model, self.data, fid, _LWA)[:2, :].copy()

    def positions_jacobians(
        self, Q: np.ndarray, frame: str = "ee"
    ) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`position_jacobian` of every row of ``Q`` (t, n): (t, 2) positions and
        (t, 2, n) Jacobians (Eq. 1.7, 1.12), the same Pinocchio calls on the same q, so the
        same numbers, without the per-call Python overhead."""
        Q = np.ascontiguousarray(Q, dtype=float)
        if Q.ndim != 2 or Q.shape[1] != self.n:
            raise ValueError(f"Q must have shape (t, {self.n}), got {Q.shape}")
        fid = self._frame_id(frame)
        model, data = self.model, self.data
        xs = np.empty((Q.shape[0], 2))
        js = np.empty((Q.shape[0], 2, self.n))
        for i in range(Q.shape[0]):
            pin.computeJointJacobians(model, data, Q[i])
            pin.updateFramePlacements(model, data)
            xs[i] = data.oMf[fid].translation[:2]
            js[i] = pin.getFrameJacobian(model, data, fid, _LWA)[:2, :]
        if Q.shape[0]:
            self._q_kin = Q[-1].tobytes()  # data now holds the kinematics of the last row
        return xs, js

    def positions(self, q: np.ndarray) -> dict[str, np.ndarray]:
        """Every named frame's (x, y), plus the base at the origin, in chain order."""
        return {name: self.position(q, name) for name in self.arm.frame_names}

    def chain_points(self, q: np.ndarray) -> np.ndarray:
        """(n+1)×2 array: base, then the end of each link, for drawing the arm."""
        pts = [np.zeros(2)] + [self.position(q, name) for name in self.arm.frame_names]
        return np.array(pts)

    def point_jacobian(self, q: np.ndarray, link: int, point: np.ndarray) -> np.ndarray:
        """3×n Jacobian of a point given in the local frame of ``link`` (0-based)."""
        q = self._check_q(q)
        self._kinematics(q)
        fid = self.link_frame_ids[link]
        placement = self.data.oMf[fid]
        j6 = pin.getFrameJacobian(self.model, self.data, fid, _LWA)
        r = placement.rotation @ np.asarray(point, dtype=float)
        # v_point = v_origin + ω × r  =>  J_p = J_v - [r]_x J_ω
        skew = np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])
        return j6[:3, :] - skew @ j6[3:, :]

    def point_position(self, q: np.ndarray, link: int, point: np.ndarray) -> np.ndarray:
        """World position (3,) of a point given in the local frame of ``link``."""
        q = self._check_q(q)
        self._kinematics(q)
        placement = self.data.oMf[self.link_frame_ids[link]]
        return placement.rotation @ np.asarray(point, dtype=float) + placement.translation

    # ---------------------------------------------------------------- dynamics
    def external_torque(
        self, q: np.ndarray, force: np.ndarray | None, link: int = -1, point=None
    ) -> np.ndarray:
        """Joint torques τ_ext = J_pᵀ f of a world force f at a point of a link."""
        if force is None:
            return np.zeros(self.n)
        link = link % self.n
        point = np.array([0.0, self.arm.lengths[link], 0.0]) if point is None else point
        return self.point_jacobian(q, link, point).T @ np.asarray(force, dtype=float)

    def inverse_dynamics(
        self, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray, tau_ext: np.ndarray | None = None
    ) -> np.ndarray:
        """τ = A(q) q̈ + b(q, q̇) - τ_ext (Eq. 1.15-1.17), by RNEA."""
        tau = pin.rnea(self.model, self.data, self._check_q(q), np.asarray(qd, float),
                       np.asarray(qdd, float)).copy()
        self._q_kin = None  # rnea overwrites the kinematic cache in data
        if tau_ext is not None:
            tau -= tau_ext
        return tau

    def inverse_dynamics_batch(
        self, Q: np.ndarray, Qd: np.ndarray, Qdd: np.ndarray
    ) -> np.ndarray:
        """:meth:`inverse_dynamics` of every row of (Q, Q̇, Q̈) (t, n): (t, n) torques by RNEA
        (Eq. 1.17), the same Pinocchio call on the same values, without the per-call overhead."""
        arrays = [np.ascontiguousarray(a, dtype=float) for a in (Q, Qd, Qdd)]
        for name, a in zip(("Q", "Qd", "Qdd"), arrays, strict=True):
            if a.ndim != 2 or a.shape[1] != self.n or a.shape[0] != arrays[0].shape[0]:
                raise ValueError(f"{name} must have shape (t, {self.n}) like Q, got {a.shape}")
        Q, Qd, Qdd = arrays
        model, data = self.model, self.data
        tau = np.empty(Q.shape)
        for i in range(Q.shape[0]):
            tau[i] = pin.rnea(model, data, Q[i], Qd[i], Qdd[i])
        self._q_kin = None  # rnea overwrites the kinematic cache in data
        return tau

    def mass_matrix(self, q: np.ndarray) -> np.ndarray:
        """Inertia matrix A(q) (Eq. 1.15), symmetric."""
        m = pin.crba(self.model, self.data, self._check_q(q))
        self._q_kin = None
        return np.triu(m) + np.triu(m, 1).T

    def coriolis_matrix(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """N(q, q̇), with N q̇ the Coriolis and centrifugal torques (Pinocchio's
        ``computeCoriolisMatrix``; ARBORIS integrates N q̇ implicitly, Eq. 4.1)."""
        N = pin.computeCoriolisMatrix(self.model, self.data, self._check_q(q),
                                      np.asarray(qd, dtype=float)).copy()
        self._q_kin = None
        return N

    def forward_dynamics(
        self, q: np.ndarray, qd: np.ndarray, tau: np.ndarray, tau_ext: np.ndarray | None = None
    ) -> np.ndarray:
        """q̈ = A⁻¹ (τ + τ_ext - b), by ABA."""
        tau = np.asarray(tau, dtype=float)
        if tau_ext is not None:
            tau = tau + tau_ext
        qdd = pin.aba(self.model, self.data, self._check_q(q), np.asarray(qd, float), tau).copy()
        self._q_kin = None
        return qdd

    def step_semi_implicit(
        self, q: np.ndarray, qd: np.ndarray, tau: np.ndarray, dt: float,
        tau_ext: np.ndarray | None = None,
    ) -> tuple[np.ndarray, np.ndarray]:
        """One semi-implicit Euler step (q̇ += dt q̈; q += dt q̇), the scheme PyBullet and
        ARBORIS use (§4.1)."""
        qdd = self.forward_dynamics(q, qd, tau, tau_ext)
        qd_next = qd + dt * qdd
        return q + dt * qd_next, qd_next
