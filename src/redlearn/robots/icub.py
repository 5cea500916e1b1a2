"""The left arm of iCub (chapter 5, §5.1): 4 joints (shoulder pitch, roll, yaw, elbow) of the
iCub v1 of example-robot-data (``icub_description``, the 2010 robot's arm lengths: upper arm
0.153, forearm 0.138, hand 0.0625 m), every other joint locked at a documented posture.

One description, :class:`ICubArmSpec`, gives both

* the reduced Pinocchio model (:class:`ICubArm`): the analytic truth, KDL's part in §5.2
  (positions of the controlled points, their 3×4 Jacobians, RNEA, gravity torques), with only
  the frames it needs updated (``updateFramePlacement`` per frame, not all of them), and
* the URDF PyBullet loads (:func:`reduced_urdf`): the locked joints become fixed joints with
  the posture baked into their origins, the 4 arm joints get the thesis's ranges, meshes are
  dropped (no self-collision, as in a bootstrap on random data; a fixed base), and one
  collision sphere is put at the fingertip for the contact with the board.

Frames: all positions are in ``root_link`` (iCub's waist frame: x backward, y to the robot's
right, z up; the left arm is on the -y side), the thesis's "absolute coordinates" (§5.3).
The thesis's joint ranges are the LWPR input normalisation norm_in = (105.5, 160.8, 117, 111.5)
degrees (§5.2); neither URDF has them all (this one: 100, 160.8, 137, 100.5), so the limits are
set explicitly (:data:`THESIS_LIMITS_DEG`, config ``ch5.robot.limits_deg``).
"""

from __future__ import annotations

import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pinocchio as pin

from redlearn.robots.analytic import AnalyticArm

#: the 4 controlled joints, in order (Fig 5.1)
ARM_JOINTS: tuple[str, ...] = ("l_shoulder_pitch", "l_shoulder_roll", "l_shoulder_yaw", "l_elbow")
#: joint limits (degrees) with the thesis's spans (§5.2 norm_in): each URDF lower bound kept,
#: the upper bound at lower + span (shoulder yaw: its URDF span 137 shrunk to 117)
THESIS_LIMITS_DEG: tuple[tuple[float, float], ...] = (
    (-95.0, 10.5), (0.0, 160.8), (-37.0, 80.0), (5.5, 117.0))
#: the controlled points: (link, offset in that link's frame, m). The fingertip is the
#: end of the hand, the hand's DH frame of the URDF (0.0625 m beyond the wrist, as the KDL
#: chain of §5.2 ends); the elbow is the elbow joint's origin.
DEFAULT_POINTS: dict[str, tuple[str, tuple[float, float, float]]] = {
    "fingertip": ("l_hand", (0.0625, 0.0, -0.016)),
    "elbow": ("l_elbow_1", (0.0, 0.0, 0.0)),
}
URDF_RELATIVE = Path("cmeel.prefix/share/example-robot-data/robots/icub_description/robots/"
                     "icub.urdf")
_LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED


def icub_urdf_path() -> Path:
    """The iCub v1 URDF of example-robot-data, found on ``sys.path``."""
    for entry in sys.path:
        path = Path(entry) / URDF_RELATIVE
        if path.is_file():
            return path
    raise FileNotFoundError(
        f"the iCub URDF ({URDF_RELATIVE}) is not on sys.path: install example-robot-data "
        "(pip install 'example-robot-data>=6.0,<6.1')")


