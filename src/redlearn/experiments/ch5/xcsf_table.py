"""LWPR against XCSF on iCub (:mod:`.xcsf`): the comparison table from the runs' metrics."""

from __future__ import annotations

import pandas as pd


def comparison_table(runs: pd.DataFrame) -> pd.DataFrame:
    """LWPR against XCSF on iCub (simulator): per model, the bootstrap's velocity NMSE, size and
    learning time of both points, and the experiments' scores (mean ± std over seeds). ``runs``
    is the long table of :func:`redlearn.aggregate.runs_table`."""
    keys = {
        "fingertip velocity NMSE": ("init_fingertip", "vel_nmse"),
        "elbow velocity NMSE": ("init_elbow", "vel_nmse"),
        "fingertip size (RFs per output / macro-classifiers)": ("init_fingertip", None),
        "elbow size": ("init_elbow", None),
        "fingertip learning time (s)": ("init_fingertip", "train_s"),
        "Fig 5.2 task-1 error at the end (m)": ("tasks_simulator", "task1_err_final"),
        "numpad keys pressed": ("numpad_simulator", "keys_pressed"),
        "numpad largest deviation (m)": ("numpad_simulator", "segment_deviation_max"),
        "circle roundness": ("circle_simulator", "roundness"),
        "circle largest depth (m)": ("circle_simulator", "depth_err_max"),
    }
    rows = []
    for model in sorted(set(runs.model)):
        row = {"model": model}
        for label, (case, metric) in keys.items():
            if metric is None:
                metric = "n_macro" if model == "xcsf" else "n_rfs"
            sel = runs[(runs.case == case) & (runs.model == model)
                       & runs.metric_id.str.endswith("." + metric)].value
            row[label] = (f"{sel.mean():.4g} ± {sel.std(ddof=1) if len(sel) > 1 else 0:.2g}"
                          if len(sel) else "")
        rows.append(row)
    return pd.DataFrame(rows).set_index("model").T
