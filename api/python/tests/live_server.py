"""A real curio-server for tests: a free loopback port, a fresh data folder,
the tree's web client and dictionaries, stopped (and restartable on the same
port and data) by the test. Also the small labelled maps the tests upload,
made by ``curio mosaic`` from the texture photographs scripts/fetch-data.sh
fetches (var/data/textures): real imagery, exact labels, 192 px square.

Shared by the client's tests and the docs' example test (tests/api/).
The binaries and the source tree come from the environment:
``CURIO_SERVER_BIN``, ``CURIO_BIN``, ``CURIO_SOURCE_DIR`` (CTest sets them).
"""

from __future__ import annotations

import os
import re
import subprocess
import time
from dataclasses import dataclass
from pathlib import Path
from typing import List, Optional, Sequence

SOURCE_DIR = Path(os.environ.get("CURIO_SOURCE_DIR", Path(__file__).resolve().parents[3]))
SERVER_BIN = Path(os.environ.get("CURIO_SERVER_BIN", SOURCE_DIR / "build" / "server" / "curio-server"))
CURIO_BIN = Path(os.environ.get("CURIO_BIN", SOURCE_DIR / "build" / "tools" / "curio" / "curio"))
TEXTURES = SOURCE_DIR / "var" / "data" / "textures"
MOSAIC_TEXTURES = ("Plant_leaves.pat", "Water_ice.pat", "Stone_granite1.pat")


@dataclass(frozen=True)
class MapFiles:
    image: Path
    labels: Path


def make_mosaic(out: Path, seed: int = 2, cells: int = 12) -> MapFiles:
    """A texture mosaic of three of GIMP's photographs with its exact labels."""
    missing = [t for t in MOSAIC_TEXTURES if not (TEXTURES / t).is_file()]
    if missing:
        raise RuntimeError(f"missing {TEXTURES}/{missing[0]}: run scripts/fetch-data.sh")
    subprocess.run([str(CURIO_BIN), "mosaic", "--textures", *[str(TEXTURES / t) for t in MOSAIC_TEXTURES],
                    "--cols", str(cells), "--rows", str(cells), "--cell-px", "16", "--world-alpha", "0.01",
                    "--seed", str(seed), "--out", str(out)], check=True, stdout=subprocess.DEVNULL)
    return MapFiles(out / "mosaic.png", out / "labels.png")


class LiveServer:
    """One curio-server process over *workdir*/data."""

    def __init__(self, workdir: Path, *, token: Optional[str] = None, args: Sequence[str] = ()) -> None:
        self.workdir = Path(workdir)
        self.workdir.mkdir(parents=True, exist_ok=True)
        self.token = token
        self.args: List[str] = list(args)
        self.port = 0
        self.url = ""
        self.process: Optional[subprocess.Popen] = None
        self.log_path = self.workdir / "server.log"

    def start(self, timeout_s: float = 20.0) -> "LiveServer":
        """Starts it (on the port it had before, after a :meth:`stop`) and waits for its address."""
        command = [str(SERVER_BIN), "--port", str(self.port), "--data", str(self.workdir / "data"),
                   "--static", str(SOURCE_DIR / "web"), "--vocab", str(SOURCE_DIR / "data" / "vocab"),
                   "--log-level", "warn", *self.args]
        if self.token:
            command += ["--token", self.token]
        env = {k: v for k, v in os.environ.items() if k != "CURIO_TOKEN"}
        env["CURIO_CACHE_DIR"] = str(self.workdir / "cache")
        log = open(self.log_path, "a")
        start = log.tell()
        self.process = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, env=env)
        log.close()
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            text = self.log_path.read_text()[start:]
            found = re.search(r"listening on (http://127\.0\.0\.1:(\d+))", text)
            if found:
                self.url, self.port = found.group(1), int(found.group(2))
                return self
            if self.process.poll() is not None:
                raise RuntimeError(f"curio-server exited {self.process.returncode}:\n{text}")
            time.sleep(0.02)
        self.stop()
        raise RuntimeError(f"curio-server did not start within {timeout_s} s:\n{self.log_path.read_text()}")

    def stop(self) -> None:
        """Stops it as an operator would (SIGTERM: viewers get a goodbye)."""
        if self.process is not None and self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        self.process = None

    def restart(self) -> None:
        self.stop()
        self.start()

    def __enter__(self) -> "LiveServer":
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()
