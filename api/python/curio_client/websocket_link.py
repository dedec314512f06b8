"""One WebSocket connection, used synchronously.

Why this shape: Debian 12's python3-websockets (10.4) has only the asyncio
API. Rather than write RFC 6455 framing, masking, handshake and close again
over a socket, the client keeps websockets and drives it from the caller's
own thread: each connection owns a private event loop, and every receive runs
that loop until one message arrives (``loop.run_until_complete``). No
background thread reads ahead, so a script that stops iterating stops
reading: TCP pushes back, the server's bounded per-viewer queue drops the
oldest frames and says how many (a ``dropped`` frame), and the stream asks
for a fresh snapshot — the server's own flow control, not an unbounded queue
here. websockets' keepalive task is off (it would fire late while the loop
does not run); instead a receive that waits longer than *idle_s* sends a ping
itself and gives up on the connection if no pong comes within *pong_s*.

The one limit: it cannot be used from inside a running asyncio loop (use
websockets there directly).
"""

from __future__ import annotations

import asyncio
from typing import Mapping, Optional, Union

import websockets.exceptions
from websockets.legacy.client import connect as websocket_connect

Message = Union[str, bytes]


class LinkClosed(Exception):
    """The connection ended: *code* and *reason* of the close (1006: no close frame)."""

    def __init__(self, code: int, reason: str) -> None:
        super().__init__(f"closed {code} {reason}".strip())
        self.code = code
        self.reason = reason


class LinkRefused(Exception):
    """The upgrade was answered with an HTTP status instead of 101."""

    def __init__(self, status: int, headers: Mapping[str, str]) -> None:
        super().__init__(f"the server answered the upgrade with HTTP {status}")
        self.status = status
        self.headers = headers


class WebSocketLink:
    """A connected WebSocket. Raises :class:`LinkRefused` on a refused upgrade,
    ``OSError``/``asyncio.TimeoutError`` when the server cannot be reached."""

    def __init__(self, url: str, headers: Mapping[str, str], *, open_timeout_s: float = 10.0,
                 idle_s: float = 30.0, pong_s: float = 10.0, max_message_bytes: int = 256 << 20) -> None:
        self.idle_s = idle_s
        self.pong_s = pong_s
        self._loop = asyncio.new_event_loop()
        try:
            self._ws = self._run(self._connect(url, headers, open_timeout_s, max_message_bytes))
        except websockets.exceptions.InvalidStatusCode as e:
            _close_loop(self._loop)
            raise LinkRefused(e.status_code, dict(e.headers)) from None
        except websockets.exceptions.InvalidHandshake as e:
            _close_loop(self._loop)
            raise ConnectionError(f"the WebSocket handshake failed: {e}") from None
        except BaseException:
            _close_loop(self._loop)
            raise

    @staticmethod
    async def _connect(url: str, headers: Mapping[str, str], open_timeout_s: float, max_message_bytes: int):  # type: ignore[no-untyped-def]
        # Made inside the loop that runs it: websockets 10.4 binds a connection to
        # the loop current when it is constructed.
        return await websocket_connect(
            url, extra_headers=dict(headers), open_timeout=open_timeout_s, ping_interval=None,
            max_size=max_message_bytes, close_timeout=2)

    def _run(self, awaitable):  # type: ignore[no-untyped-def]
        return self._loop.run_until_complete(awaitable)

    def receive(self, timeout_s: Optional[float] = None) -> Optional[Message]:
        """The next message; ``None`` if *timeout_s* passed first.

        Raises:
            LinkClosed: the connection closed (or died: no pong to a ping).
        """
        return self._run(self._receive(timeout_s))

    async def _receive(self, timeout_s: Optional[float]) -> Optional[Message]:
        loop = asyncio.get_running_loop()
        deadline = None if timeout_s is None else loop.time() + timeout_s
        while True:
            wait = self.idle_s if deadline is None else min(self.idle_s, deadline - loop.time())
            if wait <= 0:
                return None
            try:
                return await asyncio.wait_for(self._ws.recv(), wait)
            except asyncio.TimeoutError:
                await self._check_alive()
            except websockets.exceptions.ConnectionClosed as e:
                raise LinkClosed(e.code, e.reason) from None

    async def _check_alive(self) -> None:
        try:
            pong = await self._ws.ping()
            await asyncio.wait_for(pong, self.pong_s)
        except (asyncio.TimeoutError, websockets.exceptions.ConnectionClosed):
            self._ws.transport.abort()
            raise LinkClosed(1006, f"no answer to a ping within {self.pong_s:g} s") from None

    def send(self, text: str) -> None:
        """Sends one text message (a closed connection is noticed on the next receive)."""
        try:
            self._run(self._ws.send(text))
        except websockets.exceptions.ConnectionClosed:
            pass

    def close(self) -> None:
        """Closes the connection (politely, briefly) and its event loop."""
        if self._loop.is_closed():
            return
        try:
            self._run(asyncio.wait_for(self._ws.close(), 3))
        except Exception:  # noqa: BLE001 - closing an already broken link
            pass
        finally:
            _close_loop(self._loop)


def _close_loop(loop: asyncio.AbstractEventLoop) -> None:
    """Ends what websockets left running on *loop* (its reader and closer
    tasks), then closes it, so no task is destroyed while pending."""
    pending = [t for t in asyncio.all_tasks(loop) if not t.done()]
    for task in pending:
        task.cancel()
    if pending:
        loop.run_until_complete(asyncio.gather(*pending, return_exceptions=True))
    loop.close()
