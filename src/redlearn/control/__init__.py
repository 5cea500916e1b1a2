"""Task controllers, SVD pseudo-inverses and projectors, redundancy resolution, control loops.

The names below are imported lazily (:mod:`redlearn.lazy`): ``from redlearn.control import
ControlLoop`` loads the loop, ``import redlearn.control.ik`` loads the pseudo-inverse only."""

from redlearn.lazy import lazy_attributes

_LAZY = {
    **dict.fromkeys(("extended", "local_optimization", "nullspace_projector", "pinv",
                     "prioritized", "prioritized_stack"), "redlearn.control.linalg"),
    **dict.fromkeys(("ControlLoop", "ExternalForce", "Record", "Task"),
                    "redlearn.control.loop"),
    **dict.fromkeys(("AnalyticDynamics", "AnalyticTaskModel", "DynamicsModel", "StepSample",
                     "TaskModel"), "redlearn.control.models"),
    **dict.fromkeys(("FixedGoal", "GoalSequence", "MovingReference", "RandomGoals",
                     "TaskController", "circle_reference"), "redlearn.control.task_controllers"),
}
__all__ = sorted(_LAZY)
__getattr__, __dir__ = lazy_attributes(__name__, _LAZY)
