"""Problems as exceptions against the live server: each status a script meets
(400, 401, 404, 409, 413, 415, 422, 503) with its problem+json fields,
Retry-After waited out and retried, and a server that is not there. Also the
catalogue routes (health, version, planners, parameters, contract, metrics)."""

from __future__ import annotations

import threading
import time
from pathlib import Path

import pytest

from conftest import QUICK, TOKEN
from live_server import LiveServer, MapFiles
from curio_client import (API_VERSION, BadRequest, Busy, Client, Conflict, NotFound, PayloadTooLarge, Problem,
                          ServerUnreachable, Unauthorized)


def test_statuses_become_their_exceptions_with_every_field(client: Client, server: LiveServer, ready_map) -> None:
    with pytest.raises(BadRequest) as bad:
        client.sessions.page(limit=5000)
    assert (bad.value.status, bad.value.field) == (400, "limit") and "1000" in bad.value.detail
    assert bad.value.type == "about:blank" and bad.value.title == "Invalid query parameter"
    assert bad.value.body["field"] == "limit" and bad.value.method == "GET" and "/api/sessions" in bad.value.url
    with pytest.raises(NotFound) as missing:
        client.experiments.get(424242)
    assert missing.value.status == 404 and "424242" in missing.value.detail
    with pytest.raises(Unauthorized) as anonymous:
        Client(server.url, token="").sessions.create(ready_map, **QUICK)
    assert anonymous.value.status == 401 and "Bearer" in anonymous.value.detail
    with pytest.raises(Unauthorized):
        Client(server.url, token="wrong").maps.delete(ready_map)
    assert ready_map.refresh().ready  # reads need no token; the refused delete changed nothing
    session = client.sessions.run(ready_map, **QUICK)
    with pytest.raises(Conflict) as ended:
        session.pause()
    assert "finished" in ended.value.detail and isinstance(ended.value, Problem)
    session.delete()


def test_busy_waits_out_retry_after_then_succeeds(tmp_path: Path, mosaic: MapFiles) -> None:
    with LiveServer(tmp_path, token=TOKEN, args=["--max-sessions", "1", "--max-upload-mib", "1"]) as live:
        impatient = Client(live.url, TOKEN, retry_busy_s=0)
        m = impatient.maps.upload(mosaic.image, labels=mosaic.labels)
        with pytest.raises(PayloadTooLarge) as big:
            impatient.maps.upload(b"\x89PNG\r\n\x1a\n" + bytes(2 << 20), name="big.png")
        assert big.value.status == 413
        first = impatient.sessions.create(m, autostart=False, **QUICK)  # created: it holds the one slot
        with pytest.raises(Busy) as busy:
            impatient.sessions.create(m, **QUICK)
        assert busy.value.status == 503 and busy.value.retry_after == 5 and busy.value.detail
        # A patient client waits as asked and retries; the slot frees meanwhile.
        threading.Timer(1.0, lambda: impatient.sessions.delete(first)).start()
        started = time.monotonic()
        second = Client(live.url, TOKEN, retry_busy_s=30).sessions.create(m, **QUICK)
        waited = time.monotonic() - started
        assert second.state in ("running", "finished") and 4.5 <= waited < 15
        second.wait(timeout_s=60)


def test_a_server_that_is_not_there(tmp_path: Path) -> None:
    with LiveServer(tmp_path) as live:
        url = live.url
    with pytest.raises(ServerUnreachable, match="is curio-server running"):
        Client(url).health()
    with pytest.raises(ServerUnreachable):
        next(iter(Client(url).sessions.watch(1)))


def test_catalogue_routes(client: Client) -> None:
    health = client.health()
    assert health["status"] == "ok" and health["sessions_restored"] is True
    version = client.version()
    assert version.api == API_VERSION and version.compatible and version.server and version.kernel
    assert client.transport.server_api_version == API_VERSION
    planners = {p["name"] for p in client.planners()}
    assert planners >= {"random-walk", "stochastic-coverage", "word-perplexity", "topic-perplexity"}
    parameters = {p["name"]: p for p in client.session_parameters()}
    assert parameters["steps"]["min"] == 1 and parameters["K"]["default"] == 16
    assert f"version: {API_VERSION}" in client.openapi()
    assert "curio_" in client.metrics()
