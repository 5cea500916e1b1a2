"""PyBullet backends of the iCub left arm (chapter 5): the whole arm's dynamics under gravity,
driven by joint-level controllers that receive the control loop's q̇* (§5.3).

Two controllers, both running at the physics rate (``sim_dt``, several substeps per control
period ``dt``):

* ``simulator`` (what the thesis's ODE iCub simulator did, §5.3): a joint-level *torque* PID
  tracking the commanded velocity, stiff and gravity compensated,
  τ = g(q) + K_p (q_ref − q) + K_d (q̇* − q̇) + K_i ∫(q_ref − q), with q_ref the integral of
  the commands; it reads the true joint state.
* ``robot`` (the emulated iCub, §5.3.1-5.3.2): a joint-level *velocity* PID with the limited
  torque of its motors, no gravity compensation and no dynamic model,
  τ = sat(K_v (q̇*_d − q̂̇) + K_i (q_ref − q̂) , ±τ_max), where q̂ are the encoder readings
  (positions quantised to ``encoder_resolution_deg``), q̂̇ their finite difference over
  ``velocity_window`` substeps, q̇*_d the command delayed by ``latency`` s, and
  q_ref − q̂ = ∫(q̇*_d − q̂̇) the integral of the velocity error (clamped, anti-windup). What
  the loop sees is what the encoders give; operational positions are then computed from the
  analytic model (Pinocchio plays KDL's part, §5.2).

Nothing is added to the results: the differences between the two backends (soft tracking,
sag under gravity, delay, quantisation, the contact with the board) come from the mechanics.
The board (numpad and circle) is a static box whose face is a real contact surface for the
fingertip's collision sphere.
"""

from __future__ import annotations

import math
import os
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pybullet as p

from redlearn.robots.icub import ARM_JOINTS, ICubArm, reduced_urdf
from redlearn.sim.icub_controllers import torque_pid, velocity_pid
from redlearn.sim.pybullet_client import PyBulletClient

BACKENDS = ("simulator", "robot")
#: the body PyBullet simulates: ``reduced`` (4 links holding the merged inertias, from the
#: Pinocchio model; the fast one, used by the experiments; its free motion is Pinocchio's ABA to
#: 1e-10) or ``pruned`` (the iCub URDF's own links from the base to the hand, every locked joint
#: a fixed joint: the independent check of the kinematics and the inverse dynamics, which agree
#: with Pinocchio's; not stepped: its free motion drifts from ABA by 1e-4 rad in 3 ms)
BODIES = ("reduced", "pruned")


@dataclass(frozen=True)
class Board:
    """A static box in front of the robot: its surface is the plane x = ``surface_x``
    (root_link; the robot looks along −x, so the surface faces +x, toward it), centred at
    (y, z) = ``centre_yz``, ``size_yz`` wide, ``thickness`` deep behind the surface."""

    surface_x: float
    centre_yz: tuple[float, float]
    size_yz: tuple[float, float] = (0.4, 0.4)
    thickness: float = 0.02
    friction: float = 0.3


