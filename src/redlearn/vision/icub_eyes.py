"""iCub's two eye cameras (issue 29 §1): where they sit in the head.

The URDF of example-robot-data has no eye links. The eyes are placed from iKin's kinematics of
the iCub v1 eye (``iCubEye``, DH parameters of icub-main's ``iKinFwd.cpp``, type ``right_v1`` /
``left_v1``): after the neck's yaw joint, a = −0.054 m and d = 0.0825 m (0.054 m forward of the
yaw axis, 0.0825 m up along it), then d = ±0.034 m sideways to each eye (a 0.068 m baseline);
with the eyes' own tilt and version joints at 0 both look straight ahead, along the head's
forward axis (−x of ``root_link`` at the zero posture). Here they are rigid offsets in the
``head`` frame of :class:`~redlearn.robots.icub_body.ICubBody` (the neck yaw's link), taken at
the zero posture; the cameras' image "up" is the head's up.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from redlearn.robots.icub_body import ICubBody

EYE_FORWARD = 0.054
"""m, the eyes ahead of the neck's yaw axis (iKin iCubEye v1: a = −0.054)."""
EYE_UP = 0.0825
"""m, the eyes above the neck's yaw joint, along its axis (iKin iCubEye v1: d = 0.0825)."""
EYE_HALF_BASELINE = 0.034
"""m, each eye's lateral offset (iKin iCubEye v1: d = ±0.034; 0.068 m between the eyes)."""


@dataclass(frozen=True)
class EyePose:
    """A camera's centre, viewing direction and image up, in ``root_link``."""

    eye: np.ndarray
    forward: np.ndarray
    up: np.ndarray


class ICubEyes:
    """The left and right eye cameras, fixed in the head frame (module docstring)."""

    def __init__(self) -> None:
        body = ICubBody(20)
        head = body.pose(np.zeros(body.n), "head")
        forward, up = np.array([-1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0])
        left = np.array([0.0, -1.0, 0.0])  # root_link's y points to the robot's right
        centre = head.position + EYE_UP * up + EYE_FORWARD * forward
        R0 = head.rotation
        self._offsets = {side: R0.T @ (centre + sign * EYE_HALF_BASELINE * left - head.position)
                         for side, sign in (("left", 1.0), ("right", -1.0))}
        self._forward, self._up = R0.T @ forward, R0.T @ up

    def poses(self, head_position: np.ndarray, head_rotation: np.ndarray
              ) -> dict[str, EyePose]:
        """Both eyes' poses for a head frame at ``head_position``, ``head_rotation``."""
        R = np.asarray(head_rotation, dtype=float)
        p = np.asarray(head_position, dtype=float)
        return {side: EyePose(p + R @ off, R @ self._forward, R @ self._up)
                for side, off in self._offsets.items()}


def eyes_at(neck: dict[str, float]) -> dict[str, EyePose]:
    """Both eyes' poses with the head turned by the neck joints ``neck`` (name → rad, e.g.
    ``{"neck_pitch": -0.6, "neck_yaw": 0.4}``; unlisted joints of the upper body at 0)."""
    body = ICubBody(20)
    q = np.zeros(body.n)
    for name, angle in neck.items():
        if name not in body.joints:
            raise ValueError(f"no joint {name!r} on the upper body (neck joints: "
                             f"{[j for j in body.joints if j.startswith('neck')]})")
        q[body.joints.index(name)] = float(angle)
    head = body.pose(q, "head")
    return ICubEyes().poses(head.position, head.rotation)
