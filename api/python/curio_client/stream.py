"""The streams as iterators of typed frames that keep themselves connected.

``for frame in client.sessions.watch(7): ...`` yields :mod:`~curio_client.frames`
values until the stream ends: a session's after its results (the server's
normal close) or, when none will come (stopped before its first step, or
failed), after its last state change; an experiment's once it has finished,
been cancelled or failed. On the way the iterator

* reconnects after a lost connection or a server restart, with backoff
  (0.25 s doubling to 3 s, for at most ``reconnect_for_s``), yielding
  :class:`~curio_client.frames.Reconnecting`; every connection starts with
  the server's hello, so nothing is missed, only summarised;
* resyncs: a ``dropped`` notice (this viewer fell behind) or a step that skips
  ahead asks the server for a fresh snapshot, again each second until it
  comes; steps already in a snapshot are not yielded twice, and steps after a
  gap wait for the snapshot;
* ends quietly when the session or experiment was deleted (the reconnect
  finds it gone), and raises a :class:`~curio_client.errors.Problem` when
  the first connection is refused (an unknown id, a missing token).
"""

from __future__ import annotations

import asyncio
import json
import time
from collections import deque
from typing import Deque, Generic, Iterator, Optional, TypeVar, Union

from .errors import NotFound, Problem, ServerUnreachable, StreamError
from .frames import (Dropped, ExperimentFrame, ExperimentUpdate, Goodbye, Hello, Reconnecting, SessionFrame,
                     StateChange, Step, parse_experiment_frame, parse_session_frame)
from .label_grid import LabelGrid, decode_label_grid
from .transport import Transport
from .websocket_link import LinkClosed, LinkRefused, WebSocketLink

F = TypeVar("F")
_RESYNC = json.dumps({"type": "resync"})
_NORMAL_CLOSE = 1000
#: A snapshot asked for and not come within this long is asked for again: the
#: server's queue drops the oldest frames, a hello too, and it refuses more than
#: two resyncs a second (saying, wrongly then, that the last one is on its way).
RESYNC_RETRY_S = 1.0
#: An experiment's watch ends in these states (it can be resumed, and watched again).
EXPERIMENT_END_STATES = ("finished", "cancelled", "failed")


