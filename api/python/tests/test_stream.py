"""The streams of a live server: a session's frames in order with the label
grid decoded, a viewer joining an ended session, an explicit resync, frames
dropped for a slow viewer and the resync that recovers, a reconnect across a
server restart, and refusals as problems."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any, List

import pytest

from conftest import QUICK, TOKEN
from live_server import LiveServer, MapFiles
from curio_client import (Client, Dropped, Goodbye, Hello, LabelGrid, Map, NotFound, Reconnecting, Results,
                          StateChange, Step, Unauthorized)


def test_a_session_stream_in_order_with_its_label_grids(client: Client, ready_map: Map) -> None:
    session = client.sessions.create(ready_map, autostart=False, **{**QUICK, "steps": 10})
    with session.watch() as stream:
        frames: List[Any] = [stream.poll(10)]
        session.start()
        frames += list(stream)
    hello = frames[0]
    assert isinstance(hello, Hello) and hello.steps_done == 0 and hello.state == "created"
    steps = [f for f in frames if isinstance(f, Step)]
    assert [s.step for s in steps] == list(range(10))
    grids = [f for f in frames if isinstance(f, LabelGrid)]
    assert [g.steps for g in grids] == list(range(1, 11))  # one after every step
    for s in steps:  # each step's grid comes right after it
        following = frames[frames.index(s) + 1]
        assert isinstance(following, LabelGrid) and following.steps == s.step + 1
    last = grids[-1]
    assert (last.cols, last.rows, last.session) == (hello.grid["cols"], hello.grid["rows"], session.id)
    assert {(c, r) for c, r, _ in last.visited()} == {s.cell for s in steps}
    assert all(0 <= label < QUICK["K"] for _, _, label in last.visited())
    states = [f.state for f in frames if isinstance(f, StateChange)]
    assert states[0] == "running" and states[-1] == "finished"
    (results,) = [f for f in frames if isinstance(f, Results)]
    assert results.summary == session.results() and results.error is None
    assert isinstance(frames[-1], Goodbye) and frames[-1].reason == "the session has ended"
    assert stream.ended and stream.connections == 1


def test_joining_an_ended_session_gives_its_hello_grid_results_and_the_end(client: Client, ready_map: Map) -> None:
    session = client.sessions.run(ready_map, **QUICK)
    with session.watch() as stream:
        frames = list(stream)
    kinds = [type(f).__name__ for f in frames]
    assert kinds == ["Hello", "LabelGrid", "Results", "Goodbye"]
    assert frames[0].steps_done == QUICK["steps"] and frames[0].state == "finished"
    assert frames[1].visited_count == len({tuple(c) for c in session.results()["path"]})


def test_a_session_stopped_before_its_first_step_ends_its_stream(client: Client, ready_map: Map) -> None:
    # No results are computed without steps: the state frame ends the stream
    # (the server then sends its goodbye and closes; the client ends either way).
    session = client.sessions.create(ready_map, autostart=False, **QUICK)
    with session.watch() as stream:
        assert isinstance(stream.poll(10), Hello)
        session.stop()
        frames = [stream.poll(10), stream.poll(10)]
        assert stream.ended  # not only out of time
    assert isinstance(frames[0], StateChange) and frames[0].state == "finished"
    assert frames[1] is None
    with session.watch() as late:
        assert [type(f).__name__ for f in late] == ["Hello", "Goodbye"]
    session.delete()


def test_resync_answers_with_a_fresh_hello(client: Client, ready_map: Map) -> None:
    session = client.sessions.create(ready_map, autostart=False, **QUICK)
    session.step()
    with session.watch() as stream:
        first = stream.poll(10)
        stream.resync()
        again = [stream.poll(10) for _ in range(3)]
    hellos = [f for f in [first, *again] if isinstance(f, Hello)]
    assert len(hellos) >= 2 and hellos[-1].session == session.id
    session.delete()


def test_a_slow_viewer_is_told_of_dropped_frames_and_resyncs(tmp_path: Path, mosaic: MapFiles) -> None:
    # A two-frame queue per viewer: a viewer that stops reading loses frames at once.
    # Once it has, the session slows down, and the viewer must be back in step.
    with LiveServer(tmp_path, args=["--viewer-queue", "2"]) as live:
        client = Client(live.url)
        m = client.maps.upload(mosaic.image, labels=mosaic.labels)
        session = client.sessions.create(m, autostart=False, steps=20000, budget=500, K=3, period_ms=2)
        with session.watch() as stream:
            assert isinstance(stream.poll(10), Hello)
            session.start()
            time.sleep(1.5)  # not reading: the server's queue overflows
            drops, hellos_after_drop, run, expected = 0, 0, 0, 0
            deadline = time.monotonic() + 30
            while time.monotonic() < deadline and not (hellos_after_drop and run >= 3):
                frame = stream.poll(5)
                if isinstance(frame, Dropped):
                    if drops == 0:  # slow down, so this viewer can keep up once it has resynced
                        client.sessions.set_period(session, 50)
                    drops += 1
                    run = 0
                elif isinstance(frame, Hello):
                    hellos_after_drop += drops > 0
                    expected, run = frame.steps_done, 0
                elif isinstance(frame, Step):
                    assert frame.step == expected, "a step yielded twice or after a gap"
                    expected += 1
                    run += 1
        session.delete()
    assert drops > 0, "no frame was dropped"
    assert hellos_after_drop > 0 and run >= 3, "the viewer did not recover with a snapshot and steps after it"
    assert stream.dropped >= drops


def test_a_stream_reconnects_across_a_server_restart(tmp_path: Path, mosaic: MapFiles) -> None:
    live = LiveServer(tmp_path).start()
    try:
        client = Client(live.url)
        m = client.maps.upload(mosaic.image, labels=mosaic.labels)
        session = client.sessions.create(m, steps=12, budget=2000, K=3, period_ms=100)
        with session.watch(reconnect_for_s=60) as stream:
            frames: List[Any] = []
            while sum(isinstance(f, Step) for f in frames) < 2:
                frames.append(stream.poll(10))
            live.restart()  # SIGTERM: a goodbye, a 1001; the session comes back interrupted
            while not any(isinstance(f, Hello) and f.state == "interrupted" for f in frames):
                frames.append(stream.poll(30))
            assert client.sessions.get(session).state == "interrupted"
            session.resume()
            frames += list(stream)
        kinds = [type(f).__name__ for f in frames]
        assert "Goodbye" in kinds and "Reconnecting" in kinds and stream.connections == 2
        assert next(f for f in frames if isinstance(f, Goodbye)).reason == "the server is shutting down"
        resumed_at = max(i for i, f in enumerate(frames) if isinstance(f, Hello))
        after = [f.step for f in frames[resumed_at:] if isinstance(f, Step)]
        assert after == list(range(frames[resumed_at].steps_done, 12))
        assert isinstance(frames[-1], Goodbye) and any(isinstance(f, Results) for f in frames)
    finally:
        live.stop()


def test_refused_streams_raise_the_servers_problem(client: Client, server: LiveServer, ready_map: Map) -> None:
    with pytest.raises(NotFound) as unknown:
        next(iter(client.sessions.watch(987654)))
    assert "987654" in unknown.value.detail and unknown.value.status == 404
    with pytest.raises(NotFound):
        next(iter(client.experiments.watch(987654)))
    anonymous = Client(server.url, token="")
    session = client.sessions.create(ready_map, autostart=False, **QUICK)
    with pytest.raises(Unauthorized) as refused:
        next(iter(anonymous.sessions.watch(session)))
    assert "token" in refused.value.detail and refused.value.status == 401
    assert isinstance(next(iter(Client(server.url, TOKEN).sessions.watch(session))), Hello)
    session.delete()
