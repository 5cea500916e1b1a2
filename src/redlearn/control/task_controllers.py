"""Task controllers and goal sources (§1.2.1, Eq. 1.18-1.21 and 3.6).

A controller turns the error between a reference ξ† and the current ξ into the desired
operational command. In Algorithms 3-6 that command is the desired task velocity
ν* = K_p (ξ† − ξ) (Eq. 3.6); the PD, PID and feed-forward forms add K_d (ν† − ν),
K_i ∫(ξ† − ξ) dt and the reference's own derivative (Eq. 1.19-1.21). Gains are symmetric
positive-definite matrices (a scalar s means s·I).

Goal sources give ξ†(t): a fixed goal, a sequence of goals that switches when a precision is
reached (§4.3.1), or a moving reference such as chapter 5's circle.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np


def as_gain(gain: float | Sequence[float] | np.ndarray, dim: int, name: str) -> np.ndarray:
    """A symmetric positive-(semi)definite dim×dim gain from a scalar, a diagonal or a matrix."""
    g = np.asarray(gain, dtype=float)
    if g.ndim == 0:
        g = float(g) * np.eye(dim)
    elif g.ndim == 1:
        g = np.diag(g)
    if g.shape != (dim, dim):
        raise ValueError(
            f"gain {name} must be a scalar, {dim} values or {dim}x{dim}, got {g.shape}"
        )
    if not np.all(np.isfinite(g)):
        raise ValueError(f"gain {name} must be finite")
    if not np.allclose(g, g.T):
        raise ValueError(f"gain {name} must be symmetric")
    if np.linalg.eigvalsh(g).min() < 0:
        raise ValueError(f"gain {name} must be positive (semi-)definite")
    return g


def _norm(d: np.ndarray) -> float:
    """‖d‖₂ as ``np.linalg.norm`` computes it for a real vector (sqrt(d·d)), without its
    dispatch: the same number."""
    return math.sqrt(d.dot(d))


@dataclass(slots=True)
class Reference:
    """ξ†(t) with its derivatives ν†(t) and ν̇†(t) (zero for a fixed goal)."""

    position: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray


class FixedGoal:
    """A constant goal ξ†."""

    def __init__(self, goal: Sequence[float]) -> None:
        self.goal = np.asarray(goal, dtype=float)
        self._zero = np.zeros_like(self.goal)
        self._ref = Reference(self.goal, self._zero, self._zero)

    def reference(self, xi: np.ndarray, t: float) -> Reference:
        return self._ref


@dataclass
class GoalSwitch:
    """One instant at which a goal was declared reached."""

    t: float
    index: int
    error: float


class GoalSequence:
    """Goals reached one after the other; the next goal is taken when ‖ξ† − ξ‖ ≤ precision
    (§4.3.1: "Once the task is achieved, the end-effector is sent back...")."""

    def __init__(
        self, goals: Sequence[Sequence[float]], precision: float, cyclic: bool = True
    ) -> None:
        self.goals = [np.asarray(g, dtype=float) for g in goals]
        if not self.goals:
            raise ValueError("a goal sequence needs at least one goal")
        if not precision > 0:
            raise ValueError(f"precision must be positive, got {precision}")
        self.precision = float(precision)
        self.cyclic = cyclic
        self.index = 0
        self.switches: list[GoalSwitch] = []
        self._zero = np.zeros_like(self.goals[0])

    def reference(self, xi: np.ndarray, t: float) -> Reference:
        d = self.goals[self.index] - xi
        err = _norm(d)
        if err <= self.precision:
            self.switches.append(GoalSwitch(t, self.index, err))
            if self.index + 1 < len(self.goals):
                self.index += 1
            elif self.cyclic:
                self.index = 0
        return Reference(self.goals[self.index], self._zero, self._zero)


@dataclass
class GoalAttempt:
    """One goal of a :class:`RandomGoals` sequence and how it ended."""

    t_start: float
    t_end: float
    goal: np.ndarray
    reached: bool
    error: float


class RandomGoals:
    """A new random goal each time the current one is reached within ``precision`` (§4.4:
    "Once the task is achieved, a new random task is specified"), or after ``timeout`` s
    without reaching it (the thesis is silent on unreachable or too slow goals)."""

    def __init__(
        self, sample: Callable[[], np.ndarray], precision: float, timeout: float = np.inf,
    ) -> None:
        if not precision > 0 or not timeout > 0:
            raise ValueError("precision and timeout must be positive")
        self._sample = sample
        self.precision = float(precision)
        self.timeout = float(timeout)
        self.attempts: list[GoalAttempt] = []
        self.goal = np.asarray(sample(), dtype=float)
        self._t_start = 0.0
        self._zero = np.zeros_like(self.goal)

    @property
    def t_start(self) -> float:
        """When the current goal was given."""
        return self._t_start

    def reference(self, xi: np.ndarray, t: float) -> Reference:
        d = self.goal - xi
        err = _norm(d)
        reached = err <= self.precision
        if reached or t - self._t_start >= self.timeout:
            self.attempts.append(GoalAttempt(self._t_start, t, self.goal, reached, err))
            self.goal = np.asarray(self._sample(), dtype=float)
            self._t_start = t
        return Reference(self.goal, self._zero, self._zero)


class MovingReference:
    """A reference trajectory ξ†(t) given by functions of time (chapter 5's circle)."""

    def __init__(
        self,
        position: Callable[[float], np.ndarray],
        velocity: Callable[[float], np.ndarray] | None = None,
        acceleration: Callable[[float], np.ndarray] | None = None,
    ) -> None:
        self._p, self._v, self._a = position, velocity, acceleration

    def reference(self, xi: np.ndarray, t: float) -> Reference:
        pos = np.asarray(self._p(t), dtype=float)
        zero = np.zeros_like(pos)
        vel = zero if self._v is None else np.asarray(self._v(t), dtype=float)
        acc = zero if self._a is None else np.asarray(self._a(t), dtype=float)
        return Reference(pos, vel, acc)


def circle_reference(
    centre: Sequence[float], radius: float, period: float, plane: tuple[int, int] = (0, 1),
    dim: int | None = None,
) -> MovingReference:
    """ξ†(t) on a circle of the given radius and period in two coordinates of the task space."""
    c = np.asarray(centre, dtype=float)
    dim = c.shape[0] if dim is None else dim
    w = 2.0 * np.pi / period
    a, b = plane

    def pos(t: float) -> np.ndarray:
        out = c.copy()
        out[a] += radius * np.cos(w * t)
        out[b] += radius * np.sin(w * t)
        return out

    def vel(t: float) -> np.ndarray:
        out = np.zeros(dim)
        out[a] = -radius * w * np.sin(w * t)
        out[b] = radius * w * np.cos(w * t)
        return out

    def acc(t: float) -> np.ndarray:
        out = np.zeros(dim)
        out[a] = -radius * w * w * np.cos(w * t)
        out[b] = -radius * w * w * np.sin(w * t)
        return out

    return MovingReference(pos, vel, acc)


@dataclass
class TaskController:
    """P / PD / PID / feed-forward corrector (Eq. 1.18-1.21).

    command = [ν† if feedforward] + K_p (ξ† − ξ) + K_d (ν† − ν) + K_i ∫(ξ† − ξ) dt

    With only K_p this is Eq. 3.6, the desired task velocity of Algorithms 3-6.
    """

    dim: int
    kp: float | np.ndarray = 5.0
    kd: float | np.ndarray = 0.0
    ki: float | np.ndarray = 0.0
    feedforward: bool = False
    _kp: np.ndarray = field(init=False, repr=False)
    _kd: np.ndarray = field(init=False, repr=False)
    _ki: np.ndarray = field(init=False, repr=False)
    _integral: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        self._kp = as_gain(self.kp, self.dim, "kp")
        self._kd = as_gain(self.kd, self.dim, "kd")
        self._ki = as_gain(self.ki, self.dim, "ki")
        self._use_kd = bool(np.any(self._kd))
        self._use_ki = bool(np.any(self._ki))
        # a diagonal K_p (a scalar or per-axis gain, every config's) is applied elementwise:
        # each row of K_p @ e has one nonzero product, so the same numbers for a finite error
        # but the sign of an exact zero (K_p @ [-0, 1] gives +0, k·(-0) gives -0) and where
        # an error component is NaN (K_p @ e is NaN in every row, k·e in that one)
        off = self._kp - np.diag(np.diag(self._kp))
        self._kp_diag = np.diag(self._kp).copy() if not np.any(off) else None
        self._p_only = not (self.feedforward or self._use_kd or self._use_ki)
        #: whether :meth:`command` needs the current task velocity ν (a D term)
        self.needs_velocity = self._use_kd
        self.reset()

    def reset(self) -> None:
        self._integral = np.zeros(self.dim)

    def command(
        self, ref: Reference, xi: np.ndarray, nu: np.ndarray | None = None, dt: float = 0.0
    ) -> np.ndarray:
        err = ref.position - xi
        out = self._kp @ err if self._kp_diag is None else self._kp_diag * err
        if self._p_only:
            return out
        if self.feedforward:
            out = out + ref.velocity
        if self._use_kd:
            if nu is None:
                raise ValueError("a PD/PID controller needs the current task velocity ν")
            out = out + self._kd @ (ref.velocity - nu)
        if self._use_ki:
            self._integral = self._integral + err * dt
            out = out + self._ki @ self._integral
        return out
