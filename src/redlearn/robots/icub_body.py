"""iCub beyond the left arm (issue 28, §7.2.2): the torso, both arms with their wrists and the
neck of the iCub v1 of example-robot-data, as one reduced Pinocchio model of 4 to 20 joints.

The thesis stops at 4 joints and names the limit: "going beyond 10 degrees of freedom, within a
reasonable amount of time, is still out of reach with the current methods" (§7.2.2). The bodies
of :data:`BODIES` grow from chapter 5's arm to the upper body:

====  =====================================================================================
dof   joints
====  =====================================================================================
4     left shoulder (3) + elbow: chapter 5's arm
7     + the left wrist (3)
10    torso (3) + left arm (7)
17    torso + both arms
20    torso + both arms + neck (3)
====  =====================================================================================

Every other joint is locked at 0 (the URDF's neutral posture: legs straight, the hands' joints
are not in this URDF). Joint limits are the URDF's. Like chapter 5's :class:`~redlearn.robots.
icub.ICubArm`, everything is in ``root_link`` (x backward, y to the robot's right, z up).

Points: each hand's fingertip (chapter 5's, on the ``l_hand`` frame; the right one mirrored,
which the same joint angles mirror to ~1e-6 m: the URDF's numbers are rounded). Frames, for the
models learnt by sub-chain (:mod:`redlearn.control.composition`): each shoulder's base (the
placement of the first shoulder joint, fixed to the chest: it moves with the torso only) and the
head (the gaze: its forward axis).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from redlearn.robots.icub import icub_urdf_path, revolute_axis

CHAINS: dict[str, tuple[str, ...]] = {
    "torso": ("torso_pitch", "torso_roll", "torso_yaw"),
    "left_arm": ("l_shoulder_pitch", "l_shoulder_roll", "l_shoulder_yaw", "l_elbow",
                 "l_wrist_prosup", "l_wrist_pitch", "l_wrist_yaw"),
    "right_arm": ("r_shoulder_pitch", "r_shoulder_roll", "r_shoulder_yaw", "r_elbow",
                  "r_wrist_prosup", "r_wrist_pitch", "r_wrist_yaw"),
    "neck": ("neck_pitch", "neck_roll", "neck_yaw"),
}
"""The sub-chains, each from its base outwards."""

BODIES: dict[int, tuple[str, ...]] = {
    4: CHAINS["left_arm"][:4],
    7: CHAINS["left_arm"],
    10: CHAINS["torso"] + CHAINS["left_arm"],
    17: CHAINS["torso"] + CHAINS["left_arm"] + CHAINS["right_arm"],
    20: CHAINS["torso"] + CHAINS["left_arm"] + CHAINS["right_arm"] + CHAINS["neck"],
}
"""The controlled joints of each body, by its number of degrees of freedom."""

POINTS: dict[str, tuple[str, str, tuple[float, float, float]]] = {
    "left_hand": ("left_arm", "l_hand", (0.0625, 0.0, -0.016)),  # chapter 5's fingertip
    "right_hand": ("right_arm", "r_hand", (0.0625, 0.0, 0.016)),  # its mirror image
}
"""The controlled points: (the chain that moves it, link, offset in that link's frame, m); a
body has the points of the chains it moves."""

BASE_FRAMES: dict[str, str] = {
    "left_arm": "l_shoulder_pitch",
    "right_arm": "r_shoulder_pitch",
    "neck": "neck_pitch",
}
"""The base frame of a sub-chain: the placement of its first joint in the parent link (fixed to
the chest), named ``<chain>_base``. Its pose depends on the torso's joints only."""

GAZE = "gaze"
"""The gaze task (20 joints): the head's forward axis, its 2 rows :data:`GAZE_ROWS`."""
GAZE_ROWS = slice(1, 3)
"""The rows of the gaze direction the gaze task controls (y, z: lateral and vertical)."""
TASK_CHAINS: dict[str, str] = {"left_hand": "left_arm", "right_hand": "right_arm",
                               GAZE: "neck"}
"""The sub-chain that moves each task (with the torso, if the body has it)."""

NULL_INERTIA_RADIUS = 0.03
"""m: the radius of the solid sphere given to a link with a mass and no rotational inertia
(:class:`ICubBody`; a choice: the URDF's point masses cannot be simulated)."""

_LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED


@dataclass(frozen=True)
class Pose:
    """A frame's position (3) and orientation (3×3) in ``root_link``."""

    position: np.ndarray
    rotation: np.ndarray


class ICubBody:
    """The reduced Pinocchio model of a body of :data:`BODIES` (the analytic truth).

    Positions and 3×n Jacobians of the points, poses and 6×n Jacobians (linear velocity of the
    origin, angular velocity, both in ``root_link`` axes) of the frames, in ``root_link``.
    """

    def __init__(self, dof: int = 17) -> None:
        if dof not in BODIES:
            raise ValueError(f"dof must be one of {sorted(BODIES)}, got {dof!r}")
        self.dof = dof
        self.joints = BODIES[dof]
        full = pin.buildModelFromUrdf(str(icub_urdf_path()))
        lock = [full.getJointId(n) for n in full.names[1:] if n not in self.joints]
        model = pin.buildReducedModel(full, lock, pin.neutral(full))
        order = tuple(model.names[1:])
        if sorted(order) != sorted(self.joints) or model.nq != model.nv:
            raise RuntimeError(f"unexpected reduced joints {order} (nq {model.nq}, nv "
                               f"{model.nv})")
        #: column of each joint of :attr:`joints` in Pinocchio's order (its tree order)
        self._col = np.array([order.index(j) for j in self.joints])
        self.model = model
        self.model.gravity.linear = np.array([0.0, 0.0, -9.81])
        #: the joints whose link the URDF gives a mass but no rotational inertia (the head, and
        #: the wrist_pitch and neck links of 0.1 kg): each gets a solid sphere's, of radius
        #: :data:`NULL_INERTIA_RADIUS` about its centre of mass, so that a simulator can move it
        #: (the kinematics and the gravity torques do not change)
        self.inertia_added: tuple[str, ...] = ()
        for i in range(1, model.njoints):
            Y = model.inertias[i]
            if Y.mass > 0 and np.abs(Y.inertia).max() < 1e-12:
                moment = 0.4 * Y.mass * NULL_INERTIA_RADIUS ** 2
                model.inertias[i] = pin.Inertia(Y.mass, Y.lever, moment * np.eye(3))
                self.inertia_added += (model.names[i],)
        self.frame_ids: dict[str, int] = {}
        for name, (chain, link, offset) in POINTS.items():
            if CHAINS[chain][0] not in self.joints:
                continue  # the other arm is not in this body
            parent = self.model.getFrameId(link)
            f = self.model.frames[parent]
            placement = f.placement * pin.SE3(np.eye(3), np.asarray(offset, dtype=float))
            self.frame_ids[name] = self.model.addFrame(
                pin.Frame(name, f.parentJoint, parent, placement, pin.FrameType.OP_FRAME))
        for chain, joint in BASE_FRAMES.items():
            if joint not in self.joints:
                continue
            j = self.model.getJointId(joint)
            parent_joint = self.model.parents[j]
            parent_frame = (self.model.getFrameId(self.model.names[parent_joint])
                            if parent_joint else 0)  # the parent joint's frame, or the world's
            placement = self.model.jointPlacements[j]
            self.frame_ids[f"{chain}_base"] = self.model.addFrame(pin.Frame(
                f"{chain}_base", parent_joint, parent_frame, placement, pin.FrameType.OP_FRAME))
        if "neck_yaw" in self.joints:
            self.frame_ids["head"] = self.model.getFrameId("head")
        self.data = self.model.createData()
        self._q_kin: bytes | None = None  # the configuration data's kinematics are at
        self.n = self.model.nv
        lo, hi = self.model.lowerPositionLimit, self.model.upperPositionLimit
        self.lower = np.asarray(lo)[self._col].copy()
        self.upper = np.asarray(hi)[self._col].copy()
        self.points = tuple(p for p in POINTS if p in self.frame_ids)
        #: the tasks in priority order: the hands, then the gaze if the body moves the neck
        self.tasks = self.points + ((GAZE,) if "head" in self.frame_ids else ())

    # -- joint order: callers use the order of :attr:`joints`, Pinocchio its tree order -------
    def _pin_q(self, q: np.ndarray) -> np.ndarray:
        q = np.asarray(q, dtype=float)
        if q.shape != (self.n,):
            raise ValueError(f"q must have shape ({self.n},), got {q.shape}")
        out = np.empty(self.n)
        out[self._col] = q
        return out

    def columns(self, chain: str) -> np.ndarray:
        """Indices (in :attr:`joints`) of the joints of a sub-chain of :data:`CHAINS`."""
        return np.array([self.joints.index(j) for j in CHAINS[chain] if j in self.joints])

    def _fid(self, name: str) -> int:
        if name not in self.frame_ids:
            raise ValueError(f"the {self.dof}-DOF body has no point or frame {name!r}; it has "
                             f"{sorted(self.frame_ids)}")
        return self.frame_ids[name]

    def _kinematics(self, q: np.ndarray) -> None:
        """Joint Jacobians and frame placements at q, once per configuration: the tasks'
        values, Jacobians and poses at the same q (a control step, a sample) share them."""
        pq = self._pin_q(q)
        key = pq.tobytes()
        if key != self._q_kin:
            pin.computeJointJacobians(self.model, self.data, pq)
            pin.updateFramePlacements(self.model, self.data)
            self._q_kin = key

    def position(self, q: np.ndarray, point: str) -> np.ndarray:
        """Position (3) of a point or a frame's origin."""
        self._kinematics(q)
        return self.data.oMf[self._fid(point)].translation.copy()

    def frame_index(self, name: str) -> int:
        """The Pinocchio index of a point, a frame of :attr:`frame_ids` or any frame of the
        model (a link's or a joint's, e.g. ``l_elbow``), for :meth:`frame_positions`."""
        if name in self.frame_ids:
            return self.frame_ids[name]
        if not self.model.existFrame(name):
            raise ValueError(f"the {self.dof}-DOF body has no frame {name!r}")
        return self.model.getFrameId(name)

    def frame_positions(self, q: np.ndarray, frames: np.ndarray) -> np.ndarray:
        """Positions (k, 3) of the frames of indices ``frames`` (:meth:`frame_index`), from one
        forward kinematics."""
        self._kinematics(q)
        return np.array([self.data.oMf[int(i)].translation for i in frames])

    def pose(self, q: np.ndarray, frame: str) -> Pose:
        """Position and orientation of a frame (or a point: the frame it is on, moved)."""
        self._kinematics(q)
        M = self.data.oMf[self._fid(frame)]
        return Pose(M.translation.copy(), M.rotation.copy())

    def frame_jacobian(self, q: np.ndarray, frame: str) -> np.ndarray:
        """6×n Jacobian of a frame: rows 0-2 its origin's velocity, 3-5 its angular velocity
        (``root_link`` axes); columns in the order of :attr:`joints`."""
        self._kinematics(q)
        J = pin.getFrameJacobian(self.model, self.data, self._fid(frame), _LWA)
        return J[:, self._col]

    def jacobian(self, q: np.ndarray, point: str) -> np.ndarray:
        """3×n Jacobian of a point's position."""
        return self.frame_jacobian(q, point)[:3]

    def gaze_direction(self, q: np.ndarray) -> np.ndarray:
        """The head's forward axis d (a unit vector: the head frame's -x; straight ahead is -x
        of ``root_link``)."""
        return -self.pose(q, "head").rotation[:, 0]

    def gaze_direction_jacobian(self, q: np.ndarray) -> np.ndarray:
        """3×n Jacobian of :meth:`gaze_direction`: the axis turns as ḋ = ω × d."""
        d = self.gaze_direction(q)
        omega = self.frame_jacobian(q, "head")[3:]
        return np.cross(omega.T, d).T

    def gaze(self, q: np.ndarray) -> np.ndarray:
        """The gaze task's value: the lateral and vertical components (y, z of ``root_link``)
        of the head's forward axis (both 0 straight ahead)."""
        return self.gaze_direction(q)[GAZE_ROWS]

    def gaze_jacobian(self, q: np.ndarray) -> np.ndarray:
        """2×n Jacobian of :meth:`gaze`."""
        return self.gaze_direction_jacobian(q)[GAZE_ROWS]

    # -- the tasks: each hand's position, the gaze's direction (3-vectors both) ---------------
    def task_value(self, q: np.ndarray, task: str) -> np.ndarray:
        """What a task's model learns (3): a hand's position, or the gaze's direction."""
        return self.gaze_direction(q) if task == GAZE else self.position(q, task)

    def task_jacobian(self, q: np.ndarray, task: str) -> np.ndarray:
        """3×n Jacobian of :meth:`task_value`."""
        return self.gaze_direction_jacobian(q) if task == GAZE else self.jacobian(q, task)

    # -- dynamics and the body PyBullet would simulate ---------------------------------------
    def inverse_dynamics(self, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> np.ndarray:
        """τ = M(q) q̈ + C(q, q̇) q̇ + g(q) (Pinocchio's RNEA, gravity along -z), in the order of
        :attr:`joints`."""
        tau = pin.rnea(self.model, self.data, self._pin_q(q), self._pin_q(qd), self._pin_q(qdd))
        self._q_kin = None  # the RNEA rewrote the joint placements
        return np.asarray(tau)[self._col].copy()

    def gravity_torques(self, q: np.ndarray) -> np.ndarray:
        """g(q): the torques holding the body still against gravity (order of :attr:`joints`)."""
        tau = pin.computeGeneralizedGravity(self.model, self.data, self._pin_q(q))
        self._q_kin = None  # it rewrote the joint placements
        return np.asarray(tau)[self._col].copy()

    def joint_axis(self, i: int) -> np.ndarray:
        """Axis (3,) of Pinocchio's joint ``i`` (1-based, tree order) in its joint frame."""
        return revolute_axis(self.model.joints[i])

    def to_urdf(self, tips: dict[str, float] | None = None) -> str:
        """The body as a simulator would load it: one link per joint (``link_<joint>``) holding
        the merged inertia of the locked links it carries (the reduced model's: mass, centre of
        mass and rotational inertia in the joint frame), each joint at the reduced model's
        placement on its parent (a tree: the torso carries both arms and the neck), its axis and
        limits, a massless fixed base at ``root_link``; no meshes. Joints in Pinocchio's tree
        order (a loader's joint i is :attr:`model`'s joint i + 1). ``tips``: a collision sphere
        (radius, m) centred on each of these points (a fingertip that touches a board); the
        body has no other collision geometry."""
        m = self.model
        spheres: dict[int, list[tuple[np.ndarray, float]]] = {}
        for point, radius in (tips or {}).items():
            fr = m.frames[self._fid(point)]
            spheres.setdefault(fr.parentJoint, []).append((fr.placement.translation, radius))
        r = lambda x: repr(float(x))  # noqa: E731
        f = lambda v: " ".join(r(x) for x in v)  # noqa: E731
        names = list(m.names)
        out = ['<?xml version="1.0"?>', f'<robot name="icub_upper_body_{self.dof}">',
               '  <link name="base"><inertial><mass value="0"/>'
               '<inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>']
        for i in range(1, m.njoints):
            inertia, I = m.inertias[i], m.inertias[i].inertia
            out += [f'  <link name="link_{names[i]}">', '    <inertial>',
                    f'      <origin xyz="{f(inertia.lever)}" rpy="0 0 0"/>',
                    f'      <mass value="{r(inertia.mass)}"/>',
                    f'      <inertia ixx="{r(I[0, 0])}" ixy="{r(I[0, 1])}" ixz="{r(I[0, 2])}" '
                    f'iyy="{r(I[1, 1])}" iyz="{r(I[1, 2])}" izz="{r(I[2, 2])}"/>',
                    '    </inertial>']
            for centre, radius in spheres.get(i, []):
                out += ['    <collision>', f'      <origin xyz="{f(centre)}" rpy="0 0 0"/>',
                        f'      <geometry><sphere radius="{r(radius)}"/></geometry>',
                        '    </collision>']
            out.append('  </link>')
            M, parent = m.jointPlacements[i], m.parents[i]
            lo, hi = r(m.lowerPositionLimit[i - 1]), r(m.upperPositionLimit[i - 1])
            out += [f'  <joint name="{names[i]}" type="revolute">',
                    f'    <parent link="{"base" if parent == 0 else f"link_{names[parent]}"}"/>',
                    f'    <child link="link_{names[i]}"/>',
                    f'    <origin xyz="{f(M.translation)}" '
                    f'rpy="{f(pin.rpy.matrixToRpy(M.rotation))}"/>',
                    f'    <axis xyz="{f(self.joint_axis(i))}"/>',
                    f'    <limit lower="{lo}" upper="{hi}" effort="1000" velocity="1000"/>',
                    '  </joint>']
        out.append('</robot>')
        return "\n".join(out)

    def link_offset(self, point: str) -> tuple[str, np.ndarray]:
        """(the joint whose link carries a point or frame, the point's offset in that joint's
        frame): where it sits on the body of :meth:`to_urdf`."""
        fr = self.model.frames[self._fid(point)]
        return self.model.names[fr.parentJoint], fr.placement.translation.copy()

    def random_configurations(self, rng: np.random.Generator, n: int) -> np.ndarray:
        """``n`` configurations drawn uniformly in the joint limits, shape (n, dof)."""
        return rng.uniform(self.lower, self.upper, size=(n, self.n))
