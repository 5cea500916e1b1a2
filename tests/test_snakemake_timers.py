"""The Snakefile's exit hooks: pending ``threading.Timer`` threads are cancelled."""

import threading
import time

from redlearn.snakemake_timers import cancel_pending_timers


def test_pending_timers_are_cancelled_and_their_threads_end() -> None:
    fired = []
    timers = [threading.Timer(600.0, fired.append, args=(k,)) for k in range(3)]
    for t in timers:
        t.start()
    t0 = time.monotonic()
    assert cancel_pending_timers() >= 3
    for t in timers:
        t.join(timeout=5.0)
        assert not t.is_alive()
    assert time.monotonic() - t0 < 5.0
    assert fired == []  # none ran its function


def test_a_fired_timer_is_not_counted() -> None:
    done = threading.Event()
    t = threading.Timer(0.0, done.set)
    t.start()
    assert done.wait(5.0)
    t.join(5.0)
    assert cancel_pending_timers() == 0