@dataclass(frozen=True)
class ICubArmSpec:
    """What chapter 5's arm is: limits of the 4 joints (degrees), the posture of every locked
    joint (radians; unlisted ones at 0), the controlled points, the fingertip sphere's radius
    (m) and gravity (m/s², along -z of ``root_link``)."""

    limits_deg: tuple[tuple[float, float], ...] = THESIS_LIMITS_DEG
    locked: dict[str, float] = field(default_factory=dict)
    points: dict[str, tuple[str, tuple[float, float, float]]] = field(
        default_factory=lambda: dict(DEFAULT_POINTS))
    tip_radius: float = 0.005
    gravity: float = 9.81

    def __post_init__(self) -> None:
        lim = np.asarray(self.limits_deg, dtype=float)
        if lim.shape != (len(ARM_JOINTS), 2) or not np.all(np.isfinite(lim)):
            raise ValueError(f"limits_deg must be {len(ARM_JOINTS)} finite (lower, upper) pairs, "
                             f"got {self.limits_deg!r}")
        if not np.all(lim[:, 1] > lim[:, 0]):
            raise ValueError(f"limits_deg: each upper bound must exceed its lower, got "
                             f"{self.limits_deg!r}")
        bad = sorted(set(self.locked) & set(ARM_JOINTS))
        if bad:
            raise ValueError(f"locked: {bad} are the controlled arm joints")
        if "fingertip" not in self.points:
            raise ValueError("points must include 'fingertip'")
        if not self.tip_radius > 0:
            raise ValueError(f"tip_radius must be positive, got {self.tip_radius}")

    @property
    def lower(self) -> np.ndarray:
        return np.deg2rad(np.asarray(self.limits_deg, dtype=float)[:, 0])

    @property
    def upper(self) -> np.ndarray:
        return np.deg2rad(np.asarray(self.limits_deg, dtype=float)[:, 1])

    @property
    def ranges_deg(self) -> np.ndarray:
        """Span of each joint (degrees): the thesis's norm_in."""
        lim = np.asarray(self.limits_deg, dtype=float)
        return lim[:, 1] - lim[:, 0]

    @classmethod
    def from_config(cls, robot: dict) -> ICubArmSpec:
        """From a config's ``ch5.robot`` section."""
        points = {name: (str(p["link"]), tuple(float(v) for v in p["offset"]))
                  for name, p in robot["points"].items()}
        return cls(limits_deg=tuple(tuple(float(v) for v in r) for r in robot["limits_deg"]),
                   locked={str(e["joint"]): float(e["angle"]) for e in robot.get("locked", [])},
                   points=points, tip_radius=float(robot["tip_radius"]),
                   gravity=float(robot["gravity"]))


# ------------------------------------------------------------------------- URDF rewriting
def _origin(el: ET.Element | None) -> pin.SE3:
    if el is None:
        return pin.SE3.Identity()
    xyz = np.array([float(v) for v in el.get("xyz", "0 0 0").split()])
    rpy = np.array([float(v) for v in el.get("rpy", "0 0 0").split()])
    return pin.SE3(pin.rpy.rpyToMatrix(rpy), xyz)


def _set_origin(joint: ET.Element, placement: pin.SE3) -> None:
    el = joint.find("origin")
    if el is None:
        el = ET.SubElement(joint, "origin")
    el.set("xyz", " ".join(repr(float(v)) for v in placement.translation))
    el.set("rpy", " ".join(repr(float(v)) for v in pin.rpy.matrixToRpy(placement.rotation)))


def revolute_axis(joint) -> np.ndarray:
    """Axis (3,) of a Pinocchio revolute joint model in its joint frame (RX, RY, RZ or an
    unaligned revolute)."""
    name = joint.shortname()
    if name in ("JointModelRX", "JointModelRY", "JointModelRZ"):
        return np.eye(3)["XYZ".index(name[-1])]
    return np.asarray(joint.extract().axis, dtype=float)


