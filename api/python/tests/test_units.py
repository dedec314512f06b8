"""The client's pieces that need no server: the label grid codec, frame
parsing, Fig. 4 tables, the progress bar, Retry-After, configuration."""

from __future__ import annotations

import io
from array import array
from datetime import datetime, timedelta, timezone
from email.utils import format_datetime

import pytest

from curio_client import (UNVISITED, Dropped, ExperimentUpdate, Goodbye, Hello, LabelGrid, ProgressBar, Results,
                          StateChange, Step, UnknownFrame, decode_label_grid, fig4_tables)
from curio_client.config import access_token, server_url
from curio_client.errors import Busy, Invalid, Problem, problem_from_response
from curio_client.frames import parse_experiment_frame, parse_session_frame
from curio_client.label_grid import LabelGridError, encode_label_grid
from curio_client.records import id_of
from curio_client.transport import retry_after_seconds


def grid_bytes(cols: int, rows: int, labels: list, session: int = 9, steps: int = 4) -> bytes:
    return encode_label_grid(LabelGrid(session, steps, cols, rows, array("H", labels)))


def test_label_grid_decodes_header_and_row_major_labels() -> None:
    raw = b"CLG1" + (7).to_bytes(4, "little") + (3).to_bytes(4, "little") + (3).to_bytes(2, "little") \
        + (2).to_bytes(2, "little") + b"".join(v.to_bytes(2, "little") for v in [0, 1, 65535, 2, 65535, 4])
    grid = decode_label_grid(raw)
    assert (grid.session, grid.steps, grid.cols, grid.rows) == (7, 3, 3, 2)
    assert grid.at(0, 0) == 0 and grid.at(1, 0) == 1 and grid.at(2, 0) is None
    assert grid.at(0, 1) == 2 and grid.at(2, 1) == 4
    assert grid.rows_of_labels() == [[0, 1, None], [2, None, 4]]
    assert list(grid.visited()) == [(0, 0, 0), (1, 0, 1), (0, 1, 2), (2, 1, 4)]
    assert grid.visited_count == 4
    assert encode_label_grid(grid) == raw
    with pytest.raises(IndexError):
        grid.at(3, 0)


@pytest.mark.parametrize("raw, message", [
    (b"CLG1" + bytes(8), "at least 16 bytes"),
    (b"XXXX" + bytes(12), "magic"),
    (grid_bytes(2, 2, [0, 1, 2, 3])[:-2], "has 24 bytes, this frame 22"),
])
def test_label_grid_refuses_malformed_frames(raw: bytes, message: str) -> None:
    with pytest.raises(LabelGridError, match=message):
        decode_label_grid(raw)


def test_session_frames_are_typed() -> None:
    hello = parse_session_frame({"type": "hello", "session": 3, "seq": 5, "data": {
        "steps_done": 2, "state": "running", "path": [[0, 0], [1, 0]], "grid": {"cols": 4, "rows": 4, "cell_px": 16}}})
    assert isinstance(hello, Hello) and hello.steps_done == 2 and hello.path == [(0, 0), (1, 0)]
    step = parse_session_frame({"type": "step", "session": 3, "seq": 6, "sent_us": 11, "data": {
        "step": 2, "cell": [1, 0], "next": [1, 1], "candidates": [{"cell": [1, 1], "weight": 1, "perplexity": 2}],
        "path_word_perplexity": 40.5, "online_vs_truth": None, "late_steps": 0}})
    assert isinstance(step, Step) and step.step == 2 and step.cell == (1, 0) and step.next == (1, 1)
    assert step.data["candidates"][0]["weight"] == 1
    state = parse_session_frame({"type": "state", "session": 3, "seq": 7,
                                 "data": {"state": "paused", "error": "", "actions": ["resume"]}})
    assert state == StateChange(3, 7, "paused", "", ["resume"])
    ok = parse_session_frame({"type": "results", "session": 3, "seq": 8, "data": {"steps": 2, "vs_truth": {}}})
    failed = parse_session_frame({"type": "results", "session": 3, "seq": 8, "data": {"error": "disk full"}})
    assert isinstance(ok, Results) and ok.summary == {"steps": 2, "vs_truth": {}} and ok.error is None
    assert isinstance(failed, Results) and failed.summary is None and failed.error == "disk full"
    assert parse_session_frame({"type": "dropped", "count": 4, "hint": "..."}) == Dropped(4)
    assert parse_session_frame({"type": "goodbye", "session": 3, "reason": "bye"}) == Goodbye(3, "bye")
    assert isinstance(parse_session_frame({"type": "novel", "x": 1}), UnknownFrame)


