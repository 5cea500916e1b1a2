"""The planar arm's robot, simulation and linear-algebra settings (chapters 4 and 6)."""

from __future__ import annotations

from dataclasses import dataclass

from redlearn.robots import PlanarArm


@dataclass
class Setup:
    """Robot, simulation and linear-algebra settings shared by the experiments on the planar
    arm (§4.3's three cases, chapter 6's tasks)."""

    lengths: tuple[float, ...]
    masses: tuple[float, ...]
    gravity: float
    dt: float
    sv_tol: float
    damping: float

    @classmethod
    def from_params(cls, robot: dict, sim: dict, control: dict) -> Setup:
        return cls(
            tuple(robot["lengths"]), tuple(robot["masses"]), float(robot["gravity"]),
            float(sim["dt"]), float(control["sv_tol"]), float(control["damping"]),
        )

    def arm(self) -> PlanarArm:
        if len(self.lengths) != 3:
            raise ValueError("chapter 4 uses the 3-DOF arm: give three link lengths")
        return PlanarArm(self.lengths, self.masses, self.gravity)
