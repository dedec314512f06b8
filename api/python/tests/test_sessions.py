"""Sessions against the live server: create, every action, wait, results and
downloads, cells, the period, listing with filters and pages, delete."""

from __future__ import annotations

import csv
import io
import json
import time
import zipfile
from pathlib import Path

import pytest

from conftest import QUICK
from curio_client import Client, Conflict, Invalid, Map, NotFound, ProgressBar
from curio_client.sessions import RESULT_FILES


def test_a_created_session_steps_starts_pauses_resumes_and_stops(client: Client, ready_map: Map) -> None:
    s = client.sessions.create(ready_map, autostart=False, **{**QUICK, "steps": 100000, "period_ms": 50})
    assert s.state == "created" and set(s["actions"]) == {"start", "step", "stop"}
    with pytest.raises(Conflict) as refused:
        s.resume()
    assert "start" in refused.value.detail  # names the actions allowed now
    running = s.start()
    assert running.state == "running" and "pause" in running["actions"]
    paused = s.pause()
    assert paused.state == "paused" and "resume" in paused["actions"]
    assert s.resume().state == "running"
    changed = client.sessions.set_period(s, 0)
    assert changed["params"]["period_ms"] == 0
    while s.refresh().steps_done == 0:  # a stop before any step has no results to compute
        time.sleep(0.02)
    stopped = s.stop()
    assert stopped.state == "finished" and stopped["finished_at"]
    done = s.wait(timeout_s=60)
    assert done.results_ready and 1 <= done.steps_done < 100000
    s.delete()
    with pytest.raises(NotFound):
        s.refresh()


def test_single_steps_leave_a_session_paused(client: Client, ready_map: Map) -> None:
    s = client.sessions.create(ready_map, autostart=False, **QUICK)
    for n in (1, 2):
        s.step()
        for _ in range(500):  # the step runs on a worker
            stepped = s.refresh()
            if stepped.steps_done == n:
                break
            time.sleep(0.02)
        assert stepped.steps_done == n and stepped.state == "paused"
    assert s.resume().state == "running"
    assert s.wait(timeout_s=60).steps_done == QUICK["steps"]
    s.delete()


def test_run_waits_for_results_and_every_download_matches(client: Client, ready_map: Map, tmp_path: Path) -> None:
    log = io.StringIO()
    s = client.sessions.run(ready_map, planner="random-walk", seed=4, progress=ProgressBar(stream=log), **QUICK)
    assert s.results_ready and s.steps_done == QUICK["steps"] and "6/6 steps" in log.getvalue()
    summary = s.results()
    assert summary["steps"] == QUICK["steps"] and summary["source"]["session"] == s.id
    assert summary["parameters"]["planner"] == "random-walk" and summary["parameters"]["seed"] == 4
    path = list(csv.reader(io.StringIO(client.sessions.result_file(s, "path.csv").decode())))
    assert len(path) == QUICK["steps"] + 1  # a header and a row per step
    for name in ("labelling.png", "path.png", "truth.png"):
        assert client.sessions.result_file(s, name).startswith(b"\x89PNG")
    model = client.sessions.download(s, "model.curio", tmp_path)
    assert model.name == "model.curio" and model.stat().st_size > 0
    archive = client.sessions.results_zip(s, tmp_path)
    assert archive.name == f"session-{s.id}-results.zip"  # type: ignore[union-attr]
    with zipfile.ZipFile(archive) as z:  # type: ignore[arg-type]
        assert sorted(z.namelist()) == sorted(f"session-{s.id}/{f}" for f in RESULT_FILES)
        assert json.loads(z.read(f"session-{s.id}/summary.json")) == summary
    assert client.sessions.results_zip(s)[:2] == b"PK"  # type: ignore[index]
    cell = client.sessions.cell(s, *summary["path"][0])
    assert cell["visits"] >= 1 and cell["words"] > 0 and len(cell["topic_counts"]) == QUICK["K"]


def test_listing_filters_and_pages(client: Client, ready_map: Map) -> None:
    made = [client.sessions.create(ready_map, planner="lawnmower", **QUICK) for _ in range(3)]
    for s in made:
        s.wait(timeout_s=60)
    mine = [s.id for s in client.sessions.iter(map=ready_map, planner="lawnmower", page_size=1)]
    assert mine == [s.id for s in made]
    page = client.sessions.page(map=ready_map, planner="lawnmower", limit=2)
    assert len(page["sessions"]) == 2 and page["next_cursor"] and "cursor=" in page["next"]
    assert "last_step" not in page["sessions"][0]
    full = client.sessions.page(map=ready_map, planner="lawnmower", limit=1, last_step=True)
    assert full["sessions"][0]["last_step"]["step"] == QUICK["steps"] - 1
    finished = client.sessions.list(map=ready_map, state="finished", planner="lawnmower")
    assert [s.id for s in finished] == [s.id for s in made]
    for s in made:
        s.delete()


def test_invalid_parameters_name_their_field(client: Client, ready_map: Map) -> None:
    with pytest.raises(Invalid) as bad:
        client.sessions.create(ready_map, **{**QUICK, "K": 0})
    assert bad.value.status == 422 and bad.value.field == "K"
    with pytest.raises(Invalid) as unknown:
        client.sessions.create(ready_map, planner="teleport")
    assert unknown.value.field == "planner"
    with pytest.raises(ValueError):
        client.sessions.control(1, "fly")