class JointControlled(PyBulletClient):
    """A fixed-base body in PyBullet whose joints take the control loop's q̇* through one of
    the two joint-level controllers (module docstring): the parts that do not depend on which
    body it is. A subclass gives the gravity torques of the ``simulator``'s compensation
    (:meth:`gravity_torques`) and calls :meth:`_start`."""

    backend: str

    def _start(self, urdf: str, joint_names: Sequence[str], gravity: float, backend: str,
               params: dict, dt: float) -> dict[str, int]:
        """Connect, load ``urdf`` (fixed base, its inertias, gravity along -z), find the
        controlled joints by name, zero the damping, disable the default motors; returns the
        links' indices by name."""
        if backend not in BACKENDS:
            raise ValueError(f"backend must be one of {BACKENDS}, got {backend!r}")
        self.backend = backend
        self.n = len(joint_names)
        self.dt = float(dt)
        sim_dt = float(params["sim_dt"])
        if not (sim_dt > 0 and self.dt > 0):
            raise ValueError("dt and sim_dt must be positive")
        self.substeps = int(round(self.dt / sim_dt))
        if self.substeps < 1 or abs(self.substeps * sim_dt - self.dt) > 1e-9:
            raise ValueError(f"dt ({self.dt}) must be a multiple of sim_dt ({sim_dt})")
        self.sim_dt = sim_dt
        self.p = {k: (np.asarray(v, dtype=float) if isinstance(v, list) else v)
                  for k, v in params.items()}
        self.cid = p.connect(p.DIRECT)
        if self.cid < 0:
            raise RuntimeError("could not start a PyBullet DIRECT client")
        p.resetSimulation(physicsClientId=self.cid)
        p.setGravity(0.0, 0.0, -gravity, physicsClientId=self.cid)
        p.setTimeStep(sim_dt, physicsClientId=self.cid)
        p.setPhysicsEngineParameter(deterministicOverlappingPairs=1, numSubSteps=0,
                                    physicsClientId=self.cid)
        fd, path = tempfile.mkstemp(suffix=".urdf", prefix="redlearn_icub_")
        try:
            with os.fdopen(fd, "w") as fh:
                fh.write(urdf)
            self.body = p.loadURDF(
                path, useFixedBase=True,
                flags=p.URDF_USE_INERTIA_FROM_FILE,
                physicsClientId=self.cid)
        finally:
            os.unlink(path)
        joints, links = {}, {}
        for j in range(p.getNumJoints(self.body, physicsClientId=self.cid)):
            info = p.getJointInfo(self.body, j, physicsClientId=self.cid)
            joints[info[1].decode()] = j
            links[info[12].decode()] = j
        self.joints = [joints[name] for name in joint_names]
        for name, gain in self.p.items():
            if isinstance(gain, np.ndarray) and gain.shape != (self.n,):
                raise ValueError(f"{backend}.{name}: one value per joint ({self.n}), got "
                                 f"{gain.shape[0] if gain.ndim else 'a scalar'}")
        for j in range(-1, p.getNumJoints(self.body, physicsClientId=self.cid)):
            p.changeDynamics(self.body, j, linearDamping=0.0, angularDamping=0.0,
                             jointDamping=float(self.p.get("joint_damping", 0.0)),
                             maxJointVelocity=1.0e4, physicsClientId=self.cid)
        p.setJointMotorControlArray(self.body, self.joints, p.VELOCITY_CONTROL,
                                    forces=[0.0] * self.n, physicsClientId=self.cid)
        self.t = 0.0
        self.torque_saturated = 0  # substeps in which a joint's torque hit its limit
        return links

    def gravity_torques(self, q: np.ndarray) -> np.ndarray:
        """g(q) of the analytic model, the ``simulator`` controller's compensation."""
        raise NotImplementedError

    # ---------------------------------------------------------------- the board
    def _add_board(self, board: Board | None, tip_link: int) -> None:
        """The static box of ``board`` (none if None), its face a contact surface for the
        collision shape of link ``tip_link`` (the fingertip's sphere)."""
        self.board_id = None
        self.board = board
        if board is None:
            return
        half = [board.thickness / 2, board.size_yz[0] / 2, board.size_yz[1] / 2]
        shape = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=self.cid)
        centre = [board.surface_x - board.thickness / 2, board.centre_yz[0], board.centre_yz[1]]
        self.board_id = p.createMultiBody(0.0, shape, -1, centre, physicsClientId=self.cid)
        p.changeDynamics(self.board_id, -1, lateralFriction=board.friction,
                         physicsClientId=self.cid)
        p.changeDynamics(self.body, tip_link, lateralFriction=board.friction,
                         physicsClientId=self.cid)
        self._tip_link = tip_link

    def contact_force(self) -> float:
        """Normal force (N) between the fingertip and the board, 0 without contact."""
        if self.board_id is None:
            return 0.0
        pts = p.getContactPoints(self.body, self.board_id, self._tip_link, -1,
                                 physicsClientId=self.cid)
        return float(sum(c[9] for c in pts))

    # ---------------------------------------------------------------- state
    def reset(self, q: np.ndarray) -> None:
        """At rest at q; the controllers' references, the encoders' history and the command
        queue restart there."""
        q = np.asarray(q, dtype=float)
        if q.shape != (self.n,):
            raise ValueError(f"q must have shape ({self.n},), got {q.shape}")
        for j, qi in zip(self.joints, q, strict=True):
            p.resetJointState(self.body, j, float(qi), 0.0, physicsClientId=self.cid)
        self._true = (q.copy(), np.zeros(self.n))
        self.q_ref = q.copy()
        self._integral = np.zeros(self.n)
        self._tau = np.zeros(self.n)
        if self.backend == "robot":
            res = math.radians(float(self.p["encoder_resolution_deg"]))
            lat = int(round(float(self.p["latency"]) / self.sim_dt))
            window = int(self.p["velocity_window"])
            self._res = res
            self._queue = np.zeros((lat, self.n))
            self._head = np.zeros(1, dtype=np.int64)
            self._enc = np.tile(np.round(q / res) * res, (window + 1, 1))
            self._enc_head = np.zeros(1, dtype=np.int64)
            self._q_seen = self._enc[0].copy()
            self._qd_seen = np.zeros(self.n)
        self.t = 0.0

    def _read(self) -> None:
        states = p.getJointStates(self.body, self.joints, physicsClientId=self.cid)
        self._true = (np.array([s[0] for s in states]), np.array([s[1] for s in states]))

    def true_state(self) -> tuple[np.ndarray, np.ndarray]:
        """The simulator's joint positions and velocities."""
        return self._true[0].copy(), self._true[1].copy()

    def state(self) -> tuple[np.ndarray, np.ndarray]:
        """What the loop sees: the true state (``simulator``) or, on ``robot``, the encoders'
        positions and their finite-difference velocity as the joint controller last read
        them (at the start of the last physics substep)."""
        if self.backend != "robot":
            return self.true_state()
        return self._q_seen.copy(), self._qd_seen.copy()

    # ---------------------------------------------------------------- stepping
    def step(self, qd_cmd: np.ndarray) -> None:
        """Hold the command q̇* for one control period: ``substeps`` physics steps, each with
        the backend's joint controller (one compiled call, :mod:`redlearn.sim.icub_controllers`)."""
        qd_cmd = np.asarray(qd_cmd, dtype=float)
        if qd_cmd.shape != (self.n,) or not np.all(np.isfinite(qd_cmd)):
            raise ValueError(f"q̇* must be {self.n} finite values, got {qd_cmd}")
        par, tau, sim_dt = self.p, self._tau, self.sim_dt
        robot = self.backend == "robot"
        body, joints, cid = self.body, self.joints, self.cid
        for _ in range(self.substeps):
            q, qd = self._true
            if robot:
                self.torque_saturated += velocity_pid(
                    q, qd_cmd, self._queue, self._head, self._enc, self._enc_head, self.q_ref,
                    par["kv"], par["ki"], float(par["integral_limit"]), par["torque_limit"],
                    self._res, sim_dt, self._q_seen, self._qd_seen, tau)
            else:
                torque_pid(q, qd, qd_cmd, self.q_ref, self._integral, par["kp"], par["kd"],
                           par["ki"], self.gravity_torques(q), sim_dt, tau)
            p.setJointMotorControlArray(body, joints, p.TORQUE_CONTROL, forces=tau.tolist(),
                                        physicsClientId=cid)
            p.stepSimulation(physicsClientId=cid)
            self._read()
        self.t += self.dt

    def settle(self, duration: float) -> None:
        """Hold still (q̇* = 0) for ``duration`` s, then restart the clock: the arm rests where
        its controllers hold it (on ``robot``, sagged under gravity with the integral term
        loaded), as a robot standing in its controllers before an experiment."""
        for _ in range(int(round(float(duration) / self.dt))):
            self.step(np.zeros(self.n))
        self.t = 0.0


