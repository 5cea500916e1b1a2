"""Chapter 5's board (§5.3.1-5.3.2), shared by the chapters that press its numpad or draw its
circle (chapter 5 on iCub's arm, chapter 7 on the bigger bodies): the keys' geometry, the
board's axes, the numpad's goal source and the scores of both experiments.

Board axes, as the thesis draws them: x₀ along the board (root_link's y, to the robot's
right), z₀ up, and the depth y₀ = x − ``plane_x`` (positive off the board, toward the robot).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

from redlearn.control.task_controllers import Reference

#: numpad layout as the robot sees it: key -> (row from the top, column from the left)
KEYPAD = {7: (0, 0), 8: (0, 1), 9: (0, 2), 4: (1, 0), 5: (1, 1), 6: (1, 2),
          1: (2, 0), 2: (2, 1), 3: (2, 2)}


def make_board(board: dict[str, Any], tip_radius: float):
    """The contact surface (:class:`~redlearn.sim.icub_backend.Board`) of chapter 5's ``board``
    section for a fingertip sphere of radius ``tip_radius``: ``plane_x`` is where the sphere's
    centre touches it. (The simulator is imported here: the figures read this module too.)"""
    from redlearn.sim.icub_backend import Board

    return Board(surface_x=float(board["plane_x"]) - tip_radius,
                 centre_yz=tuple(float(v) for v in board["centre_yz"]),
                 size_yz=tuple(float(v) for v in board["size_yz"]),
                 friction=float(board["friction"]))


def key_positions(board: dict[str, Any]) -> dict[int, np.ndarray]:
    """Centre of each key where the fingertip's centre touches it (root_link)."""
    x = float(board["plane_x"])
    cy, cz = (float(v) for v in board["centre_yz"])
    sp = float(board["spacing"])
    return {k: np.array([x, cy + (c - 1) * sp, cz + (1 - r) * sp]) for k, (r, c) in KEYPAD.items()}


def to_board(xi: np.ndarray, board: dict[str, Any]) -> np.ndarray:
    """root_link positions (..., 3) -> board coordinates (x₀, y₀, z₀) (..., 3)."""
    xi = np.asarray(xi, dtype=float)
    return np.stack([xi[..., 1], xi[..., 0] - float(board["plane_x"]), xi[..., 2]], axis=-1)


class KeySequence:
    """Goal source of the numpad: the keys of ``sequence`` in turn; a key is pressed when
    |ξ − key| ≤ ``tol`` along each board axis; after the last key the goal stays on it."""

    def __init__(self, keys: dict[int, np.ndarray], sequence: list[int], tol, board) -> None:
        self.keys = keys
        self.sequence = [int(k) for k in sequence]
        unknown = [k for k in self.sequence if k not in keys]
        if unknown:
            raise ValueError(f"unknown keys {unknown}")
        self.tol = np.asarray(tol, dtype=float)
        self.board = board
        self.index = 0
        self.pressed: list[tuple[float, int]] = []
        self._zero = np.zeros(3)

    def reference(self, xi: np.ndarray, t: float) -> Reference:
        if self.index < len(self.sequence):
            goal = self.keys[self.sequence[self.index]]
            d = np.abs(to_board(xi, self.board) - to_board(goal, self.board))
            if np.all(d <= self.tol):
                self.pressed.append((float(t), self.sequence[self.index]))
                self.index += 1
        k = self.sequence[min(self.index, len(self.sequence) - 1)]
        return Reference(self.keys[k], self._zero, self._zero)


def segment_deviation(ts: pd.DataFrame, pressed: list[tuple[float, int]],
                      board: dict[str, Any]) -> list[float]:
    """For each movement to the next key, the largest distance (board plane) of the fingertip
    the loop saw from the straight line joining where it was when the previous key was pressed
    to the next key's centre (the path an exact P controller follows)."""
    keys = key_positions(board)
    out = []
    t = ts.t.to_numpy()
    P = to_board(ts[["x", "y", "z"]].to_numpy(), board)[:, [0, 2]]
    for (t0, _), (t1, k1) in zip(pressed[:-1], pressed[1:], strict=True):
        sel = (t >= t0) & (t <= t1)
        seg = P[sel]
        if len(seg) < 2:
            out.append(float("nan"))
            continue
        a = seg[0]
        b = to_board(keys[k1], board)[[0, 2]]
        u = (b - a) / np.linalg.norm(b - a)
        d = seg - a
        out.append(float(np.max(np.abs(d[:, 0] * u[1] - d[:, 1] * u[0]))))
    return out


#: units of the circle's scores
CIRCLE_UNITS = {"radius_mean": "m", "roundness": "1", "radius_rms_dev": "m", "plane_err_rms": "m",
                "depth_err_rms": "m", "depth_err_max": "m", "true_depth_rms": "m",
                "contact_force_max": "N"}


def circle_scores(ts: pd.DataFrame, params: dict[str, Any]) -> dict[str, float]:
    """After ``score_after`` s: roundness (std of the drawn radius about the board centre over
    its mean), the in-plane distance to the moving reference (rms), the depth error (rms and
    largest |y₀|), for what the loop saw; the true depth's rms beside (units: CIRCLE_UNITS)."""
    b = params["board"]
    keep = ts.t.to_numpy() >= float(params["score_after"])
    P = to_board(ts[["x", "y", "z"]].to_numpy()[keep], b)
    G = to_board(ts[["goal_x", "goal_y", "goal_z"]].to_numpy()[keep], b)
    T = to_board(ts[["true_x", "true_y", "true_z"]].to_numpy()[keep], b)
    c = np.array([float(b["centre_yz"][0]), float(b["centre_yz"][1])])
    r = np.linalg.norm(P[:, [0, 2]] - c, axis=1)
    return {
        "radius_mean": float(r.mean()),
        "roundness": float(r.std() / r.mean()),
        "radius_rms_dev": float(r.std()),
        "plane_err_rms": float(np.sqrt(np.mean(np.sum((P[:, [0, 2]] - G[:, [0, 2]]) ** 2, 1)))),
        "depth_err_rms": float(np.sqrt(np.mean(P[:, 1] ** 2))),
        "depth_err_max": float(np.max(np.abs(P[:, 1]))),
        "true_depth_rms": float(np.sqrt(np.mean(T[:, 1] ** 2))),
        "contact_force_max": float(ts.contact_force.max()),
    }