class _Stream(Generic[F]):
    """What both streams share: connecting, reconnecting, resyncs, the end."""

    def __init__(self, transport: Transport, path: str, *, reconnect: bool = True,
                 reconnect_for_s: float = 60.0, idle_s: float = 30.0) -> None:
        self.transport = transport
        self.path = path
        self.reconnect = reconnect
        self.reconnect_for_s = reconnect_for_s
        self.idle_s = idle_s
        self.link: Optional[WebSocketLink] = None
        self.connections = 0          # successful connections so far
        self.dropped = 0              # frames the server dropped for this viewer, in all
        self._frames: Deque[F] = deque()
        self._done = False
        self._closed = False
        self._resync_pending = False
        self._resync_sent_at = 0.0
        self._attempt = 0
        self._lost_at: Optional[float] = None
        self._open_at = 0.0

    # -- iteration -----------------------------------------------------------
    def __iter__(self) -> Iterator[F]:
        return self

    def __next__(self) -> F:
        frame = self.poll(None)
        if frame is None:
            raise StopIteration
        return frame

    def poll(self, timeout_s: Optional[float]) -> Optional[F]:
        """The next frame, or ``None`` once the stream has ended or (with
        *timeout_s*) when no frame came in time; check :attr:`ended` to tell."""
        deadline = None if timeout_s is None else time.monotonic() + timeout_s
        while True:
            if self._closed:
                return None
            if self._frames:
                return self._frames.popleft()
            if self._done:
                return None
            left = None if deadline is None else deadline - time.monotonic()
            if left is not None and left <= 0:
                return None
            if self.link is None:
                self._open(left)
                continue
            try:
                message = self.link.receive(left)
            except LinkClosed as e:
                self._lost(e.code, e.reason)
                continue
            if message is not None:
                self._receive(message)

    @property
    def ended(self) -> bool:
        """True once the stream has come to its end (not merely been closed)
        and every frame was taken."""
        return self._done and not self._frames

    def resync(self) -> None:
        """Asks the server for a fresh snapshot (a hello): once until it comes,
        or again after :data:`RESYNC_RETRY_S` without it."""
        now = time.monotonic()
        if self.link is None or self._resync_pending and now - self._resync_sent_at < RESYNC_RETRY_S:
            return
        self._resync_pending = True
        self._resync_sent_at = now
        self.link.send(_RESYNC)

    def close(self) -> None:
        """Closes the connection; the iteration ends (:attr:`ended` stays as it was:
        it says whether the stream itself came to its end)."""
        self._closed = True
        self._frames.clear()
        if self.link is not None:
            self.link.close()
            self.link = None

    def __enter__(self) -> "_Stream[F]":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __del__(self) -> None:
        try:
            if self.link is not None:
                self.link.close()
        except Exception:  # noqa: BLE001 - interpreter shutdown
            pass

    # -- connection ------------------------------------------------------------
    def _open(self, left: Optional[float]) -> None:
        wait = self._open_at - time.monotonic()
        if wait > 0:
            if left is not None and left < wait:
                time.sleep(max(0.0, left))
                return
            time.sleep(wait)
        headers = {"Authorization": f"Bearer {self.transport.token}"} if self.transport.token else {}
        try:
            self.link = WebSocketLink(self.transport.websocket_url(self.path), headers, idle_s=self.idle_s)
        except LinkRefused as e:
            self._refused(e)
            return
        except (OSError, asyncio.TimeoutError) as e:  # asyncio's is not the builtin before 3.11
            if self.connections == 0:
                raise ServerUnreachable(f"cannot open {self.transport.websocket_url(self.path)}: {e}") from e
            self._retry_later(f"cannot connect: {e}")
            return
        self.connections += 1
        self._attempt = 0
        self._lost_at = None
        self._resync_pending = False

    def _refused(self, refusal: LinkRefused) -> None:
        problem = self.transport.upgrade_problem(self.path)
        if problem is None:
            self._retry_later("refused once, accepted on a second look")
            return
        if self.connections > 0 and isinstance(problem, NotFound) and self._restored():
            self._done = True  # deleted while watched: the stream is over
            return
        busy = problem.status == 503 and problem.retry_after is not None
        restarting = self.connections > 0 and (problem.status >= 500 or isinstance(problem, NotFound))
        if not (busy or restarting):
            raise problem
        self._retry_later(f"{problem.status} {problem.title}", problem.retry_after)

    def _restored(self) -> bool:
        """The server has rebuilt its stored sessions (a 404 then means gone)."""
        try:
            return bool(self.transport.json("GET", "/api/health").get("sessions_restored", True))
        except (Problem, ServerUnreachable):
            return False

    def _lost(self, code: int, reason: str) -> None:
        if self.link is not None:
            self.link.close()
            self.link = None
        if code == _NORMAL_CLOSE or not self.reconnect:
            self._done = True
            return
        self._retry_later(reason or f"connection closed ({code})")

    def _retry_later(self, reason: str, delay: Optional[float] = None) -> None:
        now = time.monotonic()
        if self._lost_at is None:
            self._lost_at = now
        if not self.reconnect or now - self._lost_at > self.reconnect_for_s:
            self._done = True
            raise StreamError(f"{self.path}: gave up reconnecting after {now - self._lost_at:.0f} s ({reason})")
        backoff = min(3.0, 0.25 * 2 ** self._attempt)
        delay = backoff if delay is None else max(delay, backoff)
        self._attempt += 1
        self._open_at = now + delay
        self._frames.append(Reconnecting(self._attempt, delay, reason))  # type: ignore[arg-type]

    # -- frames -----------------------------------------------------------------
    def _receive(self, message: Union[str, bytes]) -> None:
        if self._resync_pending and time.monotonic() - self._resync_sent_at >= RESYNC_RETRY_S:
            self.resync()  # the snapshot asked for is overdue: it was dropped, or the ask refused
        if isinstance(message, bytes):
            self._on_grid(decode_label_grid(message))
            return
        try:
            decoded = json.loads(message)
        except ValueError as e:
            raise StreamError(f"{self.path}: a text frame that is not JSON: {message[:200]!r}") from e
        self._on_message(decoded)

    def _on_grid(self, grid: LabelGrid) -> None:
        raise StreamError(f"{self.path}: a binary frame on a stream that sends none")

    def _on_message(self, message: dict) -> None:
        raise NotImplementedError

    def _finish(self) -> None:
        """Ends the stream here: the frames taken so far are still yielded."""
        self._done = True
        if self.link is not None:
            self.link.close()
            self.link = None

    def _on_dropped(self, frame: Dropped) -> None:
        self.dropped += frame.count
        self._frames.append(frame)  # type: ignore[arg-type]
        self.resync()


