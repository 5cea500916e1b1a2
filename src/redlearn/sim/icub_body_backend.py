"""PyBullet backends of iCub's upper body (issue 28 §2): the bodies of 7 to 20 joints of
:class:`~redlearn.robots.icub_body.ICubBody` under gravity, with chapter 5's two backends
(:mod:`redlearn.sim.icub_backend`): ``simulator`` (stiff, the true joints) and ``robot``
(quantised, delayed encoders, torque-limited motors, no dynamic model).

The body PyBullet simulates is :meth:`ICubBody.to_urdf` (one link per joint holding the merged
inertias of the locked links; PyBullet gives Pinocchio's hand positions to 1e-6 m and its
inverse dynamics to 1e-8), with the URDF's joint limits (PyBullet's joint stops) and, if the
experiment has a board, a collision sphere at the left fingertip (chapter 5's). The gains and
limits are given per sub-chain (:func:`joint_gains`): the torso's 3 joints, an arm's 7 (both
arms the same: the right arm mirrors the left), the neck's 3.

Chapter 5's controllers compute the joint torques explicitly, once per physics step. On these
bodies that cannot be stiff: the free wrist leaves the shoulder an effective inertia of 1e-4
kg·m², the explicit damping at 1 kHz must then stay below ~0.1 N·m·s/rad (chapter 5's gains
diverge in 30 ms), and joints that soft give way to the torso's motion (the exact models miss
their goals by 30 cm). Both backends of the upper body therefore give their inner loop to the
simulator's motors, which PyBullet solves implicitly with the contacts (as ODE's motors in the
thesis's iCub simulator), each with a limited torque ``torque_limit``:

* ``simulator``: a position motor on (q_ref, q̇*), q_ref the commands integrated, gains
  ``position_gain`` and ``velocity_gain`` (PyBullet's, dimensionless), on the true joints:
  stiff, and holding against gravity without a model;
* ``robot``: chapter 5's encoders (quantised, a finite-difference velocity) and command
  latency, and a velocity motor asked for q̇*_d + K_pos (q_ref − q̂)
  (:func:`~redlearn.sim.icub_controllers.velocity_servo`): no gravity compensation, no model.

What the loop sees is what :meth:`state` gives (the true joints on ``simulator``, the encoders
on ``robot``); the experiments compute the tasks' measured values from the analytic model at
those joints (Pinocchio plays KDL's part, §5.2); the reach is scored at the true joints, the
board experiments at the measured positions (chapter 5's).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import pybullet as p

from redlearn.robots.icub_body import CHAINS, ICubBody
from redlearn.sim.icub_backend import Board, JointControlled
from redlearn.sim.icub_controllers import velocity_servo

GAIN_CHAINS = {"torso": "torso", "left_arm": "arm", "right_arm": "arm", "neck": "neck"}
"""The group of gains of each sub-chain: both arms take the ``arm`` values."""


def joint_gains(body: ICubBody, params: Mapping[str, Any]) -> dict[str, Any]:
    """A backend's parameters with each per-sub-chain gain (a mapping ``{torso: [3 values],
    arm: [7], neck: [3]}``) expanded to one value per joint of ``body``, in the order of
    ``body.joints``; scalars pass through."""
    chain_of = {j: c for c, joints in CHAINS.items() for j in joints}
    out: dict[str, Any] = {}
    for name, value in params.items():
        if not isinstance(value, Mapping):
            out[name] = value
            continue
        per_joint = []
        for joint in body.joints:
            chain = chain_of[joint]
            group = GAIN_CHAINS[chain]
            if group not in value:
                raise ValueError(f"{name}: no gains for the {group} (joint {joint})")
            values = list(value[group])
            if len(values) != len(CHAINS[chain]):
                raise ValueError(f"{name}.{group}: one value per joint of the {chain} "
                                 f"({len(CHAINS[chain])}), got {len(values)}")
            per_joint.append(float(values[CHAINS[chain].index(joint)]))
        out[name] = per_joint
    return out


class ICubBodyPyBullet(JointControlled):
    """An upper body of :class:`ICubBody` in PyBullet (fixed base, gravity along -z).

    Args:
        body: the analytic model (its URDF, its g(q) for the ``simulator``'s compensation).
        backend: ``"simulator"`` or ``"robot"``.
        params: that backend's parameters, gains per sub-chain (:func:`joint_gains`), and
            ``solver_iterations``, the iterations of PyBullet's constraint solver (the motors
            and the contacts; its default, 50, moves the reach's final error by 1e-6 m at 2x the
            cost).
        dt: control period (s), a multiple of ``params["sim_dt"]``.
        q0: initial joint positions (order of ``body.joints``), at rest.
        board: optional contact surface for the left fingertip's sphere of radius
            ``tip_radius`` (m).
    """

    def __init__(self, body: ICubBody, backend: str, params: Mapping[str, Any], dt: float,
                 q0: np.ndarray, board: Board | None = None, tip_radius: float = 0.005) -> None:
        self.model = body
        tips = {"left_hand": float(tip_radius)} if board is not None else None
        links = self._start(body.to_urdf(tips), body.joints, 9.81, backend,
                            joint_gains(body, params), dt)
        p.setPhysicsEngineParameter(numSolverIterations=int(params["solver_iterations"]),
                                    physicsClientId=self.cid)
        # what every substep passes to the motors and checks against, built once
        limit = self.p["torque_limit"]
        self._forces = limit.tolist()
        self._saturated_at = (1.0 - 1e-6) * limit
        if self.backend == "simulator":
            self._gains = (self.p["position_gain"].tolist(), self.p["velocity_gain"].tolist())
        self._add_board(board, links[f"link_{body.link_offset('left_hand')[0]}"])
        self.reset(q0)

    def step(self, qd_cmd: np.ndarray) -> None:
        """Hold q̇* for one control period: each substep asks the motors, their torque limited
        to ``torque_limit``, for the velocities of :func:`velocity_servo` (``robot``) or for
        the reference (q_ref ← q_ref + q̇* sim_dt, q̇*) (``simulator``: PyBullet's implicit
        position motor of gains ``position_gain``, ``velocity_gain``)."""
        qd_cmd = np.asarray(qd_cmd, dtype=float)
        if qd_cmd.shape != (self.n,) or not np.all(np.isfinite(qd_cmd)):
            raise ValueError(f"q̇* must be {self.n} finite values, got {qd_cmd}")
        par, target, forces = self.p, self._tau, self._forces
        robot = self.backend == "robot"
        if robot:
            k_pos, e_max = par["k_pos"], float(par["integral_limit"])
        else:
            ref_step, targets_v = qd_cmd * self.sim_dt, qd_cmd.tolist()
            position_gains, velocity_gains = self._gains
        for _ in range(self.substeps):
            if robot:
                velocity_servo(self._true[0], qd_cmd, self._queue, self._head, self._enc,
                               self._enc_head, self.q_ref, k_pos, e_max, self._res,
                               self.sim_dt, self._q_seen, self._qd_seen, target)
                p.setJointMotorControlArray(self.body, self.joints, p.VELOCITY_CONTROL,
                                            targetVelocities=target.tolist(), forces=forces,
                                            physicsClientId=self.cid)
            else:
                self.q_ref += ref_step
                p.setJointMotorControlArray(
                    self.body, self.joints, p.POSITION_CONTROL,
                    targetPositions=self.q_ref.tolist(), targetVelocities=targets_v,
                    forces=forces, positionGains=position_gains, velocityGains=velocity_gains,
                    physicsClientId=self.cid)
            p.stepSimulation(physicsClientId=self.cid)
            states = p.getJointStates(self.body, self.joints, physicsClientId=self.cid)
            self._true = (np.array([st[0] for st in states]), np.array([st[1] for st in states]))
            applied = np.abs([st[3] for st in states])
            self.torque_saturated += int(np.any(applied >= self._saturated_at))
        self.t += self.dt
