"""Let Snakemake exit as soon as its last job is done.

Snakemake 9's job-rate limiter (``--max-jobs-per-timespan``) ends every scheduling pass that
had ready jobs with a ``threading.Timer`` that runs another pass one timespan later
(``JobScheduler._schedule_reevalutation``), and every finished job starts one more such chain
while jobs are ready. The timers are not daemon threads, so the interpreter waits for the last
one before it exits. The default profile sets a long timespan (few passes);
:func:`cancel_pending_timers`, called by the Snakefile's ``onsuccess`` and ``onerror``
handlers, cancels Snakemake's timers still waiting once the workflow is over, so the exit does
not wait for them. (Snakemake calls neither handler when an exception escapes its scheduler,
nor with ``--no-hooks``: the exit may then wait up to one timespan.)
"""

from __future__ import annotations

import threading


def _owner(timer: threading.Timer) -> str:
    """The top-level package of the function a timer will call ('' if unknown)."""
    module = getattr(timer.function, "__module__", None) or ""
    return module.split(".")[0]


def cancel_pending_timers(owner: str = "snakemake") -> int:
    """Cancel every ``threading.Timer`` of this process that has not fired and whose function
    comes from the package ``owner``; return how many. A cancelled timer's thread ends without
    running its function; other timers are left alone."""
    pending = [t for t in threading.enumerate()
               if isinstance(t, threading.Timer) and not t.finished.is_set()
               and _owner(t) == owner]
    for t in pending:
        t.cancel()
    return len(pending)