def reduced_urdf(spec: ICubArmSpec, source: Path | None = None) -> str:
    """The URDF PyBullet loads: the joints other than :data:`ARM_JOINTS` fixed at
    ``spec.locked`` (a revolute joint at angle θ about axis a becomes a fixed joint of origin
    ``origin · R(a, θ)``), the arm joints' limits from ``spec``, no meshes (visual and
    collision elements dropped, so no file paths), and a collision sphere of radius
    ``spec.tip_radius`` at the fingertip."""
    root = ET.parse(source or icub_urdf_path()).getroot()
    names = {j.get("name") for j in root.findall("joint")}
    missing = sorted(set(ARM_JOINTS) - names)
    if missing:
        raise ValueError(f"the URDF has no joint {missing}")
    unknown = sorted(set(spec.locked) - names)
    if unknown:
        raise ValueError(f"locked: unknown joints {unknown}")
    _prune_to_arm(root)
    for link in root.findall("link"):
        for tag in ("visual", "collision"):
            for el in link.findall(tag):
                link.remove(el)
    for joint in root.findall("joint"):
        name = joint.get("name")
        if name in ARM_JOINTS:
            i = ARM_JOINTS.index(name)
            lim = joint.find("limit")
            lim.set("lower", repr(float(spec.lower[i])))
            lim.set("upper", repr(float(spec.upper[i])))
            continue
        if joint.get("type") == "fixed":
            continue
        theta = float(spec.locked.get(name, 0.0))
        if joint.get("type") not in ("revolute", "continuous"):
            raise ValueError(f"joint {name!r} of type {joint.get('type')!r} cannot be locked")
        if theta != 0.0:
            axis = np.array([float(v) for v in joint.find("axis").get("xyz").split()])
            axis /= np.linalg.norm(axis)
            rot = pin.SE3(pin.exp3(axis * theta), np.zeros(3))
            _set_origin(joint, _origin(joint.find("origin")) * rot)
        joint.set("type", "fixed")
        for tag in ("limit", "axis", "dynamics", "safety_controller"):
            for el in joint.findall(tag):
                joint.remove(el)
    link_name, offset = spec.points["fingertip"]
    link = next((lk for lk in root.findall("link") if lk.get("name") == link_name), None)
    if link is None:
        raise ValueError(f"points.fingertip: no link {link_name!r}")
    col = ET.SubElement(link, "collision")
    ET.SubElement(col, "origin", xyz=" ".join(repr(float(v)) for v in offset), rpy="0 0 0")
    geom = ET.SubElement(col, "geometry")
    ET.SubElement(geom, "sphere", radius=repr(float(spec.tip_radius)))
    for gz in root.findall("gazebo"):
        root.remove(gz)
    return ET.tostring(root, encoding="unicode")


def _prune_to_arm(root: ET.Element) -> None:
    """Keep only the links from the base to the left shoulder and the left arm's subtree:
    the rest (legs, head, right arm) is fixed to the fixed base and cannot change the arm's
    motion, and PyBullet simulates fewer links (its merge of fixed links,
    ``URDF_MERGE_FIXED_LINKS``, is not used: it misplaces the merged centres of mass, the gravity
    torques then differ from Pinocchio's by up to 50 %)."""
    joints = root.findall("joint")
    parent = {j.find("child").get("link"): j.find("parent").get("link") for j in joints}
    children: dict[str, list[str]] = {}
    for child, par in parent.items():
        children.setdefault(par, []).append(child)
    first = next(j.find("child").get("link") for j in joints if j.get("name") == ARM_JOINTS[0])
    keep = set()
    link = first
    while link in parent:
        link = parent[link]
        keep.add(link)
    todo = [first]
    while todo:
        link = todo.pop()
        keep.add(link)
        todo.extend(children.get(link, []))
    for el in root.findall("link"):
        if el.get("name") not in keep:
            root.remove(el)
    for j in joints:
        if j.find("child").get("link") not in keep:
            root.remove(j)


