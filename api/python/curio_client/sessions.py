"""Exploration sessions: create, control, wait, watch, collect
(``/api/sessions``)."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Dict, Iterator, List, Optional, Union

from .errors import RunFailed
from .files import PathLike, save
from .progress import ProgressArg, progress_bar
from .records import SESSION_END_STATES, Ref, Session, id_of
from .stream import SessionStream
from .transport import Transport
from .waiting import wait_until

#: The files of a finished session's results (``/results/{file}``); truth.png
#: only when the map has labels.
RESULT_FILES = ("summary.json", "path.csv", "labelling.png", "path.png", "truth.png", "model.curio")
ACTIONS = ("start", "pause", "resume", "step", "stop")


class Sessions:
    """``client.sessions``: every session route, and the stream."""

    def __init__(self, transport: Transport) -> None:
        self._t = transport

    def _session(self, data: Any) -> Session:
        return Session(data, self)

    def create(self, map: Ref, *, planner: Optional[str] = None, autostart: Optional[bool] = None,
               **params: Any) -> Session:
        """Creates a session on a ready map and, unless ``autostart=False``, starts it.

        Args:
            map: the map (id or record).
            planner: random-walk, stochastic-coverage, word-perplexity,
                topic-perplexity, lawnmower or word-surprise (``client.planners()``;
                default the server's, topic-perplexity).
            autostart: ``False`` leaves it ``created``, to :meth:`start` or :meth:`step`.
            Anything not given takes the server's default (one place declares them).
            **params: any run parameter of ``client.session_parameters()``:
                ``steps``, ``K``, ``seed``, ``period_ms`` (0: as fast as the
                workers allow), ``budget``, ``planner_params={...}``, ``start=[col, row]``...

        Raises:
            Invalid: (422) a parameter out of range; ``field`` names it.
            Conflict: (409) the map is not ready.
            Busy: (503) too many sessions not yet ended, after the Retry-After waits.
            StorageFull: (507) too many stored sessions.
        """
        body: Dict[str, Any] = {"map_id": id_of(map), **params}
        if planner is not None:
            body["planner"] = planner
        if autostart is not None:
            body["autostart"] = autostart
        return self._session(self._t.json("POST", "/api/sessions", json=body))

    def get(self, session: Ref) -> Session:
        """One session: state, actions allowed now, times, links, the last step."""
        return self._session(self._t.json("GET", f"/api/sessions/{id_of(session)}"))

    def page(self, *, map: Optional[Ref] = None, state: Optional[str] = None, planner: Optional[str] = None,
             limit: Optional[int] = None, cursor: Optional[str] = None, last_step: bool = False) -> dict:
        """One page of the listing: ``{"sessions": [...], "next_cursor", "next"}``."""
        params = {"map_id": None if map is None else id_of(map), "state": state, "planner": planner,
                  "limit": limit, "cursor": cursor, "include": "last_step" if last_step else None}
        page = self._t.json("GET", "/api/sessions", params=params)
        page["sessions"] = [self._session(s) for s in page["sessions"]]
        return page

    def iter(self, *, map: Optional[Ref] = None, state: Optional[str] = None, planner: Optional[str] = None,
             page_size: int = 100, last_step: bool = False) -> Iterator[Session]:
        """Every session that matches, in id order, fetched a page at a time."""
        cursor: Optional[str] = None
        while True:
            page = self.page(map=map, state=state, planner=planner, limit=page_size, cursor=cursor,
                             last_step=last_step)
            yield from page["sessions"]
            cursor = page["next_cursor"]
            if cursor is None:
                return

    def list(self, **filters: Any) -> List[Session]:
        """Every session that matches (the filters of :meth:`iter`), as a list."""
        return [s for s in self.iter(**filters)]

    def control(self, session: Ref, action: str) -> Session:
        """Applies *action* (start, pause, resume, step, stop); the session's
        ``actions`` lists those allowed now, any other is a 409."""
        if action not in ACTIONS:
            raise ValueError(f"action is one of {', '.join(ACTIONS)}, not {action!r}")
        return self._session(self._t.json("POST", f"/api/sessions/{id_of(session)}/{action}"))

    def start(self, session: Ref) -> Session:
        """Starts a created session."""
        return self.control(session, "start")

    def pause(self, session: Ref) -> Session:
        return self.control(session, "pause")

    def resume(self, session: Ref) -> Session:
        """Continues a paused or interrupted session."""
        return self.control(session, "resume")

    def step(self, session: Ref) -> Session:
        """Takes one step of a created, paused or interrupted session."""
        return self.control(session, "step")

    def stop(self, session: Ref) -> Session:
        """Ends a session; one that took steps gets the results of its path so far."""
        return self.control(session, "stop")

    def set_period(self, session: Ref, period_ms: int) -> Session:
        """Changes the step period (0: as fast as possible, budget mode only)."""
        return self._session(self._t.json("PATCH", f"/api/sessions/{id_of(session)}", json={"period_ms": period_ms}))

    def delete(self, session: Ref) -> None:
        """Stops and forgets a session, its files too (fetch :meth:`results_zip` first)."""
        self._t.request("DELETE", f"/api/sessions/{id_of(session)}")

    def cell(self, session: Ref, col: int, row: int) -> dict:
        """One cell as the session sees it now: words, visits, topic counts, perplexities."""
        return self._t.json("GET", f"/api/sessions/{id_of(session)}/cells/{int(col)}/{int(row)}")

    def wait(self, session: Ref, *, results: bool = True, timeout_s: Optional[float] = None,
             progress: ProgressArg = False) -> Session:
        """Waits until the session has ended and, with *results*, its results are
        written (a session stopped before any step has none: it returns then).

        Raises:
            RunFailed: the session failed, or its results could not be computed.
            WaitTimeout: *timeout_s* passed first.
        """
        def done(s: Session) -> bool:
            if s.state == "failed" or s.get("results_error"):
                return True
            return s.ended and (not results or s.results_ready or s.steps_done == 0)

        def show(s: Session) -> "tuple[Optional[float], str, Optional[float]]":
            steps = int(s["params"].get("steps", 0)) or 1
            text = f"{s.steps_done}/{steps} steps, {s.state}"
            if s.ended and results and not s.results_ready:
                text += ", computing results"
            return min(1.0, s.steps_done / steps), text, None

        record = wait_until(lambda: self.get(session), done, what=f"session {id_of(session)}",
                            timeout_s=timeout_s, bar=progress_bar(progress, f"session {id_of(session)}"), show=show)
        if record.state == "failed":
            raise RunFailed(f"session {record.id}", str(record.get("error", "")), record)
        if record.get("results_error"):
            raise RunFailed(f"session {record.id}'s results", str(record["results_error"]), record)
        return record

    def run(self, map: Ref, *, timeout_s: Optional[float] = None, progress: ProgressArg = False,
            **params: Any) -> Session:
        """:meth:`create` (``period_ms`` 0 unless given: as fast as the server
        allows), then :meth:`wait` for its results."""
        params.setdefault("period_ms", 0)
        return self.wait(self.create(map, **params), timeout_s=timeout_s, progress=progress)

    def results(self, session: Ref) -> dict:
        """summary.json: MI/NMI against the truth and Z_b, per word and per cell,
        the path, over_steps, timings (409 until the results are ready)."""
        return self._t.json("GET", f"/api/sessions/{id_of(session)}/results/summary.json")

    def result_file(self, session: Ref, name: str) -> bytes:
        """One result file's bytes (:data:`RESULT_FILES`)."""
        return self._t.request("GET", f"/api/sessions/{id_of(session)}/results/{name}").content

    def download(self, session: Ref, name: str, to: PathLike) -> Path:
        """Writes one result file to *to* (a folder: the file keeps its name)."""
        return save(self._t.request("GET", f"/api/sessions/{id_of(session)}/results/{name}", stream=True), to, name)

    def results_zip(self, session: Ref, to: Optional[PathLike] = None) -> Union[bytes, Path]:
        """Every result file in one ZIP (under ``session-{id}/``): its bytes, or
        written to *to* (a folder: ``session-{id}-results.zip`` in it)."""
        response = self._t.request("GET", f"/api/sessions/{id_of(session)}/results.zip", stream=to is not None)
        if to is None:
            return response.content
        return save(response, to, f"session-{id_of(session)}-results.zip")

    def watch(self, session: Ref, **options: Any) -> SessionStream:
        """The session's stream: an iterator of typed frames
        (:class:`~curio_client.stream.SessionStream`; options ``reconnect``,
        ``reconnect_for_s``, ``idle_s``). Use it in a ``with`` block, or close it."""
        return SessionStream(self._t, id_of(session), **options)


__all__ = ["Sessions", "RESULT_FILES", "ACTIONS", "SESSION_END_STATES"]
