"""Which LWPR settings give Fig 6.1's 2,300 receptive fields and NMAE 0.4 (issue 26 §1)?

A measurement, not a benchmark of speed: Fig 6.1's protocol (i.i.d. random states, Table 6.1
as printed, 30,000 samples, the NMAE of τ̂1 by the thesis's formula on 1,000 held-out states)
with one setting changed at a time: init_D, norm_out, add_threshold (how soon a receptive
field adds a PLS projection), one model of three outputs or three models of one. Each row is
the mean over the seeds of the final checkpoint; ``nmae_mean_tau1`` is the same error divided
by the mean |τ1| instead of the largest predicted |τ̂1| (the other reading of the formula).

    .venv/bin/python bench/probe_ch6_fig61.py [--samples 30000] [--seeds 0 1]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from redlearn.experiments.ch6.inverse_dynamics import id_params, nmae, trial_states
from redlearn.experiments.common.learners import make_lwpr
from redlearn.robots import analytic_arm

ROOT = Path(__file__).resolve().parents[1]


def settings(table61: dict) -> dict[str, dict]:
    """The settings probed: name -> LWPR parameters over Table 6.1 (``per_output``: three
    one-output models)."""
    out: dict[str, dict] = {"as printed": {}}
    for d in (0.2, 0.3, 0.4, 0.5):
        out[f"init_D {d}"] = {"init_D": d}
    out["norm_out max|τ|"] = {"norm_out": "max"}
    out["norm_out 10"] = {"norm_out": 10.0}
    for a in (0.1, 0.9, 0.99):
        out[f"add_threshold {a}"] = {"add_threshold": a}
    out["three one-output models"] = {"per_output": True}
    return out


def run(table61: dict, change: dict, X, T, Xt, Tt) -> dict[str, float]:
    dof = T.shape[1]
    change = dict(change)
    per_output = change.pop("per_output", False)
    if change.get("norm_out") == "max":
        change["norm_out"] = np.max(np.abs(T), axis=0)
    params = id_params({**table61, **change}, dof)
    if per_output:
        norm_out = np.broadcast_to(np.asarray(params.pop("norm_out", 1.0), float), (dof,))
        preds, rfs = [], []
        for j in range(dof):
            m = make_lwpr({**params, "norm_out": float(norm_out[j])}, n_in=3 * dof, n_out=1)
            m.partial_fit(X, T[:, j:j + 1])
            preds.append(m.predict(Xt)[:, 0])
            rfs.append(int(m.n_rfs[0]))
        pred = np.stack(preds, axis=1)
    else:
        m = make_lwpr(params, n_in=3 * dof, n_out=dof)
        m.partial_fit(X, T)
        pred = m.predict(Xt)
        rfs = [int(r) for r in m.n_rfs]
    err = nmae(pred, Tt)
    rel = np.mean(np.abs(pred - Tt), axis=0) / np.mean(np.abs(Tt), axis=0)
    return {"rfs_max": max(rfs), "nmae_tau1": float(err[0]), "nmae_mean_tau1": float(rel[0]),
            "nmse_tau1": float(np.mean((pred[:, 0] - Tt[:, 0]) ** 2) / np.var(Tt[:, 0]))}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--samples", type=int, default=30000)
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1])
    args = ap.parse_args()
    cfg = yaml.safe_load((ROOT / "workflow/config/full.yaml").read_text("utf-8"))
    boot = cfg["ch6"]["id_bootstrap"]
    arm = analytic_arm(cfg["robot"])
    rows = []
    for seed in args.seeds:
        (X, T), (Xt, Tt) = trial_states(arm, seed, args.samples, boot["n_test"],
                                        boot["qd_max"], boot["qdd_max"])
        for name, change in settings(boot["params"]).items():
            rows.append({"setting": name, "seed": seed,
                         **run(boot["params"], change, X, T, Xt, Tt)})
            print(f"seed {seed} {name:26s} " + " ".join(
                f"{k} {v:.4g}" for k, v in rows[-1].items() if k not in ("setting", "seed")),
                flush=True)
    table = pd.DataFrame(rows).drop(columns="seed").groupby("setting", sort=False).mean()
    print(f"\nFig 6.1 settings, {args.samples} samples, mean over seeds {args.seeds}"
          " (thesis: 2,300 fields, NMAE 0.4):")
    print(table.to_string(float_format=lambda v: f"{v:.4g}"))


if __name__ == "__main__":
    main()