def test_experiment_frames_are_typed() -> None:
    frame = parse_experiment_frame({"type": "progress", "session": 2, "seq": 4, "data": {
        "experiment": {"state": "running", "progress": {"jobs_done": 1, "jobs_total": 4, "fraction": 0.25}},
        "aggregate": [], "job": 0}})
    assert isinstance(frame, ExperimentUpdate)
    assert (frame.kind, frame.experiment_id, frame.job, frame.state, frame.jobs_done, frame.jobs_total) == \
        ("progress", 2, 0, "running", 1, 4)


AGGREGATE = {"metrics": ["mi_truth_words"], "rows": [
    {"map": "m", "planner": p, "length": n, "metrics": {"mi_truth_words": {"mean": mean, "sd": sd, "n": 2}}}
    for p, n, mean, sd in [("random-walk", 20, 0.25, 0.05), ("random-walk", 10, 0.2, 0.01),
                           ("topic-perplexity", 10, 0.3, 0.02), ("topic-perplexity", 20, 0.5, None)]]}


def test_fig4_table_puts_planners_in_rows_and_lengths_in_columns() -> None:
    (table,) = fig4_tables(AGGREGATE, planners=["topic-perplexity", "random-walk"])
    assert table.lengths == [10, 20] and table.planners == ["topic-perplexity", "random-walk"]
    assert table["random-walk", 20].mean == 0.25 and table.best(20) == "topic-perplexity"
    text = str(table).splitlines()
    assert "mean ± sd over 2 restarts" in text[0]
    assert text[2].split() == ["planner", "10", "steps", "20", "steps"]
    assert text[3].split() == ["topic-perplexity", "0.300", "±", "0.020", "0.500"]
    assert text[4].split() == ["random-walk", "0.200", "±", "0.010", "0.250", "±", "0.050"]
    assert table.csv().splitlines()[1] == "topic-perplexity,0.3,0.02,2,0.5,,2"
    with pytest.raises(ValueError, match="not aggregated"):
        fig4_tables(AGGREGATE, metric="nmi_truth_words")


class Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_progress_bar_redraws_in_a_terminal_and_logs_tenths_elsewhere() -> None:
    tty = Terminal()
    bar = ProgressBar("job", stream=tty, width=10)
    bar.update(0.5, "5/10")
    bar.update(1.0, "10/10")
    bar.close()
    assert tty.getvalue().count("\r") == 2 and "[#####.....]  50% 5/10" in tty.getvalue()
    assert tty.getvalue().endswith("\n")
    log = io.StringIO()
    bar = ProgressBar("job", stream=log, width=10)
    for i in range(101):
        bar.update(i / 100, "running")
    bar.close()
    assert len(log.getvalue().splitlines()) == 11  # 0%, 10%, ..., 100%


def test_retry_after_reads_seconds_and_dates() -> None:
    assert retry_after_seconds("5") == 5.0
    assert retry_after_seconds(None) is None and retry_after_seconds("soon") is None
    later = format_datetime(datetime.now(timezone.utc) + timedelta(seconds=30), usegmt=True)
    assert 25 <= retry_after_seconds(later) <= 31  # type: ignore[operator]


def test_problems_carry_every_field_and_their_class_by_status() -> None:
    p = problem_from_response(422, "Unprocessable Entity", "application/problem+json",
                              '{"type":"about:blank","title":"Invalid","status":422,"detail":"steps >= 1","field":"steps"}',
                              None, "POST", "http://x/api/sessions")
    assert isinstance(p, Invalid) and isinstance(p, Problem)
    assert (p.status, p.title, p.detail, p.field, p.type) == (422, "Invalid", "steps >= 1", "steps", "about:blank")
    assert "field steps" in str(p) and "POST http://x/api/sessions" in str(p)
    busy = problem_from_response(503, "Service Unavailable", "text/html", "<h1>busy</h1>", 5.0, "GET", "u")
    assert isinstance(busy, Busy) and busy.retry_after == 5.0 and busy.detail == "<h1>busy</h1>"


def test_configuration_from_arguments_then_environment(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("CURIO_SERVER", raising=False)
    monkeypatch.delenv("CURIO_TOKEN", raising=False)
    assert server_url() == "http://127.0.0.1:8080" and access_token() is None
    monkeypatch.setenv("CURIO_SERVER", "example.org:9000/")
    monkeypatch.setenv("CURIO_TOKEN", " secret\n")
    assert server_url() == "http://example.org:9000" and access_token() == "secret"
    assert server_url("https://a.b") == "https://a.b" and access_token("mine") == "mine"


def test_ids_come_from_ints_or_records() -> None:
    assert id_of(4) == 4 and id_of({"id": 5}) == 5
    with pytest.raises(TypeError):
        id_of("4")  # type: ignore[arg-type]
    assert UNVISITED == 65535
