"""Robot descriptions and their analytic (Pinocchio) models."""

from redlearn.robots.analytic import AnalyticArm
from redlearn.robots.planar_arm import PlanarArm, thesis_arm


def planar_arm(robot: dict) -> PlanarArm:
    """The arm a config's ``robot`` section describes."""
    return PlanarArm(tuple(robot["lengths"]), tuple(robot["masses"]), float(robot["gravity"]))


def analytic_arm(robot: dict) -> AnalyticArm:
    """The Pinocchio model of the arm a config's ``robot`` section describes."""
    return AnalyticArm(planar_arm(robot))


__all__ = ["AnalyticArm", "PlanarArm", "analytic_arm", "planar_arm", "thesis_arm"]
