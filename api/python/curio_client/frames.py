"""The frames of the WebSocket streams, as typed values.

A session's stream (``/api/sessions/{id}/stream``) sends JSON text frames
``{type, session, seq, sent_us, data}`` — hello, step, state, results, dropped,
error, goodbye — and, after every step and hello, a binary
:class:`~curio_client.label_grid.LabelGrid`. An experiment's stream sends
:class:`ExperimentUpdate` frames (hello, progress, state, results). The
client adds :class:`Reconnecting` when it reconnects by itself. Frames of a
type this client does not know come as :class:`UnknownFrame`, never an error,
so a newer server does not break an older client.

Every frame keeps the server's whole payload in ``data`` (exactly the fields
api/openapi.yaml names); the typed attributes are the ones a script reads most.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Tuple, Union

from .label_grid import LabelGrid

Json = Dict[str, Any]
Cell = Tuple[int, int]


def _cell(value: Any) -> Cell:
    return (int(value[0]), int(value[1]))


@dataclass(frozen=True)
class Hello:
    """The session as it is now, sent first on every connection and after a resync.

    Attributes:
        steps_done: steps taken so far; the next step frame is number ``steps_done``.
        state: the session's state (created, running, paused, finished, ...).
        path: every visited cell so far, in order.
        grid: ``{"cols", "rows", "cell_px"}``.
        data: the whole snapshot (history, seen, topic_colours, params, links, ...).
    """

    session: int
    seq: int
    steps_done: int
    state: str
    path: List[Cell]
    grid: Json
    data: Json = field(repr=False)


@dataclass(frozen=True)
class Step:
    """One step of the robot.

    Attributes:
        step: its number, from 0.
        cell: where the robot was; ``next`` where it goes.
        candidates: the scored neighbours, with weights and perplexities.
        path_word_perplexity: of the path so far (Eq. 7).
        online_vs_truth: MI/NMI of the visited cells' labels against the map's
            labels (``None`` without labels).
        late_steps: steps that overran their slot before this one.
        sent_us: the server's steady clock at publication (µs; only
            differences mean anything).
        data: the whole step (labels, topic_weights, topic_colours, timings, ...).
    """

    session: int
    seq: int
    sent_us: Optional[int]
    step: int
    cell: Cell
    next: Optional[Cell]
    candidates: List[Json]
    path_word_perplexity: float
    online_vs_truth: Optional[Json]
    late_steps: int
    data: Json = field(repr=False)


@dataclass(frozen=True)
class StateChange:
    """The session changed state; ``actions`` are those it allows now."""

    session: int
    seq: int
    state: str
    error: str
    actions: List[str]


@dataclass(frozen=True)
class Results:
    """The session's results: ``summary`` is summary.json (as
    ``GET .../results/summary.json``), or ``None`` with ``error`` saying why
    they could not be computed."""

    session: int
    seq: int
    summary: Optional[Json]
    error: Optional[str]


@dataclass(frozen=True)
class Dropped:
    """This viewer fell behind and the server dropped *count* frames; the
    client has asked for a fresh snapshot (a :class:`Hello` follows)."""

    count: int


@dataclass(frozen=True)
class ErrorFrame:
    """The server refused a message this client sent (``detail`` says why)."""

    session: Optional[int]
    detail: str


@dataclass(frozen=True)
class Goodbye:
    """The server is closing the stream (the session ended or was deleted, or
    the server is stopping), with its reason."""

    session: Optional[int]
    reason: str


@dataclass(frozen=True)
class Reconnecting:
    """Made by the client: the connection was lost and it reconnects after
    *delay_s* (attempt *attempt*); a :class:`Hello` follows once connected."""

    attempt: int
    delay_s: float
    reason: str


@dataclass(frozen=True)
class ExperimentUpdate:
    """A frame of an experiment's stream.

    Attributes:
        kind: ``hello`` (on connecting and after a resync), ``progress`` (a
            job finished: ``job`` names it), ``state`` or ``results`` (finished).
        experiment: the experiment record (state, progress, eta_s, ...).
        aggregate: the aggregate rows so far (mean, sd, n per map × planner × length).
    """

    kind: str
    experiment_id: int
    seq: int
    experiment: Json = field(repr=False)
    aggregate: List[Json] = field(repr=False)
    job: Optional[int]

    @property
    def state(self) -> str:
        """The experiment's state."""
        return str(self.experiment.get("state", ""))

    @property
    def jobs_done(self) -> int:
        return int(self.experiment.get("progress", {}).get("jobs_done", 0))

    @property
    def jobs_total(self) -> int:
        return int(self.experiment.get("progress", {}).get("jobs_total", 0))


@dataclass(frozen=True)
class UnknownFrame:
    """A frame of a type this client does not know (a newer server's)."""

    type: str
    message: Json


SessionFrame = Union[Hello, Step, StateChange, Results, Dropped, ErrorFrame, Goodbye, Reconnecting,
                     LabelGrid, UnknownFrame]
ExperimentFrame = Union[ExperimentUpdate, Dropped, ErrorFrame, Goodbye, Reconnecting, UnknownFrame]


def parse_session_frame(message: Json) -> SessionFrame:
    """The typed frame of one decoded JSON text frame of a session's stream."""
    kind = message.get("type")
    session = message.get("session")
    seq = int(message.get("seq", 0) or 0)
    data = message.get("data")
    if kind == "hello" and isinstance(data, dict):
        return Hello(int(session), seq, int(data.get("steps_done", 0)), str(data.get("state", "")),
                     [_cell(c) for c in data.get("path", [])], dict(data.get("grid", {})), data)
    if kind == "step" and isinstance(data, dict):
        nxt = data.get("next")
        return Step(int(session), seq, message.get("sent_us"), int(data["step"]), _cell(data["cell"]),
                    _cell(nxt) if nxt is not None else None, list(data.get("candidates", [])),
                    float(data.get("path_word_perplexity", 0.0)), data.get("online_vs_truth"),
                    int(data.get("late_steps", 0)), data)
    if kind == "state" and isinstance(data, dict):
        return StateChange(int(session), seq, str(data.get("state", "")), str(data.get("error", "")),
                           list(data.get("actions", [])))
    if kind == "results" and isinstance(data, dict):
        failed = set(data) == {"error"}
        return Results(int(session), seq, None if failed else data, str(data["error"]) if failed else None)
    return _common_frame(message)


def parse_experiment_frame(message: Json) -> ExperimentFrame:
    """The typed frame of one decoded JSON text frame of an experiment's stream."""
    data = message.get("data")
    if message.get("type") in ("hello", "progress", "state", "results") and isinstance(data, dict) \
            and isinstance(data.get("experiment"), dict):
        job = data.get("job")
        return ExperimentUpdate(str(message["type"]), int(message.get("session", 0)), int(message.get("seq", 0) or 0),
                                data["experiment"], list(data.get("aggregate", [])),
                                None if job is None else int(job))
    return _common_frame(message)


def _common_frame(message: Json) -> Union[Dropped, ErrorFrame, Goodbye, UnknownFrame]:
    kind = message.get("type")
    if kind == "dropped":
        return Dropped(int(message.get("count", 0)))
    if kind == "error":
        return ErrorFrame(message.get("session"), str(message.get("detail", "")))
    if kind == "goodbye":
        return Goodbye(message.get("session"), str(message.get("reason", "")))
    return UnknownFrame(str(kind), message)
