"""Where a download goes: a file path, or a folder that gets the file under
its own name."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Union

import requests

PathLike = Union[str, "os.PathLike[str]"]


def destination(to: PathLike, name: str) -> Path:
    """*to* itself, or *to*/*name* when *to* is a folder."""
    path = Path(to)
    return path / name if path.is_dir() else path


def save(response: requests.Response, to: PathLike, name: str) -> Path:
    """Writes a response's body to :func:`destination` in chunks and returns the path."""
    path = destination(to, name)
    with open(path, "wb") as out:
        for chunk in response.iter_content(1 << 16):
            out.write(chunk)
    return path
