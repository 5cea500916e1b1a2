"""The thesis's planar arm (ARBORIS ``simplearm``, §4.1, Fig 4.1).

One description generates both the URDF loaded by PyBullet and the Pinocchio model, so the
simulated robot and its analytic ground truth are the same object.

Conventions (ARBORIS ``simplearm``): every joint is revolute about z; every link extends along
its local +y axis, so q = 0 is the arm pointing straight up; each link is a homogeneous box
l/10 × l × l/10 whose centre of mass is at (0, l/2, 0); gravity is -9.81 m/s² along y (the arm
moves in the vertical x-y plane). Frames ``elbow``, ``wrist`` and ``ee`` sit at the ends of
links 1, 2 and 3 (for a 2-link arm: ``elbow`` and ``ee``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

#: Lengths (m) and masses (kg) of the thesis's 3-DOF arm (§4.1).
THESIS_LENGTHS: tuple[float, ...] = (0.50, 0.40, 0.20)
THESIS_MASSES: tuple[float, ...] = (1.0, 0.8, 0.2)
#: Revolute limit used in the URDF: wide enough never to be reached (not a continuous joint,
#: which PyBullet and Pinocchio parametrise differently).
JOINT_LIMIT = 1.0e4
FRAME_NAMES_3 = ("elbow", "wrist", "ee")
FRAME_NAMES_2 = ("elbow", "ee")


def box_inertia(mass: float, length: float) -> np.ndarray:
    """Principal inertia (Ixx, Iyy, Izz) of a homogeneous box l/10 × l × l/10 about its centre."""
    sx, sy, sz = length / 10.0, length, length / 10.0
    return mass / 12.0 * np.array([sy**2 + sz**2, sx**2 + sz**2, sx**2 + sy**2])


@dataclass(frozen=True)
class PlanarArm:
    """Description of an n-link planar arm in the ARBORIS ``simplearm`` convention.

    Attributes:
        lengths: link lengths (m).
        masses: link masses (kg).
        gravity: magnitude of gravity (m/s²), acting along -y.
        name: robot name written in the URDF.
    """

    lengths: tuple[float, ...] = THESIS_LENGTHS
    masses: tuple[float, ...] = THESIS_MASSES
    gravity: float = 9.81
    name: str = "simplearm"
    frame_names: tuple[str, ...] = field(default=())

    def __post_init__(self) -> None:
        lengths = tuple(float(v) for v in self.lengths)
        masses = tuple(float(v) for v in self.masses)
        if len(lengths) != len(masses) or len(lengths) < 1:
            raise ValueError(
                f"lengths and masses must have the same non-zero length, got {lengths}, {masses}"
            )
        if any(v <= 0 for v in lengths) or any(v <= 0 for v in masses):
            raise ValueError("link lengths and masses must be positive")
        if not np.isfinite(self.gravity):
            raise ValueError("gravity must be finite")
        object.__setattr__(self, "lengths", lengths)
        object.__setattr__(self, "masses", masses)
        if not self.frame_names:
            names = {3: FRAME_NAMES_3, 2: FRAME_NAMES_2}.get(len(lengths), ())
            if not names:
                names = tuple(f"end{i + 1}" for i in range(len(lengths) - 1)) + ("ee",)
            object.__setattr__(self, "frame_names", names)
        if len(self.frame_names) != len(lengths):
            raise ValueError("one frame name per link is required")

    @property
    def n_dof(self) -> int:
        return len(self.lengths)

    @property
    def reach(self) -> float:
        return float(sum(self.lengths))

    def frame_link(self, frame: str) -> int:
        """Index (0-based) of the link whose end carries ``frame``."""
        try:
            return self.frame_names.index(frame)
        except ValueError as exc:
            raise KeyError(f"unknown frame {frame!r}; known: {self.frame_names}") from exc

    def to_urdf(self) -> str:
        """URDF of the arm: a fixed base, n revolute joints about z, and one massless fixed
        child link per frame at the end of each link."""
        parts = [f'<?xml version="1.0"?>\n<robot name="{self.name}">']
        parts.append(
            '  <link name="base">\n    <inertial>\n      <mass value="0"/>\n'
            '      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>\n'
            "    </inertial>\n  </link>"
        )
        parent = "base"
        offset = 0.0
        for i, (length, mass) in enumerate(zip(self.lengths, self.masses, strict=True)):
            link = f"link{i + 1}"
            ixx, iyy, izz = (float(v) for v in box_inertia(mass, length))
            parts.append(
                f'  <joint name="joint{i + 1}" type="revolute">\n'
                f'    <parent link="{parent}"/>\n    <child link="{link}"/>\n'
                f'    <origin xyz="0 {offset!r} 0" rpy="0 0 0"/>\n'
                f'    <axis xyz="0 0 1"/>\n'
                f'    <limit lower="{-JOINT_LIMIT}" upper="{JOINT_LIMIT}" effort="1e6" '
                f'velocity="1e6"/>\n'
                f'    <dynamics damping="0" friction="0"/>\n'
                f"  </joint>"
            )
            parts.append(
                f'  <link name="{link}">\n'
                f"    <inertial>\n"
                f'      <origin xyz="0 {length / 2.0!r} 0" rpy="0 0 0"/>\n'
                f'      <mass value="{mass!r}"/>\n'
                f'      <inertia ixx="{ixx!r}" ixy="0" ixz="0" iyy="{iyy!r}" iyz="0" '
                f'izz="{izz!r}"/>\n'
                f"    </inertial>\n"
                f"    <visual>\n"
                f'      <origin xyz="0 {length / 2.0!r} 0" rpy="0 0 0"/>\n'
                f'      <geometry><box size="{length / 10.0!r} {length!r} {length / 10.0!r}"/>'
                f"</geometry>\n"
                f"    </visual>\n"
                f"  </link>"
            )
            frame = self.frame_names[i]
            parts.append(
                f'  <joint name="{frame}_joint" type="fixed">\n'
                f'    <parent link="{link}"/>\n    <child link="{frame}"/>\n'
                f'    <origin xyz="0 {length!r} 0" rpy="0 0 0"/>\n'
                f"  </joint>"
            )
            parts.append(
                f'  <link name="{frame}">\n'
                f"    <inertial>\n"
                f'      <mass value="0"/>\n'
                f'      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>\n'
                f"    </inertial>\n"
                f"  </link>"
            )
            parent = link
            offset = length
        parts.append("</robot>\n")
        return "\n".join(parts)

    def two_link(self) -> PlanarArm:
        """The 2-DOF variant used in chapter 6: the first two links of this arm."""
        return PlanarArm(self.lengths[:2], self.masses[:2], self.gravity, name=self.name + "2")


def thesis_arm(n_dof: int = 3, gravity: float = 9.81) -> PlanarArm:
    """The thesis's 3-DOF arm (§4.1) or its 2-DOF variant (chapter 6)."""
    if n_dof == 3:
        return PlanarArm(THESIS_LENGTHS, THESIS_MASSES, gravity)
    if n_dof == 2:
        return PlanarArm(THESIS_LENGTHS[:2], THESIS_MASSES[:2], gravity, name="simplearm2")
    raise ValueError(f"the thesis's planar arm has 2 or 3 DOF, not {n_dof}")
