"""Fixtures: one live server with an access token for the whole run, a small
labelled map on it, and a client that talks to it. Tests that need a server
of their own (limits, restarts) start one with :class:`LiveServer`."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent))  # curio_client from this tree, before any installed copy

from live_server import LiveServer, MapFiles, make_mosaic  # noqa: E402

from curio_client import Client, Map  # noqa: E402

TOKEN = "test-token-7f3a"


@pytest.fixture(scope="session")
def workdir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("curio-client")


@pytest.fixture(scope="session")
def mosaic(workdir: Path) -> MapFiles:
    return make_mosaic(workdir / "mosaic")


@pytest.fixture(scope="session")
def server(workdir: Path):  # type: ignore[no-untyped-def]
    with LiveServer(workdir / "server", token=TOKEN) as live:
        yield live


@pytest.fixture(scope="session")
def client(server: LiveServer) -> Client:
    with Client(server.url, TOKEN) as c:
        yield c


@pytest.fixture(scope="session")
def ready_map(client: Client, mosaic: MapFiles) -> Map:
    """The mosaic with its labels, words extracted; tests must not delete it."""
    return client.maps.upload(mosaic.image, name="mosaic.png", labels=mosaic.labels)


#: A session that takes a moment, not minutes: small budget, few topics.
QUICK = {"steps": 6, "budget": 2000, "K": 3, "period_ms": 0}
#: An experiment of the same kind: two planners, two lengths, two restarts.
QUICK_EXPERIMENT = {"planners": ["random-walk", "topic-perplexity"], "lengths": [3, 6], "restarts": 2,
                    "budget": 2000, "K": 3, "batch_sweeps": 5}
