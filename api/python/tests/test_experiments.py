"""Experiments against the live server: create, watch, wait, tables (JSON and
CSV), Fig. 4, jobs, result files, cancel, resume, delete, the paper's defaults."""

from __future__ import annotations

import csv
import io
from pathlib import Path

import pytest

from conftest import QUICK_EXPERIMENT
from curio_client import (PAPER_LENGTHS, PAPER_PLANNERS, PAPER_RESTARTS, Client, Conflict, ExperimentUpdate,
                          Invalid, Map, NotFound, ProgressBar)
from curio_client.experiments import RESULT_FILES


def test_watch_then_tables_fig4_and_files(client: Client, ready_map: Map, tmp_path: Path) -> None:
    experiment = client.experiments.create(ready_map, seed=3, **QUICK_EXPERIMENT)
    jobs = 2 * QUICK_EXPERIMENT["restarts"]
    assert experiment.state in ("queued", "running") and experiment.jobs_total == jobs
    with experiment.watch() as stream:
        updates = [f for f in stream if isinstance(f, ExperimentUpdate)]
    assert updates[0].kind == "hello" and updates[-1].kind == "results" and updates[-1].state == "finished"
    progress = [u for u in updates if u.kind == "progress"]
    assert sorted(u.job for u in progress) == sorted(set(u.job for u in progress))  # each job once
    assert updates[-1].jobs_done == jobs and stream.ended
    done = experiment.wait(timeout_s=60)
    assert done.results_ready and set(done["links"]["results"]) == set(RESULT_FILES)

    runs = done.runs()
    assert len(runs["rows"]) == jobs * len(QUICK_EXPERIMENT["lengths"])
    table_csv = list(csv.DictReader(io.StringIO(client.experiments.runs_csv(done))))
    assert [r["planner"] for r in table_csv] == [r["planner"] for r in runs["rows"]]
    assert client.experiments.result_file(done, "runs.csv").decode() == client.experiments.runs_csv(done)

    aggregate = done.aggregate()
    assert len(aggregate["rows"]) == 2 * len(QUICK_EXPERIMENT["lengths"]) and "mi_truth_words" in aggregate["metrics"]
    assert client.experiments.aggregate_csv(done).startswith("map,planner,length,mi_truth_words_mean")

    fig4 = done.fig4_table()
    assert fig4.map == "mosaic" and fig4.planners == QUICK_EXPERIMENT["planners"]
    assert fig4.lengths == QUICK_EXPERIMENT["lengths"] and fig4.restarts() == QUICK_EXPERIMENT["restarts"]
    row = next(r for r in aggregate["rows"] if r["planner"] == "topic-perplexity" and r["length"] == 6)
    assert fig4["topic-perplexity", 6].mean == row["metrics"]["mi_truth_words"]["mean"]
    assert "topic-perplexity" in str(fig4) and "±" in str(fig4)
    assert client.experiments.fig4_table(done.id, metric="nmi_batch_cells").metric == "nmi_batch_cells"

    listed = client.experiments.jobs(done)
    assert len(listed) == jobs and all(j["done"] and len(j["start"]) == 2 for j in listed)
    assert done.id in [e.id for e in client.experiments.list()]
    plot = client.experiments.download(done, "mi_vs_truth.svg", tmp_path)
    assert plot.read_text().lstrip().startswith("<")
    with pytest.raises(Conflict):
        done.cancel()
    done.delete()
    with pytest.raises(NotFound):
        done.refresh()


def test_run_waits_with_progress_and_cancel_resume_delete(client: Client, ready_map: Map) -> None:
    log = io.StringIO()
    finished = client.experiments.run([ready_map], progress=ProgressBar(stream=log), seed=5, **QUICK_EXPERIMENT)
    assert finished.state == "finished" and "4/4 jobs" in log.getvalue()
    finished.delete()
    # The paper's design by default: 4 planners x 20 restarts, lengths up to 320.
    paper = client.experiments.create(ready_map, K=3, budget=2000)
    assert paper["planners"] == list(PAPER_PLANNERS) and paper["lengths"] == list(PAPER_LENGTHS)
    assert paper["restarts"] == PAPER_RESTARTS and paper.jobs_total == len(PAPER_PLANNERS) * PAPER_RESTARTS
    cancelled = paper.cancel()
    assert cancelled.state == "cancelled" and "resume" in cancelled["actions"]
    assert client.experiments.wait(paper, timeout_s=30).state == "cancelled"
    with paper.watch() as stream:  # a cancelled experiment's watch ends at its hello
        assert [f.kind for f in stream if isinstance(f, ExperimentUpdate)] == ["hello"]
    assert paper.resume().state in ("queued", "running")
    paper.delete()


def test_invalid_experiments_name_their_field(client: Client, ready_map: Map) -> None:
    with pytest.raises(Invalid) as bad:
        client.experiments.create(ready_map, **{**QUICK_EXPERIMENT, "lengths": [3, 0]})
    assert bad.value.field == "lengths[1]"
    with pytest.raises(Invalid) as unknown:
        client.experiments.create(ready_map, **QUICK_EXPERIMENT, steps=4)
    assert unknown.value.field == "steps"
    assert {p["name"] for p in client.experiment_parameters()["parameters"]} >= {"K", "budget", "alpha"}
