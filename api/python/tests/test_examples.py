"""The examples in api/python/examples/, run as a user runs them (their own
process, the server and token from the environment), and the package as
pip installs it."""

from __future__ import annotations

import importlib.util
import os
import shutil
import subprocess
import sys
from pathlib import Path

from conftest import TOKEN
from live_server import LiveServer, MapFiles
from curio_client import Client, Map

PACKAGE = Path(__file__).resolve().parents[1]
EXAMPLES = PACKAGE / "examples"


def run_example(server: LiveServer, name: str, *args: str, timeout: float = 120) -> subprocess.CompletedProcess:
    env = dict(os.environ, CURIO_SERVER=server.url, CURIO_TOKEN=TOKEN, PYTHONDONTWRITEBYTECODE="1")
    return subprocess.run([sys.executable, str(EXAMPLES / name), *args], env=env, capture_output=True, text=True,
                          timeout=timeout)


def test_paper_experiment_prints_the_fig4_table_and_saves_its_files(server: LiveServer, mosaic: MapFiles,
                                                                    tmp_path: Path) -> None:
    done = run_example(server, "paper_experiment.py", str(mosaic.image), str(mosaic.labels), "--lengths", "4,8",
                       "--restarts", "2", "--budget", "2000", "-K", "3", "--out", str(tmp_path))
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert "MI with the ground truth" in lines[0] and "mean ± sd over 2 restarts" in lines[0]
    assert lines[2].split() == ["planner", "4", "steps", "8", "steps"]
    rows = {line.split()[0]: line for line in lines[3:7]}
    assert set(rows) == {"random-walk", "stochastic-coverage", "word-perplexity", "topic-perplexity"}
    assert all(row.count("±") == 2 for row in rows.values())
    assert any("NMI with the ground truth" in line for line in lines)
    assert {p.name for p in tmp_path.iterdir()} == {"runs.csv", "runs.json", "aggregate.csv", "mi_vs_truth.png",
                                                     "mi_vs_truth.svg"}


def test_watch_session_follows_a_run_to_its_results(server: LiveServer, ready_map: Map) -> None:
    done = run_example(server, "watch_session.py", "--map", str(ready_map.id), "--steps", "5", "--period-ms", "0",
                       "-K", "3", "--budget", "2000", "--plain")
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert [line.split()[1] for line in lines if line.startswith("step ")] == [f"{n}/5" for n in range(1, 6)]
    assert lines[-1].startswith("finished: 5 steps") and "MI with the truth" in lines[-1]


def test_batch_upload_uploads_a_folder_with_labels_once(server: LiveServer, client: Client, mosaic: MapFiles,
                                                        tmp_path: Path) -> None:
    shutil.copy(mosaic.image, tmp_path / "batch-a.png")
    shutil.copy(mosaic.labels, tmp_path / "batch-a-labels.png")
    shutil.copy(mosaic.image, tmp_path / "batch-b.png")
    first = run_example(server, "batch_upload.py", str(tmp_path))
    assert first.returncode == 0, first.stderr
    table = {line.split()[1]: line.split() for line in first.stdout.splitlines()[1:]}
    assert table["batch-a.png"][4:6] == ["yes", "ready"] and table["batch-b.png"][4:6] == ["no", "ready"]
    again = run_example(server, "batch_upload.py", str(tmp_path))
    assert again.returncode == 0 and again.stderr.count("skip") == 2
    for name in ("batch-a.png", "batch-b.png"):
        client.maps.delete(client.maps.find(name))  # type: ignore[arg-type]


def test_the_package_installs_with_pip_and_imports_outside_the_tree(tmp_path: Path) -> None:
    assert importlib.util.find_spec("pip"), "pip is needed: python3-pip (scripts/install-deps.sh --test)"
    source = tmp_path / "src"
    shutil.copytree(PACKAGE, source, ignore=shutil.ignore_patterns("tests", "__pycache__", "*.egg-info", "build"))
    target = tmp_path / "site"
    built = subprocess.run([sys.executable, "-m", "pip", "install", "--no-build-isolation", "--no-deps", "--no-index",
                            "--quiet", "--target", str(target), str(source)], capture_output=True, text=True,
                           timeout=180)
    assert built.returncode == 0, built.stderr
    check = subprocess.run([sys.executable, "-c", "import curio_client, sys; print(curio_client.__file__); "
                            "print(curio_client.__version__); print(curio_client.Client().server)"],
                           env={"PYTHONPATH": str(target), "PATH": os.environ.get("PATH", "")}, cwd=tmp_path,
                           capture_output=True, text=True, timeout=60)
    assert check.returncode == 0, check.stderr
    where, version, url = check.stdout.split()
    assert where.startswith(str(target)) and version == __import__("curio_client").__version__
    assert url == "http://127.0.0.1:8080"
    assert (target / "curio_client" / "py.typed").exists()
