"""The joint-level controllers of the two iCub backends (§5.3), one compiled call per physics
substep (the substep loop runs at 1 kHz: numpy calls on 4-vectors would cost more than the
physics). See :mod:`redlearn.sim.icub_backend` for what each emulates.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from redlearn import numba_cache  # noqa: F401  (grouped cache stamp, first)


@njit(cache=True)
def torque_pid(q, qd, cmd, q_ref, integral, kp, kd, ki, g, sim_dt, tau) -> None:
    """``simulator``: τ = g(q) + K_p (q_ref − q) + K_d (q̇* − q̇) + K_i ∫(q_ref − q), with
    q_ref ← q_ref + q̇* sim_dt (the commanded velocity integrated); updates q_ref and the
    integral in place, writes τ."""
    for i in range(q.shape[0]):
        q_ref[i] += cmd[i] * sim_dt
        e = q_ref[i] - q[i]
        integral[i] += e * sim_dt
        tau[i] = g[i] + kp[i] * e + kd[i] * (cmd[i] - qd[i]) + ki[i] * integral[i]


@njit(cache=True)
def _read_encoders(q_true, enc, enc_head, resolution, sim_dt, q_seen, qd_seen) -> None:
    """The encoders read q_true (quantised to ``resolution`` rad) into the ring ``enc``
    (window + 1 rows, ``enc_head[0]`` the next to write); writes q̂ and the velocity estimate
    q̂̇, the difference over the window."""
    n = q_true.shape[0]
    w = enc.shape[0]
    k = enc_head[0]
    for i in range(n):
        enc[k, i] = np.round(q_true[i] / resolution) * resolution
    oldest = (k + 1) % w
    enc_head[0] = oldest
    span = sim_dt * (w - 1)
    for i in range(n):
        q_seen[i] = enc[k, i]
        qd_seen[i] = (enc[k, i] - enc[oldest, i]) / span


@njit(cache=True)
def _delayed_reference(i, cmd, queue, h, q_ref, q_seen, e_max, sim_dt):
    """Joint i's command q̇*_i enters the latency ring ``queue`` (one row per substep of delay,
    row ``h`` the oldest) and the oldest, q̇*_d, leaves it; then q_ref ← q_ref + q̇*_d sim_dt
    with |q_ref − q̂| ≤ e_max (anti-windup). Returns (q̇*_d, q_ref − q̂); the caller moves the
    ring on (:func:`_advance`) once every joint has been through."""
    if queue.shape[0] > 0:
        cmd_d = queue[h, i]
        queue[h, i] = cmd[i]
    else:
        cmd_d = cmd[i]
    e = q_ref[i] + cmd_d * sim_dt - q_seen[i]
    if e > e_max:
        e = e_max
    elif e < -e_max:
        e = -e_max
    q_ref[i] = q_seen[i] + e
    return cmd_d, e


@njit(cache=True)
def _advance(head, queue) -> None:
    """The latency ring's oldest row moves on by one substep."""
    if queue.shape[0] > 0:
        head[0] = (head[0] + 1) % queue.shape[0]


@njit(cache=True)
def velocity_pid(q_true, cmd, queue, head, enc, enc_head, q_ref, kv, ki, e_max, tau_max,
                 resolution, sim_dt, q_seen, qd_seen, tau) -> int:
    """``robot``, one substep: the encoders read q_true (:func:`_read_encoders`), the delayed
    command q̇*_d moves q_ref (:func:`_delayed_reference`), and
    τ = sat(K_v (q̇*_d − q̂̇) + K_i (q_ref − q̂), ±τ_max) (K_i (q_ref − q̂) is the integral term
    of the velocity error). Writes what the loop sees (q̂, q̂̇) and τ; returns 1 if a torque
    hit its limit, else 0."""
    _read_encoders(q_true, enc, enc_head, resolution, sim_dt, q_seen, qd_seen)
    h = head[0]
    sat = 0
    for i in range(q_true.shape[0]):
        cmd_d, e = _delayed_reference(i, cmd, queue, h, q_ref, q_seen, e_max, sim_dt)
        t = kv[i] * (cmd_d - qd_seen[i]) + ki[i] * e
        if t > tau_max[i]:
            t = tau_max[i]
            sat = 1
        elif t < -tau_max[i]:
            t = -tau_max[i]
            sat = 1
        tau[i] = t
    _advance(head, queue)
    return sat


@njit(cache=True)
def velocity_servo(q_true, cmd, queue, head, enc, enc_head, q_ref, k_pos, e_max, resolution,
                   sim_dt, q_seen, qd_seen, target) -> None:
    """``robot`` of the upper body, one substep: the encoders and the command's latency as
    :func:`velocity_pid`'s, then the velocity the joint's motor is asked for,
    q̇*_d + K_pos (q_ref − q̂) (the motor, a stiff velocity servo with a limited torque, is the
    simulator's: PyBullet's implicit velocity motor). Writes what the loop sees (q̂, q̂̇) and
    the target velocities."""
    _read_encoders(q_true, enc, enc_head, resolution, sim_dt, q_seen, qd_seen)
    h = head[0]
    for i in range(q_true.shape[0]):
        cmd_d, e = _delayed_reference(i, cmd, queue, h, q_ref, q_seen, e_max, sim_dt)
        target[i] = cmd_d + k_pos[i] * e
    _advance(head, queue)