# ------------------------------------------------------------------------- Pinocchio model
class ICubArm:
    """The reduced Pinocchio model of the left arm (4 joints), the analytic truth of chapter 5.

    Positions and Jacobians (3×4, world-aligned linear part) of the controlled points, in
    ``root_link``; inverse dynamics and gravity torques under gravity along -z.
    """

    def __init__(self, spec: ICubArmSpec | None = None) -> None:
        self.spec = spec or ICubArmSpec()
        full = pin.buildModelFromUrdf(str(icub_urdf_path()))
        q_lock = pin.neutral(full)
        for name, theta in self.spec.locked.items():
            if not full.existJointName(name):
                raise ValueError(f"locked: unknown joint {name!r}")
            j = full.joints[full.getJointId(name)]
            q_lock[j.idx_q] = theta
        lock = [full.getJointId(n) for n in full.names[1:] if n not in ARM_JOINTS]
        self.model = pin.buildReducedModel(full, lock, q_lock)
        if tuple(self.model.names[1:]) != ARM_JOINTS:
            raise RuntimeError(f"unexpected reduced joints {tuple(self.model.names[1:])}")
        self.model.lowerPositionLimit = self.spec.lower
        self.model.upperPositionLimit = self.spec.upper
        self.model.gravity.linear = np.array([0.0, 0.0, -self.spec.gravity])
        self.frame_ids: dict[str, int] = {}
        for name, (link, offset) in self.spec.points.items():
            parent = self.model.getFrameId(link)
            if parent >= self.model.nframes:
                raise ValueError(f"points.{name}: no link {link!r}")
            f = self.model.frames[parent]
            placement = f.placement * pin.SE3(np.eye(3), np.asarray(offset, dtype=float))
            self.frame_ids[name] = self.model.addFrame(
                pin.Frame(name, f.parentJoint, parent, placement, pin.FrameType.OP_FRAME))
        self.data = self.model.createData()
        self.n = self.model.nv
        self.points = tuple(self.spec.points)
        self._q_kin: bytes | None = None

    # the planar arm's: they read only model, data, n and the kinematics cache, as here
    _check_q = AnalyticArm._check_q
    inverse_dynamics = AnalyticArm.inverse_dynamics

    def _fid(self, point: str) -> int:
        try:
            return self.frame_ids[point]
        except KeyError as exc:
            raise KeyError(f"unknown point {point!r}; known: {self.points}") from exc

    _frame_id = _fid  # the name AnalyticTaskModel checks points with

    def _kinematics(self, q: np.ndarray) -> None:
        key = q.tobytes()
        if key != self._q_kin:
            pin.computeJointJacobians(self.model, self.data, q)  # also the joint placements
            self._q_kin = key

    def position(self, q: np.ndarray, point: str = "fingertip") -> np.ndarray:
        """(x, y, z) of ``point`` in root_link (forward kinematics, Eq. 1.7)."""
        q = self._check_q(q)
        self._kinematics(q)
        return pin.updateFramePlacement(self.model, self.data, self._fid(point)).translation.copy()

    def position_jacobian(self, q: np.ndarray, point: str = "fingertip"
                          ) -> tuple[np.ndarray, np.ndarray]:
        """Position (3,) and linear Jacobian (3, 4) of ``point`` (Eq. 1.12), one kinematics pass."""
        q = self._check_q(q)
        self._kinematics(q)
        fid = self._fid(point)
        x = pin.updateFramePlacement(self.model, self.data, fid).translation.copy()
        J = pin.getFrameJacobian(self.model, self.data, fid, _LWA)[:3, :].copy()
        return x, J

    def jacobian(self, q: np.ndarray, point: str = "fingertip") -> np.ndarray:
        return self.position_jacobian(q, point)[1]

    def positions_batch(self, Q: np.ndarray, point: str = "fingertip") -> np.ndarray:
        """(t, 3) positions of ``point`` for the rows of ``Q`` (t, 4)."""
        Q = np.ascontiguousarray(Q, dtype=float)
        if Q.ndim != 2 or Q.shape[1] != self.n:
            raise ValueError(f"Q must have shape (t, {self.n}), got {Q.shape}")
        fid = self._fid(point)
        out = np.empty((Q.shape[0], 3))
        model, data = self.model, self.data
        for i in range(Q.shape[0]):
            pin.forwardKinematics(model, data, Q[i])
            out[i] = pin.updateFramePlacement(model, data, fid).translation
        self._q_kin = None
        return out

    def positions_velocities(self, Q: np.ndarray, Qd: np.ndarray, point: str = "fingertip"
                             ) -> tuple[np.ndarray, np.ndarray]:
        """(t, 3) positions and (t, 3) velocities ν = J(q) q̇ of ``point`` for the rows of
        ``Q``, ``Qd`` (t, 4): :meth:`position_jacobian`'s calls on each row, so its numbers."""
        Q = np.ascontiguousarray(Q, dtype=float)
        Qd = np.asarray(Qd, dtype=float)
        if Q.ndim != 2 or Q.shape[1] != self.n or Qd.shape != Q.shape:
            raise ValueError(f"Q and Qd must have shape (t, {self.n}), got {Q.shape}, {Qd.shape}")
        fid = self._fid(point)
        model, data = self.model, self.data
        X = np.empty((Q.shape[0], 3))
        V = np.empty((Q.shape[0], 3))
        for i in range(Q.shape[0]):
            pin.computeJointJacobians(model, data, Q[i])
            X[i] = pin.updateFramePlacement(model, data, fid).translation
            V[i] = pin.getFrameJacobian(model, data, fid, _LWA)[:3, :] @ Qd[i]
        self._q_kin = None
        return X, V

    def chain_points(self, q: np.ndarray) -> np.ndarray:
        """Shoulder, elbow, wrist and fingertip positions (4, 3), for drawing the arm."""
        q = self._check_q(q)
        pin.forwardKinematics(self.model, self.data, q)
        self._q_kin = None
        pts = [self.data.oMi[1].translation.copy(), self.data.oMi[4].translation.copy()]
        wrist = self.model.getFrameId("l_hand")
        pts.append(pin.updateFramePlacement(self.model, self.data, wrist).translation.copy())
        pts.append(pin.updateFramePlacement(self.model, self.data,
                                            self._fid("fingertip")).translation.copy())
        return np.array(pts)

    def gravity_torques(self, q: np.ndarray) -> np.ndarray:
        """g(q): the torques holding the arm still against gravity."""
        tau = pin.computeGeneralizedGravity(self.model, self.data, self._check_q(q)).copy()
        self._q_kin = None
        return tau

    def joint_axis(self, i: int) -> np.ndarray:
        """Axis (3,) of arm joint ``i`` (0-based) in its joint frame."""
        return revolute_axis(self.model.joints[i + 1])

    def to_urdf(self) -> str:
        """The arm as PyBullet simulates it: 4 links, one per joint, each holding the merged
        inertia of the locked links it carries (Pinocchio's reduced model: mass, centre of mass
        and rotational inertia in the joint frame), joints at the reduced model's placements,
        axes and limits, a massless fixed base at root_link (the rest of the robot is fixed to
        it and cannot move the arm), and the fingertip's collision sphere. ~4x fewer links
        than the pruned URDF of :func:`reduced_urdf`, same dynamics (a test checks both
        against Pinocchio)."""
        m = self.model
        r = lambda x: repr(float(x))  # noqa: E731
        f = lambda v: " ".join(r(x) for x in v)  # noqa: E731
        out = ['<?xml version="1.0"?>', '<robot name="icub_left_arm">',
               '  <link name="base"><inertial><mass value="0"/>'
               '<inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>']
        for i in range(1, self.n + 1):
            inertia = m.inertias[i]
            I = inertia.inertia
            out += [f'  <link name="link{i}">', '    <inertial>',
                    f'      <origin xyz="{f(inertia.lever)}" rpy="0 0 0"/>',
                    f'      <mass value="{r(inertia.mass)}"/>',
                    f'      <inertia ixx="{r(I[0, 0])}" ixy="{r(I[0, 1])}" ixz="{r(I[0, 2])}" '
                    f'iyy="{r(I[1, 1])}" iyz="{r(I[1, 2])}" izz="{r(I[2, 2])}"/>',
                    '    </inertial>']
            if i == self.n:
                tip = m.frames[self.frame_ids["fingertip"]]
                if tip.parentJoint != self.n:
                    raise ValueError("the fingertip must be on the last arm link")
                out += ['    <collision>',
                        f'      <origin xyz="{f(tip.placement.translation)}" rpy="0 0 0"/>',
                        f'      <geometry><sphere radius="{r(self.spec.tip_radius)}"/></geometry>',
                        '    </collision>']
            out.append('  </link>')
            M = m.jointPlacements[i]
            rpy = f(pin.rpy.matrixToRpy(M.rotation))
            lo, hi = r(self.spec.lower[i - 1]), r(self.spec.upper[i - 1])
            out += [f'  <joint name="{ARM_JOINTS[i - 1]}" type="revolute">',
                    f'    <parent link="{"base" if i == 1 else f"link{i - 1}"}"/>',
                    f'    <child link="link{i}"/>',
                    f'    <origin xyz="{f(M.translation)}" rpy="{rpy}"/>',
                    f'    <axis xyz="{f(self.joint_axis(i - 1))}"/>',
                    f'    <limit lower="{lo}" upper="{hi}" effort="1000" velocity="1000"/>',
                    '  </joint>']
        out.append('</robot>')
        return "\n".join(out)

    def link_offset(self, point: str) -> tuple[int, np.ndarray]:
        """(arm link 0-3, offset in that link's joint frame) of a controlled point: where it sits
        on the body :meth:`to_urdf` describes."""
        fr = self.model.frames[self._fid(point)]
        return fr.parentJoint - 1, fr.placement.translation.copy()

    def random_configurations(self, rng: np.random.Generator, n: int) -> np.ndarray:
        """n uniform configurations within the limits (rad), (n, 4)."""
        return self.spec.lower + (self.spec.upper - self.spec.lower) * rng.random((n, self.n))
