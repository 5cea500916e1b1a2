"""Chapter 6's readings: the ways of reading the thesis's setup under which its learnt inverse
dynamics might control the arm, and the learners beside LWPR (issue 26).

A :class:`Reading` is one named variant of the printed setup (``lwpr``: Table 6.1, PyBullet's
explicit integration, q̈* = (q̇* − q̇)/dt, the measured q̈ learnt, the refinement with init_D 5),
each a model of the ledger:

* the **learner** of the inverse dynamics: ``lwpr`` (with ``id_params`` overriding Table 6.1:
  Fig 6.1's 2,300 fields), ``ssgpr`` (:class:`redlearn.learners.ssgpr.SSGPR`) or
  ``semiparametric`` (:class:`redlearn.learners.semiparametric.SemiparametricID`);
* the **integration**: ``pybullet`` or ``arboris`` (:class:`redlearn.sim.arboris_backend.
  ArborisArm`, Eq. 4.1 as ARBORIS's doc writes it), with ``impedance`` the controller in
  ARBORIS's convention, τ = Γ0 + Z q̇(t+dt), Z = −K_v Â;
* ``velocity_gain`` K_v below 1/dt (not deadbeat);
* ``learn_target``: the measured q̈(t+dt) (Eq. 6.1) or the desired q̈*;
* ``refine``: how Fig 6.2's refinement along the task runs: ``excitation`` (the standard
  deviation, rad/s², of a random acceleration added to the analytic controller's, so that the
  slope of τ in q̈ is identifiable), ``w_gen`` (a higher w_gen during the refinement: a new
  field wherever the nearest one's weight is below it), ``fresh`` (a model without the random
  bootstrap, learnt along the path only), ``movements`` (the refinement's lengths tested) and
  ``init_D`` (of the fields created then; 5 as printed).

What each stage runs for a reading is what it changes: Fig 6.1 only if the learner or its
parameters differ; Fig 6.7-6.8 (no refinement there) only if anything but the refinement
does; Fig 6.5-6.6 and §6.3 for a learner other than LWPR.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pandas as pd

LEARNERS = ("lwpr", "ssgpr", "semiparametric")
INTEGRATIONS = ("pybullet", "arboris")
LEARN_TARGETS = ("measured", "desired")
REFINE_KEYS = ("excitation", "w_gen", "fresh", "movements", "init_D")
#: the stages a reading can go through
STAGES = ("id", "tasks", "perturbation", "online", "joint")


@dataclass(frozen=True)
class Reading:
    """One reading of the chapter 6 setup (see the module docstring)."""

    name: str = "lwpr"
    label: str = "Table 6.1 as printed"
    learner: str = "lwpr"
    id_params: Mapping[str, Any] = field(default_factory=dict)
    integration: str = "pybullet"
    impedance: bool = False
    velocity_gain: float | None = None
    learn_target: str = "measured"
    refine: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.learner not in LEARNERS:
            raise ValueError(f"reading {self.name!r}: learner must be one of {LEARNERS}, got "
                             f"{self.learner!r}")
        if self.integration not in INTEGRATIONS:
            raise ValueError(f"reading {self.name!r}: integration must be one of "
                             f"{INTEGRATIONS}, got {self.integration!r}")
        if self.impedance and self.integration != "arboris":
            raise ValueError(f"reading {self.name!r}: the impedance law needs the arboris "
                             f"integration (PyBullet takes torques only)")
        if self.learn_target not in LEARN_TARGETS:
            raise ValueError(f"reading {self.name!r}: learn_target must be one of "
                             f"{LEARN_TARGETS}, got {self.learn_target!r}")
        if self.velocity_gain is not None and not (np.isfinite(self.velocity_gain)
                                                   and self.velocity_gain > 0):
            raise ValueError(f"reading {self.name!r}: velocity_gain must be positive, got "
                             f"{self.velocity_gain}")
        unknown = set(self.refine) - set(REFINE_KEYS)
        if unknown:
            raise ValueError(f"reading {self.name!r}: unknown refine keys {sorted(unknown)}; "
                             f"expected some of {REFINE_KEYS}")
        if self.learner != "lwpr" and ({"w_gen", "init_D"} & set(self.refine)):
            raise ValueError(f"reading {self.name!r}: refine.w_gen and refine.init_D are LWPR "
                             f"settings")

    @classmethod
    def from_config(cls, name: str, section: Mapping[str, Any]) -> Reading:
        """A reading from its ``ch6.readings.<name>`` section."""
        s = dict(section)
        return cls(
            name=name, label=str(s.get("label", name)), learner=s.get("learner", "lwpr"),
            id_params=dict(s.get("id_params", {})),
            integration=s.get("integration", "pybullet"),
            impedance=bool(s.get("impedance", False)),
            velocity_gain=(None if s.get("velocity_gain") is None
                           else float(s["velocity_gain"])),
            learn_target=s.get("learn_target", "measured"),
            refine=dict(s.get("refine", {})),
        )

    # ------------------------------------------------------------------ what it changes
    @property
    def changes_model(self) -> bool:
        """The learner or its parameters differ from Table 6.1's LWPR."""
        return self.learner != "lwpr" or bool(self.id_params)

    @property
    def changes_loop(self) -> bool:
        """Anything of the control loop differs from Algorithms 5-6 as printed."""
        return (self.integration != "pybullet" or self.impedance
                or self.velocity_gain is not None or self.learn_target != "measured")

    @property
    def stages(self) -> tuple[str, ...]:
        out = ["tasks"]
        if self.changes_model:
            out.append("id")
        if self.changes_model or self.changes_loop:
            out.append("perturbation")
        if self.learner != "lwpr":
            out += ["online", "joint"]
        return tuple(s for s in STAGES if s in out)

    @property
    def law(self) -> str:
        """The velocity loop's law (:mod:`redlearn.control.stability`)."""
        return "impedance" if self.impedance else "explicit"

    # ------------------------------------------------------------------ the loop
    def loop_kwargs(self, stage_gain: float | None = None) -> dict[str, Any]:
        """Keyword arguments of :class:`redlearn.control.ControlLoop` for this reading (K_v:
        the reading's, else the stage's own ``velocity_gain``)."""
        gain = self.velocity_gain if self.velocity_gain is not None else stage_gain
        return {"velocity_gain": None if gain is None else float(gain),
                "impedance": self.impedance, "learn_target": self.learn_target}

    def backend(self, arm, dt: float, q0: np.ndarray):
        """The simulator of this reading, a context manager."""
        if self.integration == "arboris":
            from redlearn.sim.arboris_backend import ArborisArm

            return ArborisArm(arm, dt, q0=q0)
        from redlearn.sim.pybullet_backend import PyBulletArm

        return PyBulletArm(arm, dt, q0=q0)

    # ------------------------------------------------------------------ the learner
    def make_learner(self, arm, learner_params: Mapping[str, Any], seed: int):
        """A fresh inverse-dynamics learner of ``arm`` (n = its joints: 3·n inputs [q mod 2π,
        q̇, q̈], n torques), from ``learner_params`` (the stage's parameters of this learner:
        Table 6.1's for LWPR, ``ch6.learners.<learner>.params`` otherwise) with the reading's
        ``id_params`` over them."""
        dof = arm.n_dof
        params = merge_params(learner_params, self.id_params)
        if self.learner == "lwpr":
            from redlearn.experiments.ch6 import inverse_dynamics as ch6_id

            return ch6_id.make_lwpr(ch6_id.id_params(params, dof), n_in=3 * dof, n_out=dof)
        if self.learner == "ssgpr":
            from redlearn.learners.ssgpr import SSGPR

            return SSGPR(3 * dof, dof, seed=int(seed), **params)
        from redlearn.learners.semiparametric import SemiparametricID

        return SemiparametricID(arm, seed=int(seed), **params)


    def load_learner(self, path):
        """A model of this reading's learner saved by its ``save`` (a foreign file fails with
        the learner's own error, naming it)."""
        if self.learner == "lwpr":
            from redlearn.learners.lwpr import LWPR

            return LWPR.load(path)
        if self.learner == "ssgpr":
            from redlearn.learners.ssgpr import SSGPR

            return SSGPR.load(path)
        from redlearn.learners.semiparametric import SemiparametricID

        return SemiparametricID.load(path)

    def dynamics(self, learner, learn: bool = True):
        """The control loop's dynamics model of a learner of this reading."""
        from redlearn.learners.dynamics_models import LWPRDynamicsModel, RegressionDynamicsModel

        wrap = LWPRDynamicsModel if self.learner == "lwpr" else RegressionDynamicsModel
        return wrap(learner, learn=learn)


