"""The learnt models of a hand (issue 28 §3): what a learner sees and the Jacobian it gives.

Every model learns from the same measurements of its hand, as a robot would have them: the
angles q of the joints that move the hand (the torso's and the arm's), their velocities q̇, the
hand's position x and velocity ν. Each uses what its method needs:

* :class:`LWPRHand` learns x = FK(q) (thesis §3.1.1; q normalised by the joint spans) and gives
  the Jacobian as the derivative of the learnt model;
* :class:`XCSFHand` learns ν = J(q) q̇ (Eq. 3.1; condition q within the limits, as chapter 5's
  XCSF), whose classifiers' linear models are the Jacobian (Eq. 3.2-3.5);
* :class:`SSGPRHand` learns x = FK(q) with random Fourier features (the incremental SSGPR of
  chapters 4 and 6), whose Jacobian is the derivative of its predictive mean;
* :class:`ComposedHand`, the structured learner of §7.2.2's future work ("learning local models
  of sub-parts of systems and ... how these smaller models are coupled"): one LWPR model per
  sub-chain, composed by the chain rule. It needs one measurement more, the pose of the arm's
  base frame (the shoulder: on a robot, a marker on the chest seen by a camera, or the torso's
  encoders through a model of the torso), which every model is given and the others ignore.
"""

from __future__ import annotations

from typing import Any, Protocol

import numpy as np

Base = tuple[np.ndarray, np.ndarray]
"""The measured pose of a hand's arm base frame at each sample: positions (t, 3), rotations
(t, 3, 3), in ``root_link``."""


class HandModel(Protocol):
    def learn(self, Q: np.ndarray, Qd: np.ndarray, X: np.ndarray, V: np.ndarray,
              base: Base) -> None:
        """Learn the samples (rows) in order: joint angles and velocities, the hand's position
        and velocity, its arm's base frame pose."""

    def jacobian(self, q: np.ndarray) -> np.ndarray:
        """The 3 × k Jacobian at the k joint angles ``q``."""

    @property
    def size(self) -> int:
        """The model's size: receptive fields (summed over outputs) or classifiers."""


class LWPRHand:
    """LWPR learning the hand's position (3 outputs) from its k joints."""

    def __init__(self, lower: np.ndarray, upper: np.ndarray, params: dict[str, Any]) -> None:
        from redlearn.learners.lwpr import LWPR

        self.model = LWPR(len(lower), 3, norm_in=list(np.asarray(upper) - np.asarray(lower)),
                          **params)

    def learn(self, Q: np.ndarray, Qd: np.ndarray, X: np.ndarray, V: np.ndarray,
              base: Base) -> None:
        self.model.partial_fit(Q, X)

    def jacobian(self, q: np.ndarray) -> np.ndarray:
        return self.model.predict_J(q)[1]

    @property
    def size(self) -> int:
        return int(sum(self.model.n_rfs))


class XCSFHand:
    """XCSF learning the hand's velocity ν = J(q) q̇ (condition: q within the joint limits)."""

    def __init__(self, lower: np.ndarray, upper: np.ndarray, params: dict[str, Any],
                 seed: int) -> None:
        from redlearn.learners.xcsf import XCSF

        self.lower, self.upper = np.asarray(lower, float), np.asarray(upper, float)
        k = len(self.lower)
        self.model = XCSF(k, k, 3, seed=int(seed), z_low=self.lower, z_high=self.upper,
                          **params)

    def learn(self, Q: np.ndarray, Qd: np.ndarray, X: np.ndarray, V: np.ndarray,
              base: Base) -> None:
        self.model.partial_fit(np.clip(Q, self.lower, self.upper), Qd, V)

    def jacobian(self, q: np.ndarray) -> np.ndarray:
        return self.model.predict_J(np.clip(q, self.lower, self.upper))

    @property
    def size(self) -> int:
        return int(self.model.n_macro)


class SSGPRHand(LWPRHand):
    """SSGPR (the random-feature GP of chapters 4 and 6) learning the hand's position (3
    outputs) from its k joints, each entering as (sin q, cos q); its Jacobian is the derivative
    of the predictive mean through the features (it learns and answers as :class:`LWPRHand`)."""

    def __init__(self, lower: np.ndarray, upper: np.ndarray, params: dict[str, Any],
                 seed: int) -> None:
        from redlearn.learners.ssgpr import SSGPR

        k = len(lower)
        self.model = SSGPR(k, 3, encoding="sincos", angle_dims=list(range(k)), seed=int(seed),
                           **params)

    @property
    def size(self) -> int:
        """Its random features (the model is their 3 output weights each)."""
        return int(self.model.n_features)


