"""The Snakefile's exit hooks: Snakemake's pending ``threading.Timer`` threads are cancelled,
and no one else's."""

import inspect
import threading
import time

from redlearn.snakemake_timers import cancel_pending_timers


def _snakemake_like(calls: list) -> object:
    def release() -> None:
        calls.append(1)

    release.__module__ = "snakemake.scheduling.job_scheduler"
    return release


def test_snakemake_timers_are_cancelled_and_their_threads_end() -> None:
    calls: list = []
    timers = [threading.Timer(600.0, _snakemake_like(calls)) for _ in range(3)]
    other = threading.Timer(600.0, calls.append, args=("other",))
    for t in (*timers, other):
        t.start()
    try:
        t0 = time.monotonic()
        assert cancel_pending_timers() == 3
        for t in timers:
            t.join(timeout=5.0)
            assert not t.is_alive()
        assert time.monotonic() - t0 < 5.0
        assert other.is_alive()  # not Snakemake's: left alone
        assert calls == []  # none ran its function
    finally:
        other.cancel()
        other.join(5.0)


def test_a_fired_timer_is_not_counted() -> None:
    calls: list = []
    t = threading.Timer(0.0, _snakemake_like(calls))
    t.start()
    t.join(5.0)
    assert calls == [1]  # it fired
    assert cancel_pending_timers() == 0


def test_snakemake_still_schedules_its_reevaluations_with_timers() -> None:
    """The hook's premise: the installed Snakemake's rate limiter schedules its passes with a
    threading.Timer from its own module (if this changes, the hook no longer applies)."""
    from snakemake.scheduling import job_scheduler

    src = inspect.getsource(job_scheduler.JobScheduler._schedule_reevalutation)
    assert "threading.Timer(" in src
    assert job_scheduler.__name__.split(".")[0] == "snakemake"
