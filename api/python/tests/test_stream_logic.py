"""The stream iterator's own logic against a scripted server, so every case
happens exactly when the test says: a step that skips ahead (resync), steps
already in a snapshot (not yielded twice), a dropped notice (resync), a lost
connection (reconnect, a new hello), the normal close (the end), and a stream
whose session was deleted meanwhile (a quiet end). The live server's side of
the same is in test_stream.py."""

from __future__ import annotations

import asyncio
import http
import json
import threading
from typing import Any, Callable, List, Optional

import websockets

from curio_client import Client, Dropped, Goodbye, Hello, LabelGrid, Reconnecting, Results, StateChange, Step
from curio_client.label_grid import encode_label_grid
from array import array


def hello(steps: int) -> str:
    return json.dumps({"type": "hello", "session": 1, "seq": steps, "data": {
        "steps_done": steps, "state": "running", "path": [[0, i] for i in range(steps)],
        "grid": {"cols": 2, "rows": 16, "cell_px": 16}}})


def step(n: int) -> str:
    return json.dumps({"type": "step", "session": 1, "seq": 100 + n, "sent_us": n, "data": {
        "step": n, "cell": [0, n], "next": [0, n + 1], "candidates": [], "path_word_perplexity": 1.0,
        "online_vs_truth": None, "late_steps": 0}})


def grid(steps: int) -> bytes:
    return encode_label_grid(LabelGrid(1, steps, 2, 16, array("H", [0xFFFF] * 32)))


class ScriptedServer:
    """A WebSocket server on a free port, in its own thread, that plays one
    script per connection and answers plain HTTP requests (health, refused
    upgrades) through *http_answer*."""

    def __init__(self, scripts: List[Callable[[Any], Any]],
                 http_answer: Optional[Callable[[str], Optional[tuple]]] = None) -> None:
        self.scripts = scripts
        self.http_answer = http_answer or (lambda path: None)
        self.connections = 0
        self.received: List[str] = []
        self.loop = asyncio.new_event_loop()
        self.ready = threading.Event()
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()
        self.ready.wait(10)

    def _run(self) -> None:
        asyncio.set_event_loop(self.loop)

        async def process_request(path: str, headers: Any) -> Optional[tuple]:
            answer = self.http_answer(path)
            if answer is None and self.connections >= len(self.scripts):
                answer = (http.HTTPStatus.NOT_FOUND, [("Content-Type", "application/problem+json")],
                          b'{"type":"about:blank","title":"Unknown session","status":404,"detail":"no session 1"}')
            return answer

        async def handler(ws: Any, path: str = "") -> None:
            script = self.scripts[self.connections]
            self.connections += 1
            await script(ws)

        async def main() -> None:
            self.server = await websockets.serve(handler, "127.0.0.1", 0, process_request=process_request)
            self.port = self.server.sockets[0].getsockname()[1]
            self.ready.set()

        self.loop.run_until_complete(main())
        self.loop.run_forever()

    async def expect_resync(self, ws: Any) -> None:
        message = await asyncio.wait_for(ws.recv(), 5)
        self.received.append(message)
        assert json.loads(message) == {"type": "resync"}

    def stop(self) -> None:
        async def close() -> None:
            self.server.close()
            await self.server.wait_closed()
        asyncio.run_coroutine_threadsafe(close(), self.loop).result(5)
        self.loop.call_soon_threadsafe(self.loop.stop)
        self.thread.join(5)


def describe(frame: Any) -> str:
    if isinstance(frame, Hello):
        return f"hello {frame.steps_done}"
    if isinstance(frame, Step):
        return f"step {frame.step}"
    if isinstance(frame, LabelGrid):
        return f"grid {frame.steps}"
    if isinstance(frame, Dropped):
        return f"dropped {frame.count}"
    if isinstance(frame, Reconnecting):
        return "reconnecting"
    if isinstance(frame, StateChange):
        return f"state {frame.state}"
    if isinstance(frame, Results):
        return "results"
    if isinstance(frame, Goodbye):
        return f"goodbye {frame.reason}"
    return type(frame).__name__


