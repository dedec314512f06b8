"""Experiments: the paper's experiment as a server resource — planners ×
path lengths × restarts on one or more maps, run by the server's sweep engine
(``/api/experiments``)."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Dict, Iterable, List, Optional, Sequence, Union

from .errors import RunFailed
from .files import PathLike, save
from .progress import ProgressArg, progress_bar
from .records import Experiment, Ref, id_of
from .stream import EXPERIMENT_END_STATES, ExperimentStream
from .tables import Fig4Table, fig4_tables
from .transport import Transport
from .waiting import wait_until

#: The paper's four planners (ALGORITHM.md §6), compared in its Fig. 4.
PAPER_PLANNERS = ("random-walk", "stochastic-coverage", "word-perplexity", "topic-perplexity")
#: The paper's path lengths (§V: up to 320 ≈ 5·sqrt(cells)).
PAPER_LENGTHS = (20, 40, 80, 160, 320)
#: The paper's random starts per planner and length (also the server's default).
PAPER_RESTARTS = 20
#: A finished experiment's files (``/results/{file}``); the plots need values to draw.
RESULT_FILES = ("runs.csv", "runs.json", "aggregate.csv", "mi_vs_truth.png", "mi_vs_truth.svg",
                "mi_vs_batch.png", "mi_vs_batch.svg")
Planner = Union[str, Dict[str, Any]]


class Experiments:
    """``client.experiments``: every experiment route, and the stream."""

    def __init__(self, transport: Transport) -> None:
        self._t = transport

    def _experiment(self, data: Any) -> Experiment:
        return Experiment(data, self)

    def create(self, maps: Union[Ref, Iterable[Ref]], *, planners: Sequence[Planner] = PAPER_PLANNERS,
               lengths: Sequence[int] = PAPER_LENGTHS, restarts: Optional[int] = None,
               seed: Optional[int] = None, **params: Any) -> Experiment:
        """Starts an experiment (queued while another runs).

        Args:
            maps: one map or several (ids or records), each ready.
            planners: names, ``"name:key=value"`` variants, or
                ``{"planner": name, "planner_params": {...}}``; default the paper's four.
            lengths: path lengths, each run evaluated at every one; default the paper's.
            restarts: random starts per map × planner (the same start for every
                planner); default the server's, the paper's 20 (:data:`PAPER_RESTARTS`).
            seed: the sweep's seed (``curio sweep --seed``); default the server's, 1.
            **params: shared run parameters (``client.experiment_parameters()``):
                ``K``, ``alpha``, ``beta``, ``delta``, ``budget``, ``cell_px``...

        Raises:
            Invalid: (422) ``field`` names what (``lengths[2]``, ``planners[1].planner_params.gamma``).
            Conflict: (409) a map is not ready, or the server holds too many experiments.
            Busy: (503) too many active experiments, after the Retry-After waits.
        """
        refs = [maps] if isinstance(maps, (int, dict)) else list(maps)
        body: Dict[str, Any] = {"map_ids": [id_of(m) for m in refs], "planners": list(planners),
                                "lengths": list(lengths), **params}
        if restarts is not None:
            body["restarts"] = restarts
        if seed is not None:
            body["seed"] = seed
        return self._experiment(self._t.json("POST", "/api/experiments", json=body))

    def run(self, maps: Union[Ref, Iterable[Ref]], *, timeout_s: Optional[float] = None,
            progress: ProgressArg = False, **spec: Any) -> Experiment:
        """:meth:`create`, then :meth:`wait` until finished: the paper's
        experiment in one call. The result's :meth:`~Experiment.fig4_table`
        prints Fig. 4.

        Raises:
            RunFailed: it failed or was cancelled.
        """
        experiment = self.wait(self.create(maps, **spec), timeout_s=timeout_s, progress=progress)
        if experiment.state != "finished":
            raise RunFailed(f"experiment {experiment.id}", f"it was {experiment.state}", experiment)
        return experiment

    def get(self, experiment: Ref) -> Experiment:
        """One experiment: state, progress, ETA, actions, links."""
        return self._experiment(self._t.json("GET", f"/api/experiments/{id_of(experiment)}"))

    def list(self) -> List[Experiment]:
        """Every experiment the server holds, oldest first."""
        return [self._experiment(e) for e in self._t.json("GET", "/api/experiments")["experiments"]]

    def cancel(self, experiment: Ref) -> Experiment:
        """Cancels a queued or running experiment (finished jobs are kept)."""
        return self._experiment(self._t.json("POST", f"/api/experiments/{id_of(experiment)}/cancel"))

    def resume(self, experiment: Ref) -> Experiment:
        """Resumes a cancelled or failed experiment (finished jobs are kept, the rest rerun)."""
        return self._experiment(self._t.json("POST", f"/api/experiments/{id_of(experiment)}/resume"))

    def delete(self, experiment: Ref) -> None:
        """Deletes an experiment at once (its jobs in flight are cancelled)."""
        self._t.request("DELETE", f"/api/experiments/{id_of(experiment)}")

    def wait(self, experiment: Ref, *, timeout_s: Optional[float] = None, progress: ProgressArg = False) -> Experiment:
        """Waits until it has finished (with its result files written), been
        cancelled or failed, showing jobs done and the server's ETA.

        Raises:
            RunFailed: it failed (``error`` says why).
            WaitTimeout: *timeout_s* passed first.
        """
        def done(e: Experiment) -> bool:
            return e.state in EXPERIMENT_END_STATES and (e.state != "finished" or e.results_ready)

        def show(e: Experiment) -> "tuple[Optional[float], str, Optional[float]]":
            return (float(e["progress"]["fraction"]), f"{e.jobs_done}/{e.jobs_total} jobs, {e.state}", e.eta_s)

        record = wait_until(lambda: self.get(experiment), done, what=f"experiment {id_of(experiment)}",
                            timeout_s=timeout_s, show=show,
                            bar=progress_bar(progress, f"experiment {id_of(experiment)}"))
        if record.state == "failed":
            raise RunFailed(f"experiment {record.id}", str(record.get("error", "")), record)
        return record

    def watch(self, experiment: Ref, **options: Any) -> ExperimentStream:
        """The experiment's stream: an iterator of
        :class:`~curio_client.frames.ExperimentUpdate` frames, ending once it
        has finished, been cancelled or failed (``until_end=False``: when the
        server closes it)."""
        return ExperimentStream(self._t, id_of(experiment), **options)

    def runs(self, experiment: Ref) -> dict:
        """The runs table so far: ``{"columns", "rows"}``, a row per job and length."""
        return self._t.json("GET", f"/api/experiments/{id_of(experiment)}/runs")

    def runs_csv(self, experiment: Ref) -> str:
        """The runs table as CSV: `curio sweep`'s runs.csv, byte for byte, once finished."""
        return self._t.request("GET", f"/api/experiments/{id_of(experiment)}/runs", params={"format": "csv"}).text

    def aggregate(self, experiment: Ref) -> dict:
        """Mean, sd and n per map × planner × length: ``{"metrics", "rows"}``."""
        return self._t.json("GET", f"/api/experiments/{id_of(experiment)}/aggregate")

    def aggregate_csv(self, experiment: Ref) -> str:
        """The aggregate as CSV (``<metric>_mean,<metric>_sd,<metric>_n`` per metric)."""
        return self._t.request("GET", f"/api/experiments/{id_of(experiment)}/aggregate",
                               params={"format": "csv"}).text

    def jobs(self, experiment: Ref) -> List[dict]:
        """Every job (map × planner × restart) and, once done, its seed and start cell."""
        return self._t.json("GET", f"/api/experiments/{id_of(experiment)}/jobs")["jobs"]

    def fig4_table(self, experiment: Ref, metric: str = "mi_truth_words",
                   map: Optional[str] = None) -> Fig4Table:
        """Fig. 4 of the paper for one map of the experiment: *metric* (default
        MI with the ground truth per word) per planner and length, mean ± sd
        over restarts. *map* names the map (default: the first)."""
        record = experiment if isinstance(experiment, Experiment) else self.get(experiment)
        tables = fig4_tables(self.aggregate(record), metric, planners=record.get("planners"))
        if not tables:
            raise ValueError(f"experiment {record.id} has no {metric} values yet (no job finished, "
                             "or its maps have no labels)")
        if map is None:
            return tables[0]
        for table in tables:
            if table.map == map:
                return table
        raise ValueError(f"no map {map!r} in experiment {record.id}: {', '.join(t.map for t in tables)}")

    def result_file(self, experiment: Ref, name: str) -> bytes:
        """One result file's bytes (:data:`RESULT_FILES`; 409 until finished)."""
        return self._t.request("GET", f"/api/experiments/{id_of(experiment)}/results/{name}").content

    def download(self, experiment: Ref, name: str, to: PathLike) -> Path:
        """Writes one result file to *to* (a folder: the file keeps its name)."""
        response = self._t.request("GET", f"/api/experiments/{id_of(experiment)}/results/{name}", stream=True)
        return save(response, to, name)
