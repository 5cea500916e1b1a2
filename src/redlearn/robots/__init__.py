"""Robot descriptions and their analytic (Pinocchio) models."""

from redlearn.robots.analytic import AnalyticArm
from redlearn.robots.planar_arm import PlanarArm, thesis_arm

__all__ = ["AnalyticArm", "PlanarArm", "thesis_arm"]
