"""Chapter 4, §4.3.2-4.3.3 with learnt models: which cause separates a reading of Table 4.1
from the thesis's numbers.

The §4.3 runs with LWPR models differ from the analytic baseline for three reasons that this
module separates, one change at a time from the §4.3 run (``bootstrap_combined`` samples, the
loop closed on the measured position, the models learning during control):

* the bootstrap length: how many random samples the model learnt before control;
* the feedback: the loop closed on the measured ξ or on the model's own ξ̂ (§3.4: with a learnt
  model "the controlled point is perceived at another position");
* learning during control on or off.

Each (reading, case, setting, seed) is one run of :func:`redlearn.experiments.ch4.cases.run_full` or
``run_over``; its metrics are renamed ``ch4.ablation.<model>.<setting>.<case>.<name>``.
:func:`ablation_table` then judges every setting with the criteria of the claims the §4.3 runs
are judged by (Eq. 3.7-3.8 precision bounds, the over-constrained optimum).
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd

from redlearn.claims import Claim

CASES = ("full", "over")


def bootstrap_setting(n: int) -> str:
    """The name of the bootstrap-length setting with ``n`` samples."""
    return f"n{int(n)}"


def settings(ablation: Mapping[str, Any], combined: int) -> dict[str, dict[str, Any]]:
    """Every setting of the ablation: name -> {bootstrap, feedback, learn}.

    ``n<N>`` settings change the bootstrap length only; the variants change feedback and/or
    learning at ``combined`` samples (the §4.3 bootstrap)."""
    out: dict[str, dict[str, Any]] = {}
    for n in ablation["bootstraps"]:
        out[bootstrap_setting(n)] = {"bootstrap": int(n), "feedback": "measured", "learn": True}
    for name, change in ablation["variants"].items():
        if re.fullmatch(r"n\d+", name):
            raise ValueError(f"variant name {name!r} is reserved for bootstrap lengths")
        out[name] = {"bootstrap": int(combined), "feedback": "measured", "learn": True,
                     **dict(change)}
    return out


def rename_metrics(
    metrics: Mapping[str, dict[str, Any]], case: str, model: str, setting: str
) -> dict[str, dict[str, Any]]:
    """``ch4.<case>.<model>.<name>`` -> ``ch4.ablation.<model>.<setting>.<case>.<name>``."""
    pre = f"ch4.{case}.{model}."
    out = {}
    for key, value in metrics.items():
        if not key.startswith(pre):
            raise ValueError(f"metric {key!r} does not start with {pre!r}")
        out[f"ch4.ablation.{model}.{setting}.{case}.{key[len(pre):]}"] = value
    return out


def case_claims(claims: Iterable[Claim]) -> list[tuple[Claim, str, str]]:
    """The claims judged on the §4.3.2-4.3.3 runs of a learnt model: (claim, case, metric
    name within the case)."""
    out = []
    for claim in claims:
        m = re.fullmatch(r"ch4\.(full|over)\.\{model\}\.(.+)", claim.metric)
        if m and claim.criterion is not None and claim.thesis_value is not None:
            out.append((claim, m.group(1), m.group(2)))
    return out


def _verdict(holds: Sequence[bool]) -> str:
    if all(holds):
        return "reproduced"
    return "not_reproduced" if not any(holds) else "partly"


def ablation_table(
    runs: pd.DataFrame, claims: Iterable[Claim], models: Sequence[str],
    setting_defs: Mapping[str, Mapping[str, Any]], labels: Mapping[str, str] | None = None,
) -> pd.DataFrame:
    """One row per (model, setting, claim): the measured value over seeds and the verdict of
    the claim's criterion on those runs.

    ``runs`` is the long table of per-run values (``metric_id``, ``seed``, ``value``)."""
    labels = labels or {}
    by_metric = {str(k): g.sort_values("seed")["value"].to_numpy(float)
                 for k, g in runs.groupby("metric_id")}
    rows = []
    for model in models:
        for setting, spec in setting_defs.items():
            for claim, case, name in case_claims(claims):
                key = f"ch4.ablation.{model}.{setting}.{case}.{name}"
                if key not in by_metric:
                    continue
                values = by_metric[key]
                holds = [claim.criterion.holds(float(v)) for v in values]  # type: ignore[union-attr]
                rows.append({
                    "model": model, "reading": labels.get(model, model), "setting": setting,
                    "bootstrap": int(spec["bootstrap"]), "feedback": spec["feedback"],
                    "learn": bool(spec["learn"]), "claim_id": claim.id, "case": case,
                    "criterion": claim.criterion.formal(claim.unit),  # type: ignore[union-attr]
                    "mean": float(np.mean(values)),
                    "std": float(np.std(values, ddof=1)) if len(values) > 1 else 0.0,
                    "n_runs": len(values), "n_hold": int(sum(holds)),
                    "verdict": _verdict(holds),
                })
    return pd.DataFrame(rows)


def bootstrap_needed(table: pd.DataFrame) -> pd.DataFrame:
    """Per (model, claim): the smallest bootstrap length of the sweep from which the claim is
    reproduced on every seed at that and every longer length (NaN when none)."""
    rows = []
    sweep = table[table.setting.str.fullmatch(r"n\d+")]
    for (model, claim_id), g in sweep.groupby(["model", "claim_id"], sort=False):
        g = g.sort_values("bootstrap")
        ok = (g.verdict == "reproduced").to_numpy()
        need = np.nan
        for i in range(len(g)):
            if ok[i:].all():
                need = float(g.bootstrap.iloc[i])
                break
        rows.append({"model": model, "reading": g.reading.iloc[0], "claim_id": claim_id,
                     "bootstrap_needed": need, "largest_tried": int(g.bootstrap.max())})
    return pd.DataFrame(rows)


def markdown(table: pd.DataFrame, needed: pd.DataFrame) -> str:
    """The ablation as Markdown: one line per (reading, setting), one column per claim, each
    cell ``mean ± std (verdict)``; then the bootstrap each reading needs."""
    if table.empty:
        return "# §4.3.2-4.3.3 ablation\n\nNo runs.\n"
    claims = list(dict.fromkeys(table.claim_id))
    short = {"reproduced": "yes", "partly": "partly", "not_reproduced": "no"}
    lines = ["# §4.3.2-4.3.3 with each reading's models: which setting reproduces which claim",
             "", "Cells: mean ± std over seeds (criterion holds on all / some / none of the "
             "seeds: yes / partly / no).", "",
             "| reading | setting | bootstrap | feedback | learning | "
             + " | ".join(claims) + " |",
             "|---|---|---|---|---|" + "---|" * len(claims)]
    for (reading, setting), g in table.groupby(["reading", "setting"], sort=False):
        first = g.iloc[0]
        cells = []
        for c in claims:
            r = g[g.claim_id == c]
            cells.append("—" if r.empty else
                         f"{r['mean'].iloc[0]:.4g} ± {r['std'].iloc[0]:.2g} "
                         f"({short[r.verdict.iloc[0]]})")
        lines.append(f"| {reading} | {setting} | {first.bootstrap} | {first.feedback} | "
                     f"{'on' if first.learn else 'off'} | " + " | ".join(cells) + " |")
    lines += ["", "Criteria: " + "; ".join(
        f"{c}: {table[table.claim_id == c].criterion.iloc[0]}" for c in claims), ""]
    if not needed.empty:
        lines += ["Smallest bootstrap from which a claim holds on every seed (feedback measured, "
                  "learning on):", "", "| reading | claim | bootstrap needed | largest tried |",
                  "|---|---|---|---|"]
        for r in needed.itertuples(index=False):
            need = "not within the sweep" if np.isnan(r.bootstrap_needed) else \
                f"{int(r.bootstrap_needed)}"
            lines.append(f"| {r.reading} | {r.claim_id} | {need} | {r.largest_tried} |")
        lines.append("")
    return "\n".join(lines)


def fig_ablation(table: pd.DataFrame, precision: float = 0.01):
    """Task-1 error after 1 s against the bootstrap length, per reading, for the fully
    (projection) and over-constrained cases; the feedback and learning variants as markers
    at their bootstrap length; the 0.01 m precision as a line."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels = [("ch4.full.task1_err_after_1s.projection", "§4.3.2 fully constrained, projection"),
              ("ch4.over.task1_err_after_1s", "§4.3.3 over-constrained")]
    fig, axes = plt.subplots(1, 2, figsize=(11.0, 4.2), sharey=True)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    markers = ["s", "^", "D", "v", "P", "X"]
    readings = list(dict.fromkeys(table.reading))
    for ax, (claim_id, title) in zip(axes, panels, strict=True):
        sub = table[table.claim_id == claim_id]
        for k, reading in enumerate(readings):
            c = colours[k % len(colours)]
            r = sub[sub.reading == reading]
            sweep = r[r.setting.str.fullmatch(r"n\d+")].sort_values("bootstrap")
            if not sweep.empty:
                ax.errorbar(sweep.bootstrap, sweep["mean"], yerr=sweep["std"], fmt="-o",
                            color=c, ms=4, capsize=3, label=f"{reading}: bootstrap length")
            variants = r[~r.setting.str.fullmatch(r"n\d+")]
            for j, v in enumerate(variants.itertuples(index=False)):
                ax.errorbar([v.bootstrap * (1.08 + 0.08 * j)], [v.mean], yerr=[v.std],
                            fmt=markers[j % len(markers)], color=c, ms=6, capsize=2,
                            mfc="none", label=f"{reading}: {v.setting}")
        ax.axhline(precision, color="k", ls=":", lw=1, label=f"{precision:g} m (thesis)")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("random bootstrap samples before control")
        ax.set_title(title, fontsize=9)
        ax.grid(alpha=0.3, which="both")
    axes[0].set_ylabel("largest task-1 error after 1 s (m)")
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=7, loc="lower center", ncol=4, frameon=False)
    fig.suptitle("What the learnt-model runs of §4.3.2-4.3.3 need (mean ± std over seeds)",
                 fontsize=10)
    fig.tight_layout(rect=(0, 0.06 + 0.035 * ((len(labels) + 3) // 4), 1, 1))
    return fig