PRINTED = Reading()


def merge_params(base: Mapping[str, Any], over: Mapping[str, Any]) -> dict[str, Any]:
    """``over``'s parameters over ``base``'s, nested sections (a residual's parameters)
    merged key by key."""
    out = dict(base)
    for k, v in dict(over).items():
        out[k] = (merge_params(out[k], v) if isinstance(v, Mapping)
                  and isinstance(out.get(k), Mapping) else v)
    return out


def readings_of(section: Mapping[str, Mapping[str, Any]] | None) -> dict[str, Reading]:
    """Every reading of ``ch6.readings`` by name."""
    return {name: Reading.from_config(name, s) for name, s in dict(section or {}).items()}


def model_size(learner) -> dict[str, float]:
    """What a learnt inverse dynamics stores: receptive fields (LWPR, largest output and
    total), classifiers (XCSF), features (SSGPR) or parameters (semiparametric)."""
    if hasattr(learner, "n_rfs"):
        rfs = [int(v) for v in learner.n_rfs]
        return {"rfs_max": float(max(rfs)), "rfs_total": float(sum(rfs))}
    if hasattr(learner, "n_macro"):
        return {"macro": float(learner.n_macro), "micro": float(learner.n_micro)}
    if hasattr(learner, "n_features"):
        return {"features": float(learner.n_features)}
    return {}


