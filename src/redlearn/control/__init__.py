"""Task controllers, SVD pseudo-inverses and projectors, redundancy resolution, control loops."""

from redlearn.control.linalg import (
    extended,
    local_optimization,
    nullspace_projector,
    pinv,
    prioritized,
    prioritized_stack,
)
from redlearn.control.loop import ControlLoop, ExternalForce, Record, Task
from redlearn.control.models import (
    AnalyticDynamics,
    AnalyticTaskModel,
    DynamicsModel,
    StepSample,
    TaskModel,
)
from redlearn.control.task_controllers import (
    FixedGoal,
    GoalSequence,
    MovingReference,
    RandomGoals,
    TaskController,
    circle_reference,
)

__all__ = [
    "AnalyticDynamics", "AnalyticTaskModel", "ControlLoop", "DynamicsModel", "ExternalForce",
    "FixedGoal", "GoalSequence", "MovingReference", "RandomGoals", "Record", "StepSample", "Task",
    "TaskController", "TaskModel", "circle_reference", "extended", "local_optimization",
    "nullspace_projector", "pinv", "prioritized", "prioritized_stack",
]