def polar_rotation_jacobian(r: np.ndarray, dr: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The polar factor R of a 3×3 matrix ``r`` (the nearest rotation: r = R S, S symmetric;
    det R = +1) and the angular Jacobian of R, 3 × k, given ``dr`` (9 × k, the derivatives of
    r's row-major entries): ω_i = R (tr(S) I − S)⁻¹ axial(Rᵀ ∂r_i − ∂r_iᵀ R), from
    Rᵀ dr − drᵀ R = Ω S + S Ω, Ω = Rᵀ dR = [w]×, and [w]× S + S [w]× = [(tr(S) I − S) w]×
    (a pseudo-inverse where tr(S) I − S is singular, e.g. r = 0 before any learning)."""
    U, sv, Vt = np.linalg.svd(r)
    D = np.diag([1.0, 1.0, np.sign(np.linalg.det(U @ Vt))])
    R = U @ D @ Vt
    S = Vt.T @ D @ np.diag(sv) @ Vt
    # pseudo-inverse: a model that has learnt nothing predicts r = 0, hence S = 0 and no
    # rotation to differentiate (the angular Jacobian is then 0)
    Minv = np.linalg.pinv(np.trace(S) * np.eye(3) - S)
    J = np.empty((3, dr.shape[1]))
    for i in range(dr.shape[1]):
        d = dr[:, i].reshape(3, 3)
        X = R.T @ d - d.T @ R
        J[:, i] = R @ Minv @ np.array([X[2, 1], X[0, 2], X[1, 0]])
    return R, J


class ComposedHand:
    """A model per sub-chain, composed (:mod:`redlearn.control.composition`): the torso's gives
    the arm base frame's position p_B and rotation R_B (its 9 entries) from the ``n_torso``
    torso joints, the arm's the hand in that frame, a = R_Bᵀ (x − p_B), from the arm's joints.
    Each sub-model answers ``predict_J(x) -> (value, Jacobian)`` (LWPR's, :meth:`lwpr`). The
    learnt matrix r̂ is not exactly a rotation: R_B is its polar factor (the nearest rotation,
    r̂ = R_B S with S symmetric), and the torso's angular Jacobian is that factor's derivative:
    column i is ω_i = R_B (tr(S) I − S)⁻¹ axial(R_Bᵀ ∂r̂/∂q_i − (∂r̂/∂q_i)ᵀ R_B), which is the
    exact angular velocity when r̂ is a rotation. Without a torso (the base fixed) the base
    pose is the last one measured. For a direction (the gaze's axis, d = R_B d_B) the arm's
    model learns d_B = R_Bᵀ d and there is no base position: the torso's block is
    −[R_B d_B]× J_ω,B."""

    def __init__(self, n_torso: int, arm, base_position=None, base_rotation=None,
                 direction: bool = False) -> None:
        self.n_torso, self.arm = int(n_torso), arm
        self.base_position, self.base_rotation = base_position, base_rotation
        self.direction = bool(direction)
        self._fixed: Base | None = None

    @classmethod
    def lwpr(cls, n_torso: int, lower: np.ndarray, upper: np.ndarray,
             params: dict[str, Any], direction: bool = False) -> ComposedHand:
        """The sub-models learnt by LWPR; ``direction``: the task is a direction (the gaze:
        d = R_B d_B, no base position to learn), not a point."""
        from redlearn.learners.lwpr import LWPR

        span = list(np.asarray(upper, float) - np.asarray(lower, float))
        nt = int(n_torso)
        arm = LWPR(len(span) - nt, 3, norm_in=span[nt:], **params)
        if not nt:
            return cls(0, arm, direction=direction)
        position = None if direction else LWPR(nt, 3, norm_in=span[:nt], **params)
        return cls(nt, arm, position, LWPR(nt, 9, norm_in=span[:nt], **params), direction)

    def learn(self, Q: np.ndarray, Qd: np.ndarray, X: np.ndarray, V: np.ndarray,
              base: Base) -> None:
        P, R = (np.asarray(v, dtype=float) for v in base)
        # R_Bᵀ (x − p_B) for a point, R_Bᵀ d for a direction
        A = np.einsum("tji,tj->ti", R, X if self.direction else X - P)
        nt = self.n_torso
        self.arm.partial_fit(Q[:, nt:], A)
        if nt:
            if not self.direction:
                self.base_position.partial_fit(Q[:, :nt], P)
            self.base_rotation.partial_fit(Q[:, :nt], R.reshape(len(R), 9))
        else:
            self._fixed = (P[-1], R[-1])

    def jacobian(self, q: np.ndarray) -> np.ndarray:
        from redlearn.control.composition import compose_position_jacobian

        nt = self.n_torso
        a, Ja = self.arm.predict_J(q[nt:])
        if not nt:
            if self._fixed is None:
                return np.zeros((3, len(q)))
            return self._fixed[1] @ Ja
        # a direction does not move with the base's origin: no linear part
        Jp = np.zeros((3, nt)) if self.direction else self.base_position.predict_J(q[:nt])[1]
        r, Jr = self.base_rotation.predict_J(q[:nt])
        R, Jw = polar_rotation_jacobian(np.asarray(r).reshape(3, 3), np.asarray(Jr))
        Jb, Jc = compose_position_jacobian(R, np.vstack([Jp, Jw]), a, Ja)
        return np.hstack([Jb, Jc])

    @property
    def size(self) -> int:
        models = [self.arm, self.base_position, self.base_rotation]
        return int(sum(sum(m.n_rfs) for m in models if m is not None))


LEARNERS = ("lwpr", "xcsf", "lwpr_composed", "ssgpr")


def make_hand_model(learner: str, lower: np.ndarray, upper: np.ndarray,
                    params: dict[str, Any], seed: int, n_torso: int = 0,
                    direction: bool = False) -> HandModel:
    """A task's model of ``learner`` (:data:`LEARNERS`) for joints of these limits (the first
    ``n_torso`` of them the torso's: the composed model splits there); ``direction``: the task
    is the gaze's direction, not a hand's position (only the composed model differs)."""
    if learner == "lwpr":
        return LWPRHand(lower, upper, params)
    if learner == "xcsf":
        return XCSFHand(lower, upper, params, seed)
    if learner == "ssgpr":
        return SSGPRHand(lower, upper, params, seed)
    if learner == "lwpr_composed":
        return ComposedHand.lwpr(n_torso, lower, upper, params, direction)
    raise ValueError(f"unknown learner {learner!r}; expected one of {LEARNERS}")
