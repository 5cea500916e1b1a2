"""Robot descriptions and their analytic (Pinocchio) models."""

from redlearn.robots.analytic import AnalyticArm
from redlearn.robots.planar_arm import PlanarArm, thesis_arm


def analytic_arm(robot: dict) -> AnalyticArm:
    """The Pinocchio model of the arm a config's ``robot`` section describes."""
    return AnalyticArm(PlanarArm(tuple(robot["lengths"]), tuple(robot["masses"]),
                                 float(robot["gravity"])))


__all__ = ["AnalyticArm", "PlanarArm", "analytic_arm", "thesis_arm"]
