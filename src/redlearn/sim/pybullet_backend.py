"""PyBullet backend for torque-controlled planar arms (DIRECT mode, dt = 0.01 s, §4.1).

Set so that PyBullet integrates exactly the rigid-body dynamics Pinocchio computes: inertia from
the URDF, no damping, no velocity clamp, default velocity motors disabled, wide revolute
limits, gravity set by hand along -y. The integration is PyBullet's semi-implicit Euler
(q̇ ← q̇ + dt q̈, q ← q + dt q̇), as ARBORIS does.
"""

from __future__ import annotations

import math
import os
import tempfile
from collections.abc import Sequence

import numpy as np
import pybullet as p

from redlearn.robots.planar_arm import PlanarArm
from redlearn.sim.pybullet_client import PyBulletClient


class PyBulletArm(PyBulletClient):
    """A planar arm simulated in PyBullet, driven by joint torques.

    Args:
        arm: the robot description (its URDF is generated and loaded).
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
        if not dt > 0:
            raise ValueError(f"dt must be positive, got {dt}")
        self.arm = arm
        self.dt = float(dt)
        self.n = arm.n_dof
        self.cid = p.connect(p.DIRECT)
        if self.cid < 0:
            raise RuntimeError("could not start a PyBullet DIRECT client")
        p.resetSimulation(physicsClientId=self.cid)
        p.setGravity(0.0, -arm.gravity, 0.0, physicsClientId=self.cid)
        p.setTimeStep(self.dt, physicsClientId=self.cid)
        p.setPhysicsEngineParameter(
            deterministicOverlappingPairs=1, numSubSteps=0, physicsClientId=self.cid
        )
        fd, path = tempfile.mkstemp(suffix=".urdf", prefix="redlearn_")
        try:
            with os.fdopen(fd, "w") as fh:
                fh.write(arm.to_urdf())
            self.body = p.loadURDF(
                path,
                useFixedBase=True,
                flags=p.URDF_USE_INERTIA_FROM_FILE,
                physicsClientId=self.cid,
            )
        finally:
            os.unlink(path)
        names = {}
        for j in range(p.getNumJoints(self.body, physicsClientId=self.cid)):
            info = p.getJointInfo(self.body, j, physicsClientId=self.cid)
            names[info[1].decode()] = (j, info[2])
            names["link:" + info[12].decode()] = (j, info[2])
        self.joints = [names[f"joint{i + 1}"][0] for i in range(self.n)]
        self.link_index = [names[f"link:link{i + 1}"][0] for i in range(self.n)]
        self.frame_index = {f: names[f"link:{f}"][0] for f in arm.frame_names}
        self._indices: dict[tuple[str, ...], list[int]] = {}
        for j in range(-1, p.getNumJoints(self.body, physicsClientId=self.cid)):
            p.changeDynamics(
                self.body, j, linearDamping=0.0, angularDamping=0.0, jointDamping=0.0,
                maxJointVelocity=1.0e6, physicsClientId=self.cid,
            )
        p.setJointMotorControlArray(
            self.body, self.joints, p.VELOCITY_CONTROL, forces=[0.0] * self.n,
            physicsClientId=self.cid,
        )
        self.t = 0.0
        self._state: tuple[np.ndarray, np.ndarray] | None = None  # (q, q̇) since the last change
        self.reset(np.zeros(self.n) if q0 is None else q0, qd0)

    # ---------------------------------------------------------------- state
    def reset(self, q: np.ndarray, qd: np.ndarray | None = None) -> None:
        q = np.asarray(q, dtype=float)
        qd = np.zeros(self.n) if qd is None else np.asarray(qd, dtype=float)
        if q.shape != (self.n,) or qd.shape != (self.n,):
            raise ValueError(f"q and qd must have shape ({self.n},)")
        for j, qi, vi in zip(self.joints, q, qd, strict=True):
            p.resetJointState(self.body, j, float(qi), float(vi), physicsClientId=self.cid)
        self._state = None
        self.t = 0.0

    def state(self) -> tuple[np.ndarray, np.ndarray]:
        """Joint positions and velocities (q, q̇), fresh arrays. Read from the simulator once
        per change of its state (the control loop asks after a step and again at the start of
        the next one)."""
        if self._state is None:
            states = p.getJointStates(self.body, self.joints, physicsClientId=self.cid)
            self._state = (np.array([s[0] for s in states]), np.array([s[1] for s in states]))
        return self._state[0].copy(), self._state[1].copy()

    def _link_indices(self, frames: Sequence[str]) -> list[int]:
        """PyBullet's link indices of the named frames (kept per sequence of names)."""
        key = tuple(frames)
        idx = self._indices.get(key)
        if idx is None:
            idx = self._indices[key] = [self.frame_index[f] for f in key]
        return idx

    def frame_positions(self, frames: Sequence[str]) -> np.ndarray:
        """(k, 2) x-y positions of the named frames, read from the simulator."""
        idx = self._link_indices(frames)
        states = p.getLinkStates(
            self.body, idx, computeForwardKinematics=1, physicsClientId=self.cid
        )
        # Index 0 (the centre of mass) is exact in double precision; index 4 (the URDF link
        # frame) is passed through single precision (~1e-8 m). The frame links are massless
        # with their inertial origin at the frame, so their centre of mass is the frame.
        return np.array([s[0][:2] for s in states])

    def frame_velocities(self, frames: Sequence[str]) -> np.ndarray:
        """(k, 2) x-y linear velocities of the named frames (J(q) q̇, measured)."""
        return self.frame_positions_velocities(frames)[1]

    def frame_positions_velocities(self, frames: Sequence[str]) -> tuple[np.ndarray, np.ndarray]:
        """``frame_positions`` and ``frame_velocities`` from one query of the simulator (the
        same numbers: the positions do not depend on the velocity flag)."""
        idx = self._link_indices(frames)
        states = p.getLinkStates(
            self.body, idx, computeLinkVelocity=1, computeForwardKinematics=1,
            physicsClientId=self.cid,
        )
        return np.array([s[0][:2] for s in states]), np.array([s[6][:2] for s in states])

    def point_world(self, link: int, point: np.ndarray) -> np.ndarray:
        """World position (3,) of a point given in the local frame of ``link`` (0-based)."""
        s = p.getLinkState(
            self.body, self.link_index[link], computeForwardKinematics=1,
            physicsClientId=self.cid,
        )
        com, orn = np.array(s[0]), s[1]
        rot = np.array(p.getMatrixFromQuaternion(orn)).reshape(3, 3)
        # the inertial frame is at (0, l/2, 0) with no rotation (see PlanarArm.to_urdf)
        local = np.asarray(point, dtype=float) - np.array([0.0, self.arm.lengths[link] / 2, 0.0])
        return rot @ local + com

    # ---------------------------------------------------------------- stepping
    def step(
        self,
        tau: np.ndarray,
        force: np.ndarray | None = None,
        force_link: int = -1,
        force_point: np.ndarray | None = None,
    ) -> None:
        """Apply joint torques τ (and optionally a world force at a point of a link, held for
        this step) and integrate one step dt."""
        tau = np.asarray(tau, dtype=float)
        forces = tau.tolist()
        if tau.shape != (self.n,) or not all(map(math.isfinite, forces)):
            raise ValueError(f"torques must be {self.n} finite values, got {tau}")
        p.setJointMotorControlArray(
            self.body, self.joints, p.TORQUE_CONTROL, forces=forces, physicsClientId=self.cid,
        )
        if force is not None:
            link = force_link % self.n
            point = (
                np.array([0.0, self.arm.lengths[link], 0.0]) if force_point is None
                else np.asarray(force_point, dtype=float)
            )
            f3 = np.zeros(3)
            f3[: len(force)] = force
            p.applyExternalForce(
                self.body, self.link_index[link], f3.tolist(),
                self.point_world(link, point).tolist(), p.WORLD_FRAME,
                physicsClientId=self.cid,
            )
        p.stepSimulation(physicsClientId=self.cid)
        self._state = None
        self.t += self.dt
