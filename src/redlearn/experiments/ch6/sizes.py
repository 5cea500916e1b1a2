"""§6.3: the sizes and accuracies the chapter 6 models actually reach.

The thesis compares "3 × 2300 receptive fields" of its LWPR inverse dynamics with the "1000
classifiers" of XCSF. This table puts the sizes and errors measured by the chapter 6 stages
side by side (mean ± std over their seeds), each with the thesis's figure where it gives one.
"""

from __future__ import annotations

import math
from typing import Any

import pandas as pd

#: (model, stage, size metric, size unit, accuracy metric, accuracy label, thesis size, thesis
#: accuracy)
ROWS = (
    ("LWPR ID, 3 DOF", "Fig 6.1, 30,000 random states",
     "ch6.id_bootstrap.lwpr.rfs_per_output_final", "receptive fields per output (3 outputs)",
     "ch6.id_bootstrap.lwpr.nmae_tau1_final", "NMAE of τ1 (thesis formula)", "2300", "≈ 0.4"),
    ("XCSF ID, 3 DOF", "Fig 6.5, 50,000 steps of random reaching",
     "ch6.xcsf_id.xcsf.macro_final", "macro-classifiers (1,000 micro at most)",
     "ch6.xcsf_id.xcsf.mae_tau1_final", "online MAE of τ1 (N·m)", "1000 (micro)", "curve only"),
    ("LWPR ID, 2 DOF, w_prune 0.9", "Fig 6.7, after the random bootstrap",
     "ch6.perturb.lwpr.size_bootstrap_rfs_max", "receptive fields per output (largest)",
     None, "", "—", "—"),
    ("LWPR ID, 2 DOF, w_prune 0.9", "Fig 6.7-6.8, after the run",
     "ch6.perturb.lwpr.size_final_rfs_max", "receptive fields per output (largest)",
     "ch6.perturb.lwpr.on_dev_fifth", "vertical deviation of the 5th reach (m)", "—", "straight"),
    ("XCSF ID, 2 DOF", "Fig 6.7-6.8, after the run",
     "ch6.perturb.xcsf.size_final_macro", "macro-classifiers",
     "ch6.perturb.xcsf.on_dev_fifth", "vertical deviation of the 5th reach (m)", "—", "—"),
    ("LWPR ID on the task's region, 2 DOF", "Fig 6.7, after the bootstrap",
     "ch6.perturb.lwpr_task.size_bootstrap_rfs_max", "receptive fields per output (largest)",
     None, "", "—", "—"),
    ("LWPR ID on the task's region, 2 DOF", "Fig 6.7-6.8, after the run",
     "ch6.perturb.lwpr_task.size_final_rfs_max", "receptive fields per output (largest)",
     "ch6.perturb.lwpr_task.on_dev_fifth", "vertical deviation of the 5th reach (m)", "—",
     "straight"),
)


def _fmt(entry: dict[str, Any] | None) -> str:
    if entry is None:
        return "not run"
    mean, std, n = entry.get("mean"), entry.get("std"), entry.get("n")
    if mean is None or (isinstance(mean, float) and math.isnan(mean)):
        return f"not measurable (n={n})"
    return f"{mean:.4g} ± {std:.2g} (n={n})"


def size_table(summary: dict[str, dict[str, Any]]) -> pd.DataFrame:
    """One row per model and stage: measured size and accuracy beside the thesis's."""
    rows = []
    for model, stage, size_id, size_unit, acc_id, acc_label, th_size, th_acc in ROWS:
        rows.append({
            "model": model, "stage": stage, "size": _fmt(summary.get(size_id)),
            "size_unit": size_unit, "thesis_size": th_size,
            "accuracy": _fmt(summary.get(acc_id)) if acc_id else "—",
            "accuracy_measure": acc_label or "—", "thesis_accuracy": th_acc,
        })
    return pd.DataFrame(rows)


def size_markdown(table: pd.DataFrame) -> str:
    cols = ["model", "stage", "size", "size_unit", "thesis_size", "accuracy",
            "accuracy_measure", "thesis_accuracy"]
    lines = ["# §6.3: model sizes and accuracies", "",
             "| " + " | ".join(cols) + " |", "|" + " --- |" * len(cols)]
    for _, r in table.iterrows():
        lines.append("| " + " | ".join(str(r[c]) for c in cols) + " |")
    return "\n".join(lines) + "\n"


def size_metrics(summary: dict[str, dict[str, Any]], n_outputs: int
                 ) -> dict[str, dict[str, Any]]:
    """§6.3's comparison as one number: the LWPR inverse dynamics' receptive fields over all
    its outputs (``n_outputs`` × the per-output count of Fig 6.1, mean over trials) over the
    XCSF inverse dynamics' macro-classifiers (Fig 6.5, mean over runs). The thesis: 3 × 2300
    against 1000, 6.9."""
    lwpr = summary.get("ch6.id_bootstrap.lwpr.rfs_per_output_final", {}).get("mean", math.nan)
    xcsf = summary.get("ch6.xcsf_id.xcsf.macro_final", {}).get("mean", math.nan)
    ratio = n_outputs * lwpr / xcsf if xcsf and math.isfinite(xcsf) else math.nan
    return {
        "ch6.sizes.lwpr.rfs_total": {"value": float(n_outputs * lwpr), "unit": "1"},
        "ch6.sizes.lwpr.over_xcsf_classifiers": {"value": float(ratio), "unit": "1"},
    }
