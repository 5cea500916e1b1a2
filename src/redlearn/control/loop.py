"""The control loops of Algorithms 3 and 4 (§3.1.3), and their velocity-level variant.

Each step:
  1. ν_i* = controller_i(ξ_i†(t), ξ_i(t))                    desired task velocities (Eq. 3.6)
  2. q̇* = J1⁺ν1* + (J2 P_J1)⁺(ν2* − J2 J1⁺ ν1*)             projection method (Eq. 3.7, Alg. 3)
     or q̇* = [J1; J2]⁻¹ [ν1*; ν2*]                          extended Jacobian (Eq. 3.8, Alg. 4)
  3. q̈* = (q̇* − q̇)/dt                                      desired joint acceleration
     (or K_v (q̇* − q̇) with ``velocity_gain`` K_v, not in the thesis)
  4. τ = ID(q, q̇, q̈*)                                       desired torques
     (or, with ``impedance``, ARBORIS's convention: τ = Γ0 + Z q̇(t+dt) with Z = −K_v Â and
     Γ0 = ID(q, q̇, q̈*) + K_v Â q̇, so that τ = Â K_v (q̇* − q̇(t+dt)) + b̂: Eq. 4.1's
     semi-implicit integration closes the velocity loop at t+dt)
  5. simulator step
A velocity-controlled backend (chapter 5) takes q̇* directly. Models learn from each step's
(q, q̇, q̈, τ, ξ) through their ``observe`` method.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from numba import njit
from tqdm import tqdm

from redlearn import numba_cache  # noqa: F401  (grouped cache stamp, first)
from redlearn.control import linalg
from redlearn.control.models import DynamicsModel, StepSample, TaskModel
from redlearn.control.task_controllers import TaskController

METHODS = ("projection", "extended")
#: what a learning dynamics model is given as the acceleration its torques produced: the one
#: measured after the step, q̈(t+dt) = (q̇(t+dt) − q̇(t))/dt (Eq. 6.1), or the one the controller
#: asked for, q̈* (a model then learns what it commanded)
LEARN_TARGETS = ("measured", "desired")
#: what the task controllers close the loop on: the measured position of the controlled point,
#: or the task model's own prediction ξ̂ of it (§3.4: with a learnt model "the controlled point
#: is perceived at another position")
FEEDBACKS = ("measured", "model")
_NOISE_BLOCK = 1024  # exploration noise vectors drawn per call of the generator


def _jacobian_only(model: TaskModel):
    """The model's ``predict_jacobian`` if it gives the Jacobian ``predict`` gives: defined
    beside the ``predict`` in use (a subclass or an instance that replaces ``predict`` alone
    keeps its own Jacobian), else None."""
    fn = getattr(model, "predict_jacobian", None)
    if fn is None or "predict" in getattr(model, "__dict__", {}):
        return None
    mro = type(model).__mro__
    owner = next((c for c in mro if "predict" in c.__dict__), None)
    return fn if owner is not None and "predict_jacobian" in owner.__dict__ else None


@njit(cache=True)
def _deadbeat(qd_des: np.ndarray, qd: np.ndarray, dt: float) -> np.ndarray:
    """Step 3, q̈* = (q̇* − q̇)/dt: numpy's two operations in one call (the same numbers)."""
    return (qd_des - qd) / dt


@dataclass
class Task:
    """One controlled point: its model, which components of its position are constrained, its
    goal source and its controller. Tasks are given to the loop in priority order."""

    name: str
    model: TaskModel
    goal: object  # FixedGoal | GoalSequence | MovingReference (anything with .reference)
    controller: TaskController
    components: tuple[int, ...] = (0, 1)

    @property
    def frame(self) -> str:
        return self.model.frame

    @property
    def dim(self) -> int:
        return len(self.components)


