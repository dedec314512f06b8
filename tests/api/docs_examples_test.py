"""docs/api.md's examples, run as written against a live server, so they never rot.

A fenced block is run when its info string names a role after the language:

    ```sh curl        a shell block, bash -euo pipefail, curl and jq on PATH
    ```python client  Python with curio_client (api/python/) importable
    ```sh remote      a shell block with the `curio` command line on PATH (curio remote)

Blocks without a role (```sh, ```python) are shown, never run. The blocks of one role run in
document order in one shell script or one Python namespace, as a reader would type them: a
variable set in one block is there in the next. Each role gets its own fresh server (with an
access token, exported as CURIO_SERVER and CURIO_TOKEN) and its own working folder holding
map.png and labels.png, a small texture mosaic with exact labels. A failure names the block's
line in docs/api.md. Every section (## heading) must run at least one block and hold either a
`sh remote` block or its marker `<!-- remote: NAME -->`, where that block goes.

Run by CTest as api_docs_examples; it needs CURIO_SERVER_BIN, CURIO_BIN and CURIO_SOURCE_DIR
(see api/python/tests/live_server.py).
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, List

import pytest

ROOT = Path(os.environ.get("CURIO_SOURCE_DIR", Path(__file__).resolve().parents[2]))
DOC = ROOT / "docs" / "api.md"
sys.path.insert(0, str(ROOT / "api" / "python"))
sys.path.insert(0, str(ROOT / "api" / "python" / "tests"))

from live_server import CURIO_BIN, LiveServer, make_mosaic  # noqa: E402

TOKEN = "docs-token-5c1e"
ROLES = {"curl": "sh", "client": "python", "remote": "sh"}
FENCE = re.compile(r"^```(\w+)(?:[ \t]+(\w+))?[ \t]*$")


@dataclass(frozen=True)
class Block:
    role: str
    line: int          # of the block's first line of code, 1-based
    section: str
    code: str


def blocks_of(text: str) -> List[Block]:
    found: List[Block] = []
    lines = text.splitlines()
    section = ""
    i = 0
    while i < len(lines):
        if lines[i].startswith("## "):
            section = lines[i][3:].strip()
        fence = FENCE.match(lines[i])
        if fence:
            lang, role = fence.group(1), fence.group(2)
            end = next(j for j in range(i + 1, len(lines)) if lines[j].startswith("```"))
            if role is not None:
                assert ROLES.get(role) == lang, f"docs/api.md:{i + 1}: ```{lang} {role} is not a known kind of block"
                found.append(Block(role, i + 2, section, "\n".join(lines[i + 1:end]) + "\n"))
            i = end
        i += 1
    return found


BLOCKS = blocks_of(DOC.read_text())


def sections_of(text: str) -> Dict[str, str]:
    parts = re.split(r"^## (.+)$", text, flags=re.M)
    return {parts[k].strip(): parts[k + 1] for k in range(1, len(parts), 2)}


def test_every_section_runs_an_example_and_has_a_place_for_curio_remote() -> None:
    for title, body in sections_of(DOC.read_text()).items():
        assert any(b.section == title for b in BLOCKS), f"docs/api.md section '{title}' runs no example"
        assert "```sh remote" in body or re.search(r"<!-- remote: [\w-]+ -->", body), \
            f"docs/api.md section '{title}' has no ```sh remote block and no <!-- remote: NAME --> marker"
    assert sum(b.role == "curl" for b in BLOCKS) >= 8 and sum(b.role == "client" for b in BLOCKS) >= 9


@pytest.fixture()
def workplace(tmp_path: Path):  # type: ignore[no-untyped-def]
    files = make_mosaic(tmp_path / "mosaic")
    work = tmp_path / "work"
    work.mkdir()
    (work / "map.png").write_bytes(files.image.read_bytes())
    (work / "labels.png").write_bytes(files.labels.read_bytes())
    with LiveServer(tmp_path / "server", token=TOKEN) as live:
        yield live, work


def shell_script(blocks: List[Block]) -> str:
    parts = ["set -euo pipefail",
             "trap 'echo \"docs/api.md:$DOC_LINE: the block starting here failed (exit $?)\" >&2' ERR"]
    for b in blocks:
        parts += [f"DOC_LINE={b.line}", b.code]
    return "\n".join(parts) + "\n"


def run_shell(role: str, workplace, extra_path: str = "") -> None:  # type: ignore[no-untyped-def]
    live, work = workplace
    chosen = [b for b in BLOCKS if b.role == role]
    if not chosen:
        pytest.skip(f"docs/api.md has no ```sh {role} blocks yet")
    env = dict(os.environ, CURIO_SERVER=live.url, CURIO_TOKEN=TOKEN)
    if extra_path:
        env["PATH"] = extra_path + os.pathsep + env.get("PATH", "")
    done = subprocess.run(["bash", "-c", shell_script(chosen)], cwd=work, env=env, capture_output=True, text=True,
                          timeout=240)
    print(done.stdout)
    assert done.returncode == 0, f"{done.stderr}\n(server log: {live.log_path})"


def test_the_curl_examples_run(workplace) -> None:  # type: ignore[no-untyped-def]
    run_shell("curl", workplace)


def test_the_curio_remote_examples_run(workplace) -> None:  # type: ignore[no-untyped-def]
    run_shell("remote", workplace, extra_path=str(Path(CURIO_BIN).parent))


def test_the_python_examples_run(workplace, monkeypatch: pytest.MonkeyPatch) -> None:  # type: ignore[no-untyped-def]
    live, work = workplace
    monkeypatch.setenv("CURIO_SERVER", live.url)
    monkeypatch.setenv("CURIO_TOKEN", TOKEN)
    monkeypatch.chdir(work)
    namespace: dict = {"__name__": "__docs__"}
    for b in (b for b in BLOCKS if b.role == "client"):
        # Padded so a traceback names the block's own lines in docs/api.md.
        code = compile("\n" * (b.line - 1) + b.code, str(DOC), "exec")
        exec(code, namespace)  # noqa: S102 - the documentation's own examples
