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
def _delayed_reference(cmd, queue, head, q_ref, q_seen, e_max, sim_dt, cmd_d, err) -> None:
    """The command q̇* enters the latency ring ``queue`` (one row per substep of delay,
    ``head[0]`` the oldest) and the oldest, q̇*_d, leaves it; then q_ref ← q_ref + q̇*_d sim_dt
    with |q_ref − q̂| ≤ e_max (anti-windup). Writes q̇*_d and q_ref − q̂."""
    L = queue.shape[0]
    h = head[0]
    for i in range(cmd.shape[0]):
        if L > 0:
            cmd_d[i] = queue[h, i]
            queue[h, i] = cmd[i]
        else:
            cmd_d[i] = cmd[i]
        e = q_ref[i] + cmd_d[i] * sim_dt - q_seen[i]
        if e > e_max:
            e = e_max
        elif e < -e_max:
            e = -e_max
        q_ref[i] = q_seen[i] + e
        err[i] = e
    if L > 0:
        head[0] = (h + 1) % L


@njit(cache=True)
def velocity_pid(q_true, cmd, queue, head, enc, enc_head, q_ref, kv, ki, e_max, tau_max,
                 resolution, sim_dt, q_seen, qd_seen, tau) -> int:
    """``robot``, one substep: the encoders read q_true (:func:`_read_encoders`), the delayed
    command q̇*_d moves q_ref (:func:`_delayed_reference`), and
    τ = sat(K_v (q̇*_d − q̂̇) + K_i (q_ref − q̂), ±τ_max) (K_i (q_ref − q̂) is the integral term
    of the velocity error). Writes what the loop sees (q̂, q̂̇) and τ; returns 1 if a torque
    hit its limit, else 0."""
    n = q_true.shape[0]
    cmd_d, err = np.empty(n), np.empty(n)
    _read_encoders(q_true, enc, enc_head, resolution, sim_dt, q_seen, qd_seen)
    _delayed_reference(cmd, queue, head, q_ref, q_seen, e_max, sim_dt, cmd_d, err)
    sat = 0
    for i in range(n):
        t = kv[i] * (cmd_d[i] - qd_seen[i]) + ki[i] * err[i]
        if t > tau_max[i]:
            t = tau_max[i]
            sat = 1
        elif t < -tau_max[i]:
            t = -tau_max[i]
            sat = 1
        tau[i] = t
    return sat


@njit(cache=True)
def velocity_servo(q_true, cmd, queue, head, enc, enc_head, q_ref, k_pos, e_max, resolution,
                   sim_dt, q_seen, qd_seen, target) -> None:
    """``robot`` of the upper body, one substep: the encoders and the command's latency as
    :func:`velocity_pid`'s, then the velocity the joint's motor is asked for,
    q̇*_d + K_pos (q_ref − q̂) (the motor, a stiff velocity servo with a limited torque, is the
    simulator's: PyBullet's implicit velocity motor). Writes what the loop sees (q̂, q̂̇) and
    the target velocities."""
    n = q_true.shape[0]
    cmd_d, err = np.empty(n), np.empty(n)
    _read_encoders(q_true, enc, enc_head, resolution, sim_dt, q_seen, qd_seen)
    _delayed_reference(cmd, queue, head, q_ref, q_seen, e_max, sim_dt, cmd_d, err)
    for i in range(n):
        target[i] = cmd_d[i] + k_pos[i] * err[i]