@dataclass
class ExternalForce:
    """A world force applied at a point of a link during [t_on, t_off) (chapter 6)."""

    force: np.ndarray
    link: int = -1
    point: np.ndarray | None = None
    t_on: float = 0.0
    t_off: float = np.inf

    def active(self, t: float) -> bool:
        return self.t_on <= t < self.t_off


@dataclass
class Record:
    """Time series of a run, one row per control step (state at t, command applied at t)."""

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    tau: np.ndarray
    qd_des: np.ndarray
    frames: dict[str, np.ndarray]
    goals: list[np.ndarray]
    errors: list[np.ndarray]
    tasks: list[str] = field(default_factory=list)
    #: time of the step at which the run stopped because the arm was lost (NaN: it was not)
    diverged_at: float = float("nan")


class ControlLoop:
    """Algorithm 3 (``method="projection"``) or Algorithm 4 (``method="extended"``).

    Args:
        backend: a simulator (``state``, ``frame_positions``, ``step``, ``dt``).
        tasks: tasks in priority order.
        dynamics: inverse-dynamics model; None for a velocity-controlled backend.
        method: "projection" (Eq. 3.7, extended to k tasks) or "extended" (Eq. 3.8).
        record_frames: frames whose measured positions are recorded.
        sv_tol, damping: see :mod:`redlearn.control.linalg`.
        external_force: optional force applied by the simulator (chapter 6).
        exploration_std: standard deviation (rad/s) of Gaussian noise added to q̇* at every
            step, seeded by ``exploration_seed``: the exploration a model learning from
            scratch needs (an untrained XCSF predicts Ĵ = 0, so q̇* = 0 and the arm would never
            move to produce data).
        feedback: "measured" (the controllers see the simulator's position of each point) or
            "model" (they see the task model's prediction ξ̂(q), §3.4; the goal switches on
            it too). Recorded errors are always measured ones.
        velocity_gain: K_v (s⁻¹) of q̈* = K_v (q̇* − q̇); None is the algorithms' 1/dt (step 3),
            which makes the joint-velocity loop deadbeat: stable only if the inertia the
            dynamics model implies, Â = ∂τ/∂q̈, satisfies |eig(I − A⁻¹Â)| < 1. A smaller K_v
            tolerates a worse Â (|eig(I − K_v dt A⁻¹Â)| < 1).
        observers: models that learn from every step without acting on it (§6.1.1: a learnt
            ID refined while the analytic one drives the arm); anything with ``observe``.
        impedance: ARBORIS's controller convention (its doc/simulation.rst; thesis Eq. 4.1):
            the command is a torque Γ0 and an impedance Z = −K_v Â (Â = ``dynamics.inertia``,
            K_v = 1/dt or ``velocity_gain``), and the backend integrates τ = Γ0 + Z q̇(t+dt)
            implicitly (``backend.step(tau0, impedance=Z)``, :class:`ArborisArm`). With an
            exact model the velocity error is then multiplied by (A + K_v dt Â)⁻¹A per step:
            stable for any positive definite Â. The torque recorded and learnt is the one
            applied, Γ0 + Z q̇(t+dt).
        learn_target: the acceleration the learning models are given (``LEARN_TARGETS``).
        monitor: called after each command as ``monitor.record(t, q, q̇, q̈*, dynamics)``
            (:class:`redlearn.control.stability.StabilityMonitor`); it must not change the
            models.
    """

    def __init__(
        self,
        backend,
        tasks: Sequence[Task],
        dynamics: DynamicsModel | None = None,
        method: str = "projection",
        record_frames: Sequence[str] = (),
        sv_tol: float = linalg.DEFAULT_TOL,
        damping: float = 0.0,
        external_force: ExternalForce | None = None,
        exploration_std: float = 0.0,
        exploration_seed: int = 0,
        feedback: str = "measured",
        velocity_gain: float | None = None,
        observers: Sequence = (),
        impedance: bool = False,
        learn_target: str = "measured",
        monitor=None,
    ) -> None:
        if method not in METHODS:
            raise ValueError(f"method must be one of {METHODS}, got {method!r}")
        if feedback not in FEEDBACKS:
            raise ValueError(f"feedback must be one of {FEEDBACKS}, got {feedback!r}")
        self.model_feedback = feedback == "model"
        if not tasks:
            raise ValueError("at least one task is needed")
        if sv_tol <= 0 or damping < 0:
            raise ValueError("sv_tol must be > 0 and damping >= 0")
        self.backend = backend
        self.tasks = list(tasks)
        self.dynamics = dynamics
        self.method = method
        self.sv_tol = float(sv_tol)
        self.damping = float(damping)
        self.external_force = external_force
        if exploration_std < 0:
            raise ValueError("exploration_std must be >= 0")
        self.exploration_std = float(exploration_std)
        self._explore_rng = np.random.default_rng(exploration_seed)
        self._noise = np.empty((0, 0))
        self._noise_row = 0
        self.dt = backend.dt
        if velocity_gain is not None and not (np.isfinite(velocity_gain) and velocity_gain > 0):
            raise ValueError(f"velocity_gain must be positive and finite, got {velocity_gain}")
        self.velocity_gain = None if velocity_gain is None else float(velocity_gain)
        if learn_target not in LEARN_TARGETS:
            raise ValueError(f"learn_target must be one of {LEARN_TARGETS}, got {learn_target!r}")
        self.learn_desired = learn_target == "desired"
        self.impedance = bool(impedance)
        if self.impedance and (dynamics is None or not hasattr(dynamics, "inertia")):
            raise ValueError("the impedance law needs a dynamics model with an inertia(q, qd, "
                             "qdd) method (Â = ∂τ/∂q̈)")
        self.monitor = monitor
        frames: list[str] = []
        for name in [t.frame for t in self.tasks] + list(record_frames):
            if name not in frames:
                frames.append(name)
        self.frames = frames
        self._task_rows = [frames.index(t.frame) for t in self.tasks]
        self._dims = np.array([t.dim for t in self.tasks], dtype=np.int64)
        # contiguous component ranges become slices (rows of a C-contiguous J stay contiguous)
        self._selectors = [
            slice(t.components[0], t.components[-1] + 1)
            if list(t.components) == list(range(t.components[0], t.components[-1] + 1))
            else np.asarray(t.components)
            for t in self.tasks
        ]
        self._learners = [
            m for m in [t.model for t in self.tasks] + [dynamics] + list(observers)
            if m is not None and getattr(m, "learns", True)
        ]
        self._want_velocity = any(getattr(m, "wants_task_velocity", False)
                                  for m in self._learners)
        # how the frames are read each step: positions only, positions and velocities from one
        # query of the simulator, or two queries
        if not self._want_velocity:
            self._query = 0
        elif hasattr(backend, "frame_positions_velocities"):
            self._query = 1
        else:
            self._query = 2
        self._single = self.tasks[0] if len(self.tasks) == 1 else None
        # the Jacobian alone where a model gives it for less and its position is not needed
        self._jacobian_only = [None if self.model_feedback else _jacobian_only(t.model)
                               for t in self.tasks]

    # ------------------------------------------------------------------ one step
    def desired_velocity(
        self, q: np.ndarray, xi_meas: np.ndarray, t: float, qd: np.ndarray
    ) -> tuple[np.ndarray, list[np.ndarray], list[np.ndarray]]:
        """Steps 1-2: desired operational velocities and the joint velocity resolving them.
        Returns q̇*, the references and the measured task positions."""
        task = self._single
        if task is not None:  # one task: q̇* = J⁺ν* (Eq. 1.28); the same numbers as below
            nu, J, ref, xi = self._task_command(task, self._task_rows[0], self._selectors[0],
                                                self._jacobian_only[0], q, xi_meas, t, qd)
            return linalg.pinv(J, self.sv_tol, self.damping) @ nu, [ref], [xi]
        Js, nus, goals, xis = [], [], [], []
        for task, row, sel, jac in zip(self.tasks, self._task_rows, self._selectors,
                                       self._jacobian_only, strict=True):
            nu, J, ref, xi = self._task_command(task, row, sel, jac, q, xi_meas, t, qd)
            Js.append(J)
            nus.append(nu)
            goals.append(ref)
            xis.append(xi)
        if self.method == "extended":
            if len(self.tasks) == 2:
                qd_des = linalg.extended(Js[0], nus[0], Js[1], nus[1], self.sv_tol, self.damping)
            else:
                qd_des = linalg.pinv(np.vstack(Js), self.sv_tol, self.damping) @ np.concatenate(nus)
        elif len(self.tasks) == 2:
            qd_des = linalg.prioritized(Js[0], nus[0], Js[1], nus[1], self.sv_tol, self.damping)
        else:
            qd_des = linalg.prioritized_stack(
                np.ascontiguousarray(np.vstack(Js)), np.concatenate(nus), self._dims,
                self.sv_tol, self.damping,
            )
        return qd_des, goals, xis

    def _task_command(
        self, task: Task, row: int, sel, jac, q: np.ndarray, xi_meas: np.ndarray, t: float,
        qd: np.ndarray,
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Step 1 for one task: ν* (Eq. 3.6), its Jacobian Ĵ, the reference ξ† and the
        measured position ξ (``jac``: the model's ``predict_jacobian`` if it is to be used)."""
        xi = xi_meas[row, sel]
        if jac is not None:
            J = jac(q)[sel]
            xi_ctrl = xi
        else:
            xi_hat, J = task.model.predict(q)
            J = J[sel]
            xi_ctrl = np.asarray(xi_hat)[sel] if self.model_feedback else xi
        ref = task.goal.reference(xi_ctrl, t)
        ctrl = task.controller
        nu = ctrl.command(ref, xi_ctrl, J @ qd if ctrl.needs_velocity else None, self.dt)
        return nu, J, ref.position, xi

    def _exploration(self, n: int) -> np.ndarray:
        """The next exploration noise vector. Drawn from the generator in blocks of
        ``_NOISE_BLOCK`` rows: the generator fills a block in order, so row k is the vector k
        single draws of ``n`` values would give (the same numbers, one call per block)."""
        if self._noise_row >= self._noise.shape[0] or self._noise.shape[1] != n:
            self._noise = self._explore_rng.normal(0.0, self.exploration_std, (_NOISE_BLOCK, n))
            self._noise_row = 0
        row = self._noise[self._noise_row]
        self._noise_row += 1
        return row

    def step(self, t: float) -> tuple:
        backend = self.backend
        q, qd = backend.state()
        if self._query == 0:
            xi_meas, xi_vel = backend.frame_positions(self.frames), None
        elif self._query == 1:  # one query of the simulator
            xi_meas, xi_vel = backend.frame_positions_velocities(self.frames)
        else:
            xi_meas = backend.frame_positions(self.frames)
            xi_vel = backend.frame_velocities(self.frames)
        qd_des, goals, xis = self.desired_velocity(q, xi_meas, t, qd)
        if self.exploration_std > 0:
            qd_des = qd_des + self._exploration(qd_des.shape[0])
        force = self.external_force
        if self.dynamics is None:
            tau = None
            backend.step(qd_des)
        else:
            if self.velocity_gain is None:
                qdd_des = _deadbeat(qd_des, qd, self.dt)  # Algorithms 3-6
            else:
                qdd_des = self.velocity_gain * (qd_des - qd)
            if self.monitor is not None:
                self.monitor.record(t, q, qd, qdd_des, self.dynamics)
            tau = self.dynamics.torques(q, qd, qdd_des)
            kw = {}
            if self.impedance:  # τ = Γ0 + Z q̇(t+dt), Z = −K_v Â (ARBORIS, Eq. 4.1)
                kv = 1.0 / self.dt if self.velocity_gain is None else self.velocity_gain
                Z = -kv * self.dynamics.inertia(q, qd, qdd_des)
                tau = tau - Z @ qd
                kw["impedance"] = Z
            if force is not None and force.active(t):
                backend.step(tau, force=force.force, force_link=force.link,
                             force_point=force.point, **kw)
            else:
                backend.step(tau, **kw)
        if self._learners or self.impedance:
            _, qd_next = backend.state()
            if self.impedance:
                tau = tau + Z @ qd_next  # the torque applied over the step
                if self.learn_desired:  # what the implicit law asked for at t+dt
                    qdd_des = kv * (qd_des - qd_next)
        if self._learners:
            frames = self.frames
            qdd = qdd_des if self.learn_desired and tau is not None else (qd_next - qd) / self.dt
            sample = StepSample(
                t, q, qd, qdd, tau, dict(zip(frames, xi_meas, strict=True)),
                None if xi_vel is None else dict(zip(frames, xi_vel, strict=True)),
            )
            for m in self._learners:
                m.observe(sample)
        return q, qd, tau, qd_des, xi_meas, goals, xis

    # ------------------------------------------------------------------ a run
    def run(self, duration: float, progress: bool = False, desc: str = "control",
            stop_on_divergence: bool = False) -> Record:
        """``duration`` s of steps from the backend's state. With ``stop_on_divergence`` a step
        whose torques or next state are not finite (a lost arm: the backend or a model raises
        ValueError) ends the run there: the rows from it on are NaN and ``Record.diverged_at``
        is its time; otherwise the error propagates."""
        n_steps = int(round(duration / self.dt))
        if n_steps <= 0:
            raise ValueError(f"duration must cover at least one step, got {duration}")
        n = self.backend.n
        rec_t = np.arange(n_steps) * self.dt
        rec_q = np.empty((n_steps, n))
        rec_qd = np.empty((n_steps, n))
        rec_tau = np.full((n_steps, n), np.nan)
        rec_qdd = np.empty((n_steps, n))
        rec_frames = np.empty((n_steps, len(self.frames), getattr(self.backend, "space_dim", 2)))
        rec_goals = [np.empty((n_steps, t.dim)) for t in self.tasks]
        tasks = range(len(self.tasks))
        diverged_at = float("nan")
        for k in tqdm(range(n_steps), desc=desc, disable=not progress, mininterval=1.0):
            try:
                q, qd, tau, qd_des, xi_meas, goals, _ = self.step(rec_t[k])
                lost = stop_on_divergence and not (np.all(np.isfinite(q))
                                                   and np.all(np.isfinite(qd)))
            except ValueError:
                if not stop_on_divergence:
                    raise
                lost = True
            if lost:  # the arm is lost: the run ends here, its remaining rows NaN
                diverged_at = float(rec_t[k])
                for a in (rec_q, rec_qd, rec_tau, rec_qdd, rec_frames, *rec_goals):
                    a[k:] = np.nan
                break
            rec_q[k] = q
            rec_qd[k] = qd
            if tau is not None:
                rec_tau[k] = tau
            rec_qdd[k] = qd_des
            rec_frames[k] = xi_meas
            for i in tasks:
                rec_goals[i][k] = goals[i]
        # each task's measured position is its components of its frame's row (_task_command)
        rec_xi = [rec_frames[:, row, sel] for row, sel in zip(self._task_rows, self._selectors,
                                                              strict=True)]
        return Record(
            t=rec_t, q=rec_q, qd=rec_qd, tau=rec_tau, qd_des=rec_qdd,
            frames={f: rec_frames[:, i] for i, f in enumerate(self.frames)},
            goals=rec_goals,
            errors=[np.linalg.norm(g - x, axis=1) for g, x in zip(rec_goals, rec_xi, strict=True)],
            tasks=[t.name for t in self.tasks],
            diverged_at=diverged_at,
        )
