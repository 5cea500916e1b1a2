"""Robot descriptions and their analytic (Pinocchio) models; the Pinocchio model is imported
lazily (:mod:`redlearn.lazy`: a job that needs the arm's description does not load Pinocchio)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from redlearn.lazy import lazy_attributes

# imported first, so that the function planar_arm below replaces the submodule's name (a
# submodule imported later would replace the function: it is bound on the package when loaded)
from redlearn.robots.planar_arm import PlanarArm, thesis_arm

if TYPE_CHECKING:
    from redlearn.robots.analytic import AnalyticArm

_LAZY = {"AnalyticArm": "redlearn.robots.analytic"}
__getattr__ = lazy_attributes(__name__, _LAZY)[0]  # __dir__ below lists the helpers too


def planar_arm(robot: dict) -> PlanarArm:
    """The arm a config's ``robot`` section describes."""
    return PlanarArm(tuple(robot["lengths"]), tuple(robot["masses"]), float(robot["gravity"]))


def analytic_arm(robot: dict) -> AnalyticArm:
    """The Pinocchio model of the arm a config's ``robot`` section describes."""
    from redlearn.robots.analytic import AnalyticArm

    return AnalyticArm(planar_arm(robot))


__all__ = ["AnalyticArm", "PlanarArm", "analytic_arm", "planar_arm", "thesis_arm"]


def __dir__() -> list[str]:
    return sorted(set(__all__))
