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
