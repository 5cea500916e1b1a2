"""Which runs of the vision stage are compared with which (issue 29): light enough for the
workflow's rule file to import (no numpy, pandas or simulator)."""

from __future__ import annotations

# what a vision run is compared with on the encoders: the same model, or for the vision-refined
# one chapter 5's own loop (its §5.2 model on the encoders)
BASELINE = {"analytic": "encoders-analytic", "lwpr": "encoders-lwpr",
            "lwpr_vision": "encoders-lwpr"}
COMPARED = {"circle": {"true_roundness": "ratio", "true_plane_err_rms": "ratio",
                       "true_depth_err_max": "difference", "contact_force_max": "ratio"},
            "numpad": {"keys_pressed": "difference", "true_keys_pressed": "difference",
                       "true_segment_deviation_max": "ratio", "true_press_error_mean": "ratio",
                       "contact_force_max": "ratio"}}


def compared_runs(runs: list[tuple[str, str, str]]) -> list[tuple[str, str]]:
    """The (config, body) of ``runs`` (experiment, body, config) that a comparison file is
    written for: the vision runs whose baseline (:data:`BASELINE`) runs in some experiment."""
    have = set(runs)
    out = []
    for exp, body, config in runs:
        sensing, model = config.split("-", 1)
        if sensing == "vision" and (exp, body, BASELINE[model]) in have:
            out.append((config, body))
    return list(dict.fromkeys(out))
