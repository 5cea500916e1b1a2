"""Helpers for the thin Snakemake scripts of workflow/scripts/."""

from __future__ import annotations

import contextlib
import traceback
from collections.abc import Iterable, Iterator
from typing import TextIO

from redlearn.atomic import NO_SPACE, DiskFullError, disk_full, write_parquet, write_text
from redlearn.blas import check_cores
from redlearn.integrity import forget, record, regenerate_hint

__all__ = ["logged", "write_parquet", "write_run_metrics"]


@contextlib.contextmanager
def logged(path: str, outputs: Iterable[str] = ()) -> Iterator[TextIO]:
    """Send stdout and stderr to the rule's log file, and write the traceback of any error
    there too before re-raising it (so a failing job's log says why). When the job succeeds,
    record the checksums of its ``outputs`` under ``data/`` and ``models/``
    (:mod:`redlearn.integrity`); an error naming such a file says how to regenerate it."""
    outputs = list(outputs)
    forget(outputs)
    log = open(path, "w")  # noqa: SIM115 - closed below, whatever the job's error
    done = False
    try:
        with contextlib.redirect_stdout(log), contextlib.redirect_stderr(log):
            try:
                yield log
            except ValueError as exc:
                _print_traceback(log)
                hint = regenerate_hint(str(exc))
                if hint is None:
                    raise
                _say(log, hint)
                try:
                    explained = type(exc)(f"{exc}\n{hint}")
                except TypeError:  # a subclass with another constructor
                    explained = ValueError(f"{exc}\n{hint}")
                raise explained from exc
            except OSError as exc:
                _print_traceback(log)
                if exc.errno not in NO_SPACE or isinstance(exc, DiskFullError):
                    raise
                # a write outside redlearn.atomic's helpers (a figure, a table): say so plainly
                raise disk_full(
                    exc, f"this job's write to {exc.filename or 'one of its outputs'}",
                    ". Free some space and rerun the same command (Snakemake removes a failed "
                    "job's outputs)", exc.filename) from exc
            except BaseException:
                _print_traceback(log)
                raise
            # the kernels the job's SVDs ran with (a warning if not the pinned ones,
            # redlearn.blas)
            print(f"OpenBLAS kernels: {check_cores() or 'none loaded'}")
            for side in record(outputs):
                print(f"checksum recorded: {side}")
        done = True
    finally:
        try:
            log.close()
        except OSError as exc:  # the log itself not whole (on a full disk)
            if done and exc.errno in NO_SPACE:
                raise disk_full(exc, f"writing the log {path}", filename=path) from exc
            if done:
                raise
            # else the job's own error, already propagating, is the one to see


def _say(log: TextIO, text: str) -> None:
    """``text`` to the log, if the log can still be written."""
    try:
        print(text, file=log)
    except OSError:
        pass


def _print_traceback(log: TextIO) -> None:
    """The traceback of the error being handled, to the log (not at all if the log cannot be
    written, e.g. on a full disk: the error itself still reaches Snakemake)."""
    try:
        traceback.print_exc(file=log)
        log.flush()
    except OSError:
        pass


def write_run_metrics(path: str, chapter: int, case: str, model: str, seed: int,
                      metrics: dict) -> None:
    """Write a per-run metrics file (the format of :mod:`redlearn.aggregate`): a value the run
    could not measure (NaN) becomes null, kept as NaN by the aggregation, never dropped; then
    print each metric to the log."""
    import json
    import math

    out = {k: {**m, "value": None if isinstance(m["value"], float) and math.isnan(m["value"])
               else m["value"]} for k, m in metrics.items()}
    write_text(path, json.dumps({"chapter": chapter, "case": case, "model": model,
                                 "seed": int(seed), "metrics": out}, indent=2))
    for key, m in out.items():
        print(key, m["value"])
