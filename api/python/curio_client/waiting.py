"""Waiting for a resource to reach a state, by polling it.

Polling (rather than the stream) keeps waits simple and restart-proof: a
request that fails because the server is restarting is retried until the
timeout, and the record read last is what the caller gets. The interval starts
at 50 ms and grows by half up to 1 s, so short waits return promptly and long
ones cost about one request a second.
"""

from __future__ import annotations

import time
from typing import Callable, Optional, Tuple, TypeVar

from .errors import ServerUnreachable, WaitTimeout
from .progress import ProgressBar

R = TypeVar("R")
#: What a bar shows for a record: (fraction or None, text, eta_s or None).
Shown = Tuple[Optional[float], str, Optional[float]]


def wait_until(fetch: Callable[[], R], done: Callable[[R], bool], *, what: str,
               timeout_s: Optional[float] = None, bar: Optional[ProgressBar] = None,
               show: Optional[Callable[[R], Shown]] = None, first: Optional[R] = None,
               unreachable_for_s: float = 30.0) -> R:
    """Polls *fetch* until *done* holds for its result, and returns that result.

    Args:
        what: named in the timeout's message ("session 4's results").
        timeout_s: give up after this long (``None``: never).
        bar, show: a progress bar, and what it shows for each record.
        first: a record already in hand, judged before the first request.
        unreachable_for_s: how long the server may be unreachable (a restart)
            before that is an error.

    Raises:
        WaitTimeout: *timeout_s* passed (``last`` holds the last record).
        ServerUnreachable: the server stayed away for *unreachable_for_s*.
    """
    started = time.monotonic()
    interval = 0.05
    record = first
    unreachable_since: Optional[float] = None
    try:
        while True:
            if record is not None:
                if bar is not None and show is not None:
                    fraction, text, eta = show(record)
                    bar.update(fraction, text, eta)
                if done(record):
                    return record
            elapsed = time.monotonic() - started
            if timeout_s is not None and elapsed >= timeout_s:
                raise WaitTimeout(f"waited {elapsed:.1f} s for {what}", record)  # type: ignore[arg-type]
            time.sleep(interval if timeout_s is None else max(0.0, min(interval, timeout_s - elapsed)))
            interval = min(1.0, interval * 1.5)
            try:
                record = fetch()
                unreachable_since = None
            except ServerUnreachable:
                now = time.monotonic()
                unreachable_since = unreachable_since or now
                if now - unreachable_since > unreachable_for_s:
                    raise
    finally:
        if bar is not None:
            bar.close()
