"""Simulation backends: PyBullet (torque-driven) and kinematic (velocity-driven), imported
lazily (:mod:`redlearn.lazy`)."""

from redlearn.lazy import lazy_attributes

_LAZY = {"KinematicBackend": "redlearn.sim.kinematic_backend",
         "PyBulletArm": "redlearn.sim.pybullet_backend"}
__all__ = sorted(_LAZY)
__getattr__, __dir__ = lazy_attributes(__name__, _LAZY)
