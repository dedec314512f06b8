"""The client: one server, its maps, sessions and experiments, and the
catalogue routes (health, version, planners, parameters, the contract)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, List, Optional

from ._version import __version__
from .config import API_VERSION
from .experiments import Experiments
from .maps import Maps
from .sessions import Sessions
from .transport import Transport


@dataclass(frozen=True)
class Version:
    """Who is talking: the server's version, the API version it speaks, this
    client's, the API version this client was written for, and the server's
    Gibbs kernel."""

    server: str
    api: str
    client: str
    client_api: str
    kernel: str

    @property
    def compatible(self) -> bool:
        """The server speaks the API version this client was written for."""
        return self.api == self.client_api


class Client:
    """A Curio server, from Python.

    Args:
        server: its URL; default ``$CURIO_SERVER``, else ``http://127.0.0.1:8080``.
        token: its access token (a server started with ``--token``); default
            ``$CURIO_TOKEN``. Reads need none; changes and streams do.
        timeout_s: seconds to wait for one answer.
        retry_busy_s: how long to keep retrying, as ``Retry-After`` asks, when a
            limit is reached (503), before raising :class:`~curio_client.errors.Busy`.

    Attributes:
        maps, sessions, experiments: the routes of each resource.

    Example, the paper's experiment on your own map::

        from curio_client import Client
        client = Client()
        my_map = client.maps.upload("map.png", labels="labels.png")
        print(client.experiments.run(my_map, progress=True).fig4_table())
    """

    def __init__(self, server: Optional[str] = None, token: Optional[str] = None, *,
                 timeout_s: float = 60.0, retry_busy_s: float = 120.0) -> None:
        self.transport = Transport(server, token, timeout=timeout_s, retry_busy_s=retry_busy_s)
        self.maps = Maps(self.transport)
        self.sessions = Sessions(self.transport)
        self.experiments = Experiments(self.transport)

    @property
    def server(self) -> str:
        """The server's base URL."""
        return self.transport.base_url

    def health(self) -> dict:
        """``/api/health``: status, stored maps, whether stored sessions are
        rebuilt yet (``sessions_restored``), versions, kernel."""
        return self.transport.json("GET", "/api/health")

    def version(self) -> Version:
        """The server's and the API's versions beside this client's."""
        h = self.health()
        return Version(str(h["version"]), str(h["api_version"]), __version__, API_VERSION, str(h.get("kernel", "")))

    def planners(self) -> List[dict]:
        """Every planner with its declared parameters and their ranges."""
        return self.transport.json("GET", "/api/planners")["planners"]

    def session_parameters(self) -> List[dict]:
        """Every session parameter with its default and range, as sessions check them."""
        return self.transport.json("GET", "/api/session-parameters")["parameters"]

    def experiment_parameters(self) -> dict:
        """What experiments take: their list fields, shared parameters, and each planner's own."""
        return self.transport.json("GET", "/api/experiment-parameters")

    def openapi(self) -> str:
        """The API's contract, api/openapi.yaml, as the server serves it."""
        return self.transport.request("GET", "/api/openapi.yaml").text

    def metrics(self) -> str:
        """Prometheus text metrics."""
        return self.transport.request("GET", "/api/metrics").text

    def close(self) -> None:
        """Closes the pooled HTTP connections."""
        self.transport.close()

    def __enter__(self) -> "Client":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def __repr__(self) -> str:
        return f"Client({self.server!r})"
