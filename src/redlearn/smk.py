"""Helpers for the thin Snakemake scripts of workflow/scripts/."""

from __future__ import annotations

import contextlib
import traceback
from collections.abc import Iterator
from typing import TextIO

from redlearn.blas import check_cores


@contextlib.contextmanager
def logged(path: str) -> Iterator[TextIO]:
    """Send stdout and stderr to the rule's log file, and write the traceback of any error
    there too before re-raising it (so a failing job's log says why)."""
    with open(path, "w") as log, contextlib.redirect_stdout(log), contextlib.redirect_stderr(log):
        try:
            yield log
        except BaseException:
            traceback.print_exc(file=log)
            log.flush()
            raise
        # the kernels the job's SVDs ran with (a warning if not the pinned ones, redlearn.blas)
        print(f"OpenBLAS kernels: {check_cores() or 'none loaded'}")


def write_run_metrics(path: str, chapter: int, case: str, model: str, seed: int,
                      metrics: dict) -> None:
    """Write a per-run metrics file (the format of :mod:`redlearn.aggregate`): a value the run
    could not measure (NaN) becomes null, kept as NaN by the aggregation, never dropped; then
    print each metric to the log."""
    import json
    import math

    out = {k: {**m, "value": None if isinstance(m["value"], float) and math.isnan(m["value"])
               else m["value"]} for k, m in metrics.items()}
    with open(path, "w") as fh:
        json.dump({"chapter": chapter, "case": case, "model": model, "seed": int(seed),
                   "metrics": out}, fh, indent=2)
    for key, m in out.items():
        print(key, m["value"])
