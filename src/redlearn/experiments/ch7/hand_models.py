"""The learnt models of a hand (issue 28 §3): what a learner sees and the Jacobian it gives.

Every model learns from the same measurements of its hand, as a robot would have them: the
angles q of the joints that move the hand (the torso's and the arm's), their velocities q̇, the
hand's position x and velocity ν. Each uses what its method needs:

* :class:`LWPRHand` learns x = FK(q) (thesis §3.1.1; q normalised by the joint spans) and gives
  the Jacobian as the derivative of the learnt model;
* :class:`XCSFHand` learns ν = J(q) q̇ (Eq. 3.1; condition q within the limits, as chapter 5's
  XCSF), whose classifiers' linear models are the Jacobian (Eq. 3.2-3.5).
"""

from __future__ import annotations

from typing import Any, Protocol

import numpy as np


class HandModel(Protocol):
    def learn(self, Q: np.ndarray, Qd: np.ndarray, X: np.ndarray, V: np.ndarray) -> None:
        """Learn the samples (rows) in order: joint angles and velocities, the hand's position
        and velocity."""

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

    def learn(self, Q: np.ndarray, Qd: np.ndarray, X: np.ndarray, V: np.ndarray) -> None:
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

    def learn(self, Q: np.ndarray, Qd: np.ndarray, X: np.ndarray, V: np.ndarray) -> None:
        self.model.partial_fit(np.clip(Q, self.lower, self.upper), Qd, V)

    def jacobian(self, q: np.ndarray) -> np.ndarray:
        return self.model.predict_J(np.clip(q, self.lower, self.upper))

    @property
    def size(self) -> int:
        return int(self.model.n_macro)


LEARNERS = ("lwpr", "xcsf")


def make_hand_model(learner: str, lower: np.ndarray, upper: np.ndarray,
                    params: dict[str, Any], seed: int) -> HandModel:
    """A hand model of ``learner`` (:data:`LEARNERS`) for joints of these limits."""
    if learner == "lwpr":
        return LWPRHand(lower, upper, params)
    if learner == "xcsf":
        return XCSFHand(lower, upper, params, seed)
    raise ValueError(f"unknown learner {learner!r}; expected one of {LEARNERS}")
