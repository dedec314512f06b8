"""Maps: upload an image (and its ground-truth labels), wait for its words,
list, read, delete, and fetch its pictures (``/api/maps``)."""

from __future__ import annotations

import os
from pathlib import Path
from typing import IO, Any, Callable, List, Optional, Union

from .errors import RunFailed
from .files import PathLike, save
from .progress import ProgressArg, progress_bar
from .records import Map, Ref, id_of
from .transport import Body, Transport
from .waiting import wait_until

#: An image to upload: a path, or the file's bytes.
Image = Union[str, "os.PathLike[str]", bytes]

_TYPES = {".png": "image/png", ".jpg": "image/jpeg", ".jpeg": "image/jpeg", ".tif": "image/tiff",
          ".tiff": "image/tiff"}
PICTURES = ("image", "thumbnail", "preview")


def _body(image: Image) -> "tuple[Body, str]":
    """The request body for *image* and its content type (the server reads the
    bytes themselves; the type is for proxies and logs)."""
    if isinstance(image, (bytes, bytearray)):
        head = bytes(image[:4])
        kind = ("image/png" if head.startswith(b"\x89PNG") else "image/jpeg" if head.startswith(b"\xff\xd8")
                else "image/tiff" if head[:2] in (b"II", b"MM") else "application/octet-stream")
        return bytes(image), kind
    path = Path(image)
    if not path.is_file():
        raise FileNotFoundError(f"no file {path}")
    opener: Callable[[], IO[bytes]] = lambda: open(path, "rb")  # noqa: E731 - reopened per attempt
    return opener, _TYPES.get(path.suffix.lower(), "application/octet-stream")


class Maps:
    """``client.maps``: every map route."""

    def __init__(self, transport: Transport) -> None:
        self._t = transport

    def _map(self, data: Any) -> Map:
        return Map(data, self)

    def upload(self, image: Image, *, name: Optional[str] = None, labels: Optional[Image] = None,
               wait: bool = True, timeout_s: Optional[float] = None, progress: ProgressArg = False) -> Map:
        """Uploads a map image (PNG, JPEG or TIFF) and, optionally, its ground-truth labels.

        Args:
            image: a path, or the image's bytes (then *name* is required).
            name: the map's name (default: the file's name). Experiments name a
                map in their tables by this name without its extension.
            labels: a label image of the same size, each grey or RGB value a class.
            wait: return once its words are extracted (``ready``), as a session
                or an experiment needs; ``False`` returns at once (``extracting``).
            timeout_s, progress: as for :meth:`wait_ready`.

        Raises:
            Problem: 413 (too large), 415 (not an image), 422 (corrupt, too small,
                labels of another size), 400 (no name).
            RunFailed: word extraction failed.
        """
        if name is None:
            if isinstance(image, (bytes, bytearray)):
                raise ValueError("an upload from bytes needs a name=")
            name = Path(image).name
        body, kind = _body(image)
        record = self._map(self._t.json("POST", "/api/maps", params={"name": name}, body=body, content_type=kind))
        if labels is not None:
            record = self.set_labels(record, labels)
        if wait:
            record = self.wait_ready(record, timeout_s=timeout_s, progress=progress)
        return record

    def set_labels(self, map: Ref, labels: Image) -> Map:
        """Uploads (or replaces) a map's ground-truth label image."""
        body, kind = _body(labels)
        return self._map(self._t.json("PUT", f"/api/maps/{id_of(map)}/labels", body=body, content_type=kind))

    def get(self, map: Ref) -> Map:
        """One map: status, extraction progress, words summary, links."""
        return self._map(self._t.json("GET", f"/api/maps/{id_of(map)}"))

    def list(self) -> List[Map]:
        """Every stored map."""
        return [self._map(m) for m in self._t.json("GET", "/api/maps")["maps"]]

    def find(self, name: str) -> Optional[Map]:
        """The newest map called *name*, or ``None``."""
        named = [m for m in self.list() if m.name == name]
        return max(named, key=lambda m: m.id) if named else None

    def delete(self, map: Ref, *, with_sessions: bool = False) -> None:
        """Deletes a map. A map that sessions use is a 409
        (:class:`~curio_client.errors.Conflict`) unless *with_sessions*."""
        self._t.request("DELETE", f"/api/maps/{id_of(map)}",
                        params={"with_sessions": "true"} if with_sessions else None)

    def wait_ready(self, map: Ref, *, timeout_s: Optional[float] = None, progress: ProgressArg = False) -> Map:
        """Waits until the map's words are extracted.

        Raises:
            RunFailed: extraction failed (``error`` says why).
            WaitTimeout: *timeout_s* passed first.
        """
        first = map if isinstance(map, Map) else None
        record = wait_until(lambda: self.get(map), lambda m: m.status != "extracting",
                            what=f"map {id_of(map)}'s words", timeout_s=timeout_s, first=first,
                            bar=progress_bar(progress, f"map {id_of(map)} words"),
                            show=lambda m: (float(m.get("progress", 0)), m.status, None))
        if record.status == "failed":
            raise RunFailed(f"word extraction of map {record.id}", str(record.get("error", "")), record)
        return record

    def picture(self, map: Ref, which: str = "image") -> bytes:
        """The uploaded image as uploaded (``image``), or the PNG ``thumbnail``
        (≤ 256 px) or JPEG ``preview`` (≤ 2048 px) made once it is ready."""
        if which not in PICTURES:
            raise ValueError(f"which is one of {', '.join(PICTURES)}, not {which!r}")
        return self._t.request("GET", f"/api/maps/{id_of(map)}/{which}").content

    def download(self, map: Ref, which: str, to: PathLike) -> Path:
        """Writes :meth:`picture` to *to* (a folder: ``map-{id}-{which}.png`` or
        ``.jpg`` or ``.tif`` in it) and returns its path."""
        if which not in PICTURES:
            raise ValueError(f"which is one of {', '.join(PICTURES)}, not {which!r}")
        response = self._t.request("GET", f"/api/maps/{id_of(map)}/{which}", stream=True)
        kind = response.headers.get("Content-Type", "").split(";")[0].strip()
        extension = next((e for e, t in _TYPES.items() if t == kind), "")
        return save(response, to, f"map-{id_of(map)}-{which}{extension}")

    def comparison(self, map: Ref) -> dict:
        """Every session on the map with its state and, when finished, its MI/NMI figures."""
        return self._t.json("GET", f"/api/maps/{id_of(map)}/comparison")
