"""Robot descriptions and their analytic (Pinocchio) models; the classes are imported lazily
(:mod:`redlearn.lazy`: a job that needs the arm's description does not load Pinocchio)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from redlearn.lazy import lazy_attributes

if TYPE_CHECKING:
    from redlearn.robots.analytic import AnalyticArm
    from redlearn.robots.planar_arm import PlanarArm

_LAZY = {"AnalyticArm": "redlearn.robots.analytic", "PlanarArm": "redlearn.robots.planar_arm",
         "thesis_arm": "redlearn.robots.planar_arm"}
__getattr__, _dir = lazy_attributes(__name__, _LAZY)


def planar_arm(robot: dict) -> PlanarArm:
    """The arm a config's ``robot`` section describes."""
    from redlearn.robots.planar_arm import PlanarArm

    return PlanarArm(tuple(robot["lengths"]), tuple(robot["masses"]), float(robot["gravity"]))


def analytic_arm(robot: dict) -> AnalyticArm:
    """The Pinocchio model of the arm a config's ``robot`` section describes."""
    from redlearn.robots.analytic import AnalyticArm

    return AnalyticArm(planar_arm(robot))


__all__ = ["AnalyticArm", "PlanarArm", "analytic_arm", "planar_arm", "thesis_arm"]


def __dir__() -> list[str]:
    return sorted(set(__all__))