class ExcitedDynamics:
    """The analytic inverse dynamics with a random acceleration added to the command,
    τ = ID(q, q̇, q̈* + ε), ε ~ N(0, σ²) per joint and step, seeded (the ``excitation`` of a
    refinement: the arm's accelerations then vary along the task, so the slope of τ in q̈ is
    identifiable; without it the slow task hardly accelerates)."""

    learns = False

    def __init__(self, analytic, sigma: float, seed: int) -> None:
        if not (np.isfinite(sigma) and sigma >= 0):
            raise ValueError(f"the excitation must be >= 0 rad/s², got {sigma}")
        self.arm = analytic
        self.sigma = float(sigma)
        self._rng = np.random.default_rng([int(seed), 69])

    def torques(self, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> np.ndarray:
        eps = self._rng.normal(0.0, self.sigma, len(q)) if self.sigma > 0 else 0.0
        return self.arm.inverse_dynamics(q, qd, np.asarray(qdd, dtype=float) + eps)

    def inertia(self, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> np.ndarray:
        return self.arm.mass_matrix(q)

    def observe(self, sample) -> None:
        """The analytic model does not learn."""


# ---------------------------------------------------------------------------- the table
#: the table's columns: (column, metric template, how the seeds are summarised, unit)
TABLE_COLUMNS = (
    ("fig6_1_rfs", "ch6.id_bootstrap.{m}.rfs_per_output_final", "mean", ""),
    ("fig6_1_nmae_tau1", "ch6.id_bootstrap.{m}.nmae_tau1_final", "mean", ""),
    ("fig6_1_nmse_tau3", "ch6.id_bootstrap.{m}.nmse_tau3_final", "mean", ""),
    ("fig6_4_ee_err_max", "ch6.tasks.{m}.ee_err_max", "mean", "m"),
    ("fig6_4_seeds_under_bound", "ch6.tasks.{m}.ee_err_max", "under:bound", ""),
    ("fig6_2_new_rfs", "ch6.tasks.{m}.refine_new_rfs", "mean", ""),
    ("fig6_2_movements_needed", "ch6.tasks.{m}.refine_movements_needed", "mean", ""),
    ("fig6_6_straightness", "ch6.xcsf_p2p.{m}.straightness_final", "mean", ""),
    ("fig6_7_dev_fifth", "ch6.perturb.{m}.on_dev_fifth", "mean", "m"),
    ("fig6_7_seeds_adapted", "ch6.perturb.{m}.on_dev_fifth", "under:tol", ""),
    ("fig6_7_seeds_lost", "ch6.perturb.{m}.on_lost", "sum", ""),
    ("fig6_8_recovery_time", "ch6.perturb.{m}.after_recovery_time", "mean", "s"),
    ("fig6_8_seeds_recovered", "ch6.perturb.{m}.after_recovery_time", "finite", ""),
    ("s6_3_simultaneous_ee_err_max", "ch6.joint.{m}.simultaneous_ee_err_max", "mean", "m"),
)


def _summarise(values: list[float], how: str, tol: float, bound: float) -> str:
    vals = [math.nan if v is None else float(v) for v in values]
    n = len(vals)
    if n == 0:
        return ""
    if how == "sum":
        return f"{int(np.nansum(vals))}/{n}"
    if how == "finite":
        return f"{int(np.sum(np.isfinite(vals)))}/{n}"
    if how.startswith("under:"):
        limit = tol if how == "under:tol" else bound
        return f"{int(np.sum(np.asarray(vals) <= limit))}/{n}"
    finite = [v for v in vals if np.isfinite(v)]
    if not finite:
        return f"NaN ({n})"
    mean = float(np.mean(finite))
    text = f"{mean:.3g}" if len(finite) == 1 else f"{mean:.3g} ± {float(np.std(finite)):.2g}"
    return text if len(finite) == n else f"{text} ({len(finite)}/{n})"


def readings_table(runs: list[Mapping[str, Any]], names: list[str], labels: Mapping[str, str],
                   stages: Mapping[str, list[str]], tol: float,
                   bound: float = 0.015) -> pd.DataFrame:
    """Reading × (Fig 6.1 fields and NMAE, Fig 6.4 largest error and seeds under ``bound``, the
    fields the refinement created (LWPR, all outputs) and the refinement needed, Fig 6.6
    straightness, Fig 6.7 deviation of the fifth reach and seeds adapted (within ``tol``) or
    lost, Fig 6.8 recovery time, §6.3) from the runs' metrics
    files (mean ± std over seeds; a/b: seeds of b that meet it). A stage a reading does not
    change shows "= lwpr" (it is the printed setup's run)."""
    values: dict[str, list[float]] = {}
    for run in runs:
        for key, m in run["metrics"].items():
            values.setdefault(key, []).append(m["value"])
    stage_of = {"fig6_1": "id", "fig6_4": "tasks", "fig6_2": "tasks", "fig6_6": "online",
                "fig6_7": "perturbation", "fig6_8": "perturbation", "s6_3": "joint"}
    rows = []
    for name in names:
        row: dict[str, Any] = {"model": name, "label": labels.get(name, name)}
        for col, template, how, _ in TABLE_COLUMNS:
            stage = stage_of[col.split("_")[0] + "_" + col.split("_")[1]]
            key = template.format(m=name)
            if key in values:
                row[col] = _summarise(values[key], how, tol, bound)
            elif stage not in stages.get(name, []) and stage in ("id", "perturbation"):
                row[col] = "= lwpr"
            else:
                row[col] = ""
        rows.append(row)
    return pd.DataFrame(rows)
