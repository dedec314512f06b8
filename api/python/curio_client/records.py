"""Maps, sessions and experiments as the server describes them.

Each record is a ``dict`` holding exactly the JSON the server sent (the
fields api/openapi.yaml names, nothing renamed or copied), so it prints,
serialises and indexes as the API's own documents do: ``session["params"]["K"]``.
A few properties read the fields scripts use most, and each record knows the
client it came from, so ``session.wait()`` means ``client.sessions.wait(session)``.
Anywhere an id is taken, a record works too.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Mapping, Optional, Union

if TYPE_CHECKING:  # pragma: no cover
    from .experiments import Experiments
    from .maps import Maps
    from .sessions import Sessions

#: An id, or a record with an "id".
Ref = Union[int, Mapping[str, Any]]

SESSION_END_STATES = ("finished", "failed")


def id_of(ref: Ref) -> int:
    """The id of *ref* (an int, or a record with an ``id``)."""
    if isinstance(ref, Mapping):
        return int(ref["id"])
    if isinstance(ref, bool) or not isinstance(ref, int):
        raise TypeError(f"expected an id or a record with an 'id', got {ref!r}")
    return ref


class Record(dict):
    """A resource's JSON, with the client it came from."""

    def __init__(self, data: Mapping[str, Any], api: Any = None) -> None:
        super().__init__(data)
        self._api = api

    @property
    def id(self) -> int:
        return int(self["id"])

    def _summary(self) -> str:
        return f"id={self.get('id')}"

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self._summary()})"


class Map(Record):
    """A map (``GET /api/maps/{id}``)."""

    _api: "Maps"

    @property
    def name(self) -> str:
        return str(self["name"])

    @property
    def status(self) -> str:
        """extracting, ready or failed."""
        return str(self["status"])

    @property
    def ready(self) -> bool:
        return self.status == "ready"

    @property
    def has_labels(self) -> bool:
        return bool(self.get("has_labels"))

    def refresh(self) -> "Map":
        return self._api.get(self)

    def wait(self, **options: Any) -> "Map":
        """Waits until its words are extracted (:meth:`Maps.wait_ready`)."""
        return self._api.wait_ready(self, **options)

    def delete(self, with_sessions: bool = False) -> None:
        self._api.delete(self, with_sessions=with_sessions)

    def _summary(self) -> str:
        return f"id={self.get('id')}, name={self.get('name')!r}, status={self.get('status')!r}"


class Session(Record):
    """An exploration session (``GET /api/sessions/{id}``)."""

    _api: "Sessions"

    @property
    def state(self) -> str:
        """created, running, paused, finished, failed or interrupted."""
        return str(self["state"])

    @property
    def steps_done(self) -> int:
        return int(self["steps_done"])

    @property
    def ended(self) -> bool:
        return self.state in SESSION_END_STATES

    @property
    def results_ready(self) -> bool:
        return bool(self.get("results_ready"))

    def refresh(self) -> "Session":
        return self._api.get(self)

    def start(self) -> "Session":
        return self._api.start(self)

    def pause(self) -> "Session":
        return self._api.pause(self)

    def resume(self) -> "Session":
        return self._api.resume(self)

    def step(self) -> "Session":
        return self._api.step(self)

    def stop(self) -> "Session":
        return self._api.stop(self)

    def wait(self, **options: Any) -> "Session":
        """Waits for its results (:meth:`Sessions.wait`)."""
        return self._api.wait(self, **options)

    def results(self) -> dict:
        """Its summary.json."""
        return self._api.results(self)

    def watch(self, **options: Any):  # type: ignore[no-untyped-def]
        """Its stream (:meth:`Sessions.watch`)."""
        return self._api.watch(self, **options)

    def delete(self) -> None:
        self._api.delete(self)

    def _summary(self) -> str:
        return (f"id={self.get('id')}, map_id={self.get('map_id')}, state={self.get('state')!r}, "
                f"steps_done={self.get('steps_done')}")


class Experiment(Record):
    """An experiment (``GET /api/experiments/{id}``)."""

    _api: "Experiments"

    @property
    def state(self) -> str:
        """queued, running, finished, cancelled or failed."""
        return str(self["state"])

    @property
    def jobs_done(self) -> int:
        return int(self["progress"]["jobs_done"])

    @property
    def jobs_total(self) -> int:
        return int(self["progress"]["jobs_total"])

    @property
    def eta_s(self) -> Optional[float]:
        return self.get("eta_s")

    @property
    def results_ready(self) -> bool:
        return bool(self.get("results_ready"))

    def refresh(self) -> "Experiment":
        return self._api.get(self)

    def wait(self, **options: Any) -> "Experiment":
        return self._api.wait(self, **options)

    def watch(self, **options: Any):  # type: ignore[no-untyped-def]
        return self._api.watch(self, **options)

    def cancel(self) -> "Experiment":
        return self._api.cancel(self)

    def resume(self) -> "Experiment":
        return self._api.resume(self)

    def delete(self) -> None:
        self._api.delete(self)

    def runs(self) -> dict:
        return self._api.runs(self)

    def aggregate(self) -> dict:
        return self._api.aggregate(self)

    def fig4_table(self, metric: str = "mi_truth_words"):  # type: ignore[no-untyped-def]
        """The paper's Fig. 4 as a table (:meth:`Experiments.fig4_table`)."""
        return self._api.fig4_table(self, metric=metric)

    def _summary(self) -> str:
        progress = self.get("progress", {})
        return (f"id={self.get('id')}, state={self.get('state')!r}, "
                f"jobs={progress.get('jobs_done')}/{progress.get('jobs_total')}")
