"""Maps against the live server: upload with labels, wait, list, get, pictures,
comparison, delete."""

from __future__ import annotations

import io
from pathlib import Path

import pytest

from conftest import QUICK
from live_server import MapFiles
from curio_client import Client, Conflict, Invalid, Map, NotFound, ProgressBar, UnsupportedMedia


def test_upload_with_labels_waits_until_ready(ready_map: Map, mosaic: MapFiles) -> None:
    assert ready_map.ready and ready_map.has_labels and ready_map.name == "mosaic.png"
    assert ready_map["width"] == ready_map["height"] == 192
    assert ready_map["words"] > 0 and ready_map["words_summary"]["cells"] == 144
    assert ready_map["file_bytes"] == mosaic.image.stat().st_size


def test_upload_without_waiting_then_wait_with_a_progress_bar(client: Client, mosaic: MapFiles) -> None:
    record = client.maps.upload(mosaic.image.read_bytes(), name="bytes.png", wait=False)
    assert record.status in ("extracting", "ready") and record.name == "bytes.png"
    log = io.StringIO()
    ready = record.wait(progress=ProgressBar(stream=log), timeout_s=60)
    assert ready.ready and not ready.has_labels
    assert f"map {record.id} words" in log.getvalue() and "100%" in log.getvalue()
    labelled = client.maps.set_labels(ready, mosaic.labels)
    assert labelled.has_labels
    client.maps.delete(ready)
    with pytest.raises(NotFound):
        client.maps.get(ready.id)


def test_list_get_find_and_pictures(client: Client, ready_map: Map, mosaic: MapFiles, tmp_path: Path) -> None:
    assert ready_map.id in [m.id for m in client.maps.list()]
    assert client.maps.get(ready_map.id) == ready_map.refresh()
    assert client.maps.find("mosaic.png").id >= ready_map.id  # type: ignore[union-attr]
    assert client.maps.find("no such map") is None
    assert client.maps.picture(ready_map) == mosaic.image.read_bytes()
    assert client.maps.picture(ready_map, "thumbnail").startswith(b"\x89PNG")
    saved = client.maps.download(ready_map, "preview", tmp_path / "preview.jpg")
    assert saved.read_bytes().startswith(b"\xff\xd8")
    with pytest.raises(ValueError):
        client.maps.picture(ready_map, "poster")


def test_bad_uploads_are_problems_with_their_fields(client: Client, mosaic: MapFiles) -> None:
    with pytest.raises(UnsupportedMedia) as refused:
        client.maps.upload(b"hello, not an image", name="text.png")
    assert refused.value.status == 415 and "PNG, JPEG or TIFF" in refused.value.detail
    with pytest.raises(Invalid) as corrupt:
        client.maps.upload(mosaic.image.read_bytes()[:200], name="cut.png")
    assert corrupt.value.status == 422 and corrupt.value.title
    with pytest.raises(ValueError, match="needs a name"):
        client.maps.upload(b"\x89PNG")
    with pytest.raises(FileNotFoundError):
        client.maps.upload("/no/such/map.png")


def test_a_map_with_sessions_is_deleted_only_with_them(client: Client, mosaic: MapFiles) -> None:
    doomed = client.maps.upload(mosaic.image, name="doomed.png", labels=mosaic.labels)
    session = client.sessions.run(doomed, **QUICK)
    comparison = client.maps.comparison(doomed)
    assert comparison["map_id"] == doomed.id and [s["id"] for s in comparison["sessions"]] == [session.id]
    assert comparison["sessions"][0]["vs_truth"]["words"]["mi_bits"] >= 0
    with pytest.raises(Conflict) as conflict:
        doomed.delete()
    assert "with_sessions=true" in conflict.value.detail
    doomed.delete(with_sessions=True)
    with pytest.raises(NotFound):
        client.sessions.get(session)