class SessionStream(_Stream[SessionFrame]):
    """A session's stream: :class:`Hello`, :class:`Step`, label grids, state
    changes, results, and the rest of :data:`~curio_client.frames.SessionFrame`.

    Attributes:
        steps_seen: the number of the next step this viewer expects (the
            snapshot's steps plus the steps yielded since).
    """

    def __init__(self, transport: Transport, session_id: int, **options: float) -> None:
        super().__init__(transport, f"/api/sessions/{int(session_id)}/stream", **options)  # type: ignore[arg-type]
        self.session_id = int(session_id)
        self.steps_seen: Optional[int] = None

    def _on_grid(self, grid: LabelGrid) -> None:
        self._frames.append(grid)

    def _on_message(self, message: dict) -> None:
        frame = parse_session_frame(message)
        if isinstance(frame, Hello):
            self._resync_pending = False
            self.steps_seen = frame.steps_done
        elif isinstance(frame, Step):
            if self.steps_seen is None or self._resync_pending or frame.step < self.steps_seen:
                return  # in the snapshot already, or the coming one will hold it
            if frame.step > self.steps_seen:
                self.resync()  # frames were lost: a snapshot fills the gap
                return
            self.steps_seen += 1
        elif isinstance(frame, Dropped):
            self._on_dropped(frame)
            return
        self._frames.append(frame)
        if isinstance(frame, StateChange) and (frame.state == "failed" or
                                               frame.state == "finished" and self.steps_seen == 0):
            # No results will follow (none are computed without steps or after a
            # failure), and the server leaves such a stream open: it ends here.
            self._finish()


class ExperimentStream(_Stream[ExperimentFrame]):
    """An experiment's stream: :class:`ExperimentUpdate` frames (each carries
    the whole experiment and its aggregate so far), ending once the experiment
    has finished, been cancelled or failed (``until_end=False``: only when the
    server closes it)."""

    def __init__(self, transport: Transport, experiment_id: int, *, until_end: bool = True,
                 **options: float) -> None:
        super().__init__(transport, f"/api/experiments/{int(experiment_id)}/stream", **options)  # type: ignore[arg-type]
        self.experiment_id = int(experiment_id)
        self.until_end = until_end
        self._seq: Optional[int] = None

    def _on_message(self, message: dict) -> None:
        frame = parse_experiment_frame(message)
        if isinstance(frame, Dropped):
            self._on_dropped(frame)
            return
        self._frames.append(frame)
        if isinstance(frame, ExperimentUpdate):
            if frame.kind == "hello":
                self._resync_pending = False
            elif self._seq is not None and frame.seq > self._seq + 1:
                self.resync()  # a frame was lost; each one carries the whole state, so only for the record
            self._seq = frame.seq
            if self.until_end and frame.state in EXPERIMENT_END_STATES:
                self._finish()
        elif isinstance(frame, Goodbye):
            pass  # the close that follows says whether to reconnect