class ICubPyBullet(JointControlled):
    """The left arm of iCub in PyBullet (fixed base, gravity along -z of root_link).

    Args:
        arm: the analytic model (its spec gives the URDF; the simulator's gravity
            compensation reads its g(q)).
        backend: ``"simulator"`` or ``"robot"`` (module docstring).
        params: that backend's config section (gains, limits, rates; see the schema).
        dt: control period (s): one :meth:`step` runs ``round(dt / sim_dt)`` physics steps.
        q0: initial joint positions (rad), at rest.
        board: optional contact surface.
        body: ``"reduced"`` or ``"pruned"`` (:data:`BODIES`).
        body_arm: the arm the simulator's body is built from, when it differs from the
            model ``arm`` the loop computes with (issue 29 §3: a hand placed a few
            millimetres and degrees off what the model says); ``reduced`` body only. The
            controlled points' true positions are this arm's; ``frame_positions`` on ``robot``
            stay the model's at the encoders.
    """

    space_dim = 3  # positions of the controlled points are 3-D

    def __init__(self, arm: ICubArm, backend: str, params: dict, dt: float,
                 q0: np.ndarray, board: Board | None = None, body: str = "reduced",
                 body_arm: ICubArm | None = None) -> None:
        if body not in BODIES:
            raise ValueError(f"body must be one of {BODIES}, got {body!r}")
        if body_arm is not None and body != "reduced":
            raise ValueError("body_arm needs the reduced body")
        self.arm = arm
        real = arm if body_arm is None else body_arm
        links = self._start(real.to_urdf() if body == "reduced" else reduced_urdf(arm.spec),
                            ARM_JOINTS, arm.spec.gravity, backend, params, dt)
        # the controlled points: a link of the URDF and an offset in its frame
        self._point_link: dict[str, int] = {}
        self._point_offset: dict[str, np.ndarray] = {}
        for name, (link, offset) in arm.spec.points.items():
            if body == "reduced":
                i, off = real.link_offset(name)
                link, offset = f"link{i + 1}", off
            if link not in links:
                raise ValueError(f"points.{name}: no link {link!r} on the arm")
            self._point_link[name] = links[link]
            self._point_offset[name] = np.asarray(offset, dtype=float)
        self._add_board(board, self._point_link["fingertip"])
        self.reset(q0)

    def gravity_torques(self, q: np.ndarray) -> np.ndarray:
        """The arm's g(q) (:meth:`ICubArm.gravity_torques`)."""
        return self.arm.gravity_torques(q)

    # ---------------------------------------------------------------- sensing
    def point_positions(self, points: Sequence[str]) -> np.ndarray:
        """(k, 3) true positions of the controlled points, read from the simulator."""
        out = np.empty((len(points), 3))
        idx = [self._point_link[pt] for pt in points]
        states = p.getLinkStates(self.body, idx, computeForwardKinematics=1,
                                 physicsClientId=self.cid)
        for i, (pt, s) in enumerate(zip(points, states, strict=True)):
            rot = np.array(p.getMatrixFromQuaternion(s[5])).reshape(3, 3)
            out[i] = np.array(s[4]) + rot @ self._point_offset[pt]
        return out

    def point_jacobian(self, point: str) -> np.ndarray:
        """PyBullet's own 3×4 linear Jacobian of a controlled point at the current
        configuration: column i is the point's velocity v_com + ω × (x − x_com) with unit
        velocity of joint i, read from the simulator's link velocities (the state is restored
        afterwards). (``calculateJacobian`` disagrees with these velocities on this body.)"""
        q, qd = self.true_state()
        li = self._point_link[point]
        J = np.empty((3, self.n))
        for i in range(self.n):
            for k, (j, qk) in enumerate(zip(self.joints, q, strict=True)):
                p.resetJointState(self.body, j, float(qk), 1.0 if k == i else 0.0,
                                  physicsClientId=self.cid)
            s = p.getLinkState(self.body, li, computeLinkVelocity=1, computeForwardKinematics=1,
                               physicsClientId=self.cid)
            rot = np.array(p.getMatrixFromQuaternion(s[5])).reshape(3, 3)
            r = np.array(s[4]) + rot @ self._point_offset[point] - np.array(s[0])
            J[:, i] = np.array(s[6]) + np.cross(np.array(s[7]), r)
        for j, qk, vk in zip(self.joints, q, qd, strict=True):
            p.resetJointState(self.body, j, float(qk), float(vk), physicsClientId=self.cid)
        return J

    def frame_positions(self, frames: Sequence[str]) -> np.ndarray:
        """The control loop's measured positions: the analytic model at the joints the loop
        sees (on ``robot``, the encoders: KDL's part, §5.2); on ``simulator`` the simulator's
        own (true) positions."""
        if self.backend != "robot":
            return self.point_positions(frames)
        q, _ = self.state()
        return np.array([self.arm.position(q, f) for f in frames])

    def frame_velocities(self, frames: Sequence[str]) -> np.ndarray:
        """(k, 3) velocities ν = J(q) q̇ of the controlled points at the state the loop sees
        (the analytic model, as the positions on ``robot``): what an XCSF task model learns."""
        q, qd = self.state()
        return np.array([self.arm.jacobian(q, f) @ qd for f in frames])

