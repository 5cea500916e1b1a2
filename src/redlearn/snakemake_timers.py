"""Let Snakemake exit as soon as its last job is done.

Snakemake 9's job-rate limiter (``--max-jobs-per-timespan``) ends every scheduling pass that
leaves jobs waiting with a ``threading.Timer`` that runs another pass one timespan later, and
every finished job starts one more such chain. The timers are not daemon threads, so the
interpreter waits for the last one before it exits. The default profile sets a long timespan
(few passes); :func:`cancel_pending_timers`, called by the Snakefile's ``onsuccess`` and
``onerror`` handlers, cancels the timers still waiting once the workflow is over, so the
exit does not wait for them.
"""

from __future__ import annotations

import threading


def cancel_pending_timers() -> int:
    """Cancel every ``threading.Timer`` of this process that has not fired; return how many
    were waiting. A cancelled timer's thread ends without running its function."""
    pending = [t for t in threading.enumerate()
               if isinstance(t, threading.Timer) and not t.finished.is_set()]
    for t in pending:
        t.cancel()
    return len(pending)