def test_gaps_and_drops_resync_duplicates_are_skipped_and_a_lost_link_reconnects() -> None:
    server: ScriptedServer

    async def first(ws: Any) -> None:
        for message in (hello(0), grid(0), step(0), step(1), step(3)):
            await ws.send(message)
        await server.expect_resync(ws)  # step 3 skipped ahead of 2
        for message in (step(2), hello(4), step(3), step(4), json.dumps({"type": "dropped", "count": 2})):
            await ws.send(message)       # 2 precedes the snapshot, 3 is in it: neither is yielded
        await server.expect_resync(ws)  # the dropped notice asks for a snapshot
        await ws.send(hello(7))
        await ws.send(json.dumps({"type": "goodbye", "session": 1, "reason": "the server is shutting down"}))
        await ws.close(1001, "going away")

    async def second(ws: Any) -> None:
        for message in (hello(8), grid(8), step(8), grid(9),
                        json.dumps({"type": "state", "session": 1, "seq": 9,
                                    "data": {"state": "finished", "error": "", "actions": []}}),
                        json.dumps({"type": "results", "session": 1, "seq": 10, "data": {"steps": 9}}),
                        json.dumps({"type": "goodbye", "session": 1, "reason": "the session has ended"})):
            await ws.send(message)
        await ws.close(1000)

    server = ScriptedServer([first, second])
    try:
        with Client(f"http://127.0.0.1:{server.port}").sessions.watch(1) as stream:
            seen = [describe(f) for f in stream]
        assert seen == ["hello 0", "grid 0", "step 0", "step 1", "hello 4", "step 4", "dropped 2", "hello 7",
                        "goodbye the server is shutting down", "reconnecting",
                        "hello 8", "grid 8", "step 8", "grid 9", "state finished", "results",
                        "goodbye the session has ended"]
        assert server.connections == 2 and len(server.received) == 2
        assert stream.ended and stream.dropped == 2 and stream.connections == 2
    finally:
        server.stop()


def test_a_stream_whose_session_was_deleted_ends_quietly_after_the_reconnect_finds_it_gone() -> None:
    async def only(ws: Any) -> None:
        await ws.send(hello(3))
        await ws.send(json.dumps({"type": "goodbye", "session": 1, "reason": "the session was deleted"}))
        await ws.close(1001)

    health = (http.HTTPStatus.OK, [("Content-Type", "application/json")], b'{"sessions_restored":true}')
    server = ScriptedServer([only], lambda path: health if path == "/api/health" else None)
    try:
        with Client(f"http://127.0.0.1:{server.port}").sessions.watch(1) as stream:
            seen = [describe(f) for f in stream]
        assert seen == ["hello 3", "goodbye the session was deleted", "reconnecting"]
        assert stream.ended
    finally:
        server.stop()


def test_a_snapshot_that_never_comes_is_asked_for_again() -> None:
    server: ScriptedServer

    async def only(ws: Any) -> None:
        for message in (hello(0), step(0), step(2)):
            await ws.send(message)
        await server.expect_resync(ws)  # the gap; its snapshot is "lost"
        await asyncio.sleep(1.2)
        await ws.send(step(3))          # a frame after the retry time: the client asks again
        await server.expect_resync(ws)
        for message in (hello(4), step(4),
                        json.dumps({"type": "goodbye", "session": 1, "reason": "the session has ended"})):
            await ws.send(message)
        await ws.close(1000)

    server = ScriptedServer([only])
    try:
        with Client(f"http://127.0.0.1:{server.port}").sessions.watch(1) as stream:
            seen = [describe(f) for f in stream]
        assert seen == ["hello 0", "step 0", "hello 4", "step 4", "goodbye the session has ended"]
        assert len(server.received) == 2
    finally:
        server.stop()
