"""Simulation backends: PyBullet (torque-driven) and kinematic (velocity-driven)."""

from redlearn.sim.kinematic_backend import KinematicBackend
from redlearn.sim.pybullet_backend import PyBulletArm

__all__ = ["KinematicBackend", "PyBulletArm"]
