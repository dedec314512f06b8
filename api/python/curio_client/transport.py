"""HTTP to a Curio server: one connection pool, the token, problems raised as
exceptions, and ``Retry-After`` honoured.

A 503 (or 429) that names a ``Retry-After`` is a limit reached for now (too
many running sessions, active experiments, uploads or connections); the server
refused it before acting, so sending it again is safe for every method. The
transport waits as asked and retries while the waits add up to at most
``retry_busy_s`` seconds, then raises :class:`~curio_client.errors.Busy`.
"""

from __future__ import annotations

import email.utils
import time
import warnings
from datetime import datetime, timezone
from typing import IO, Any, Callable, Dict, Iterable, Mapping, Optional, Union

import requests

from ._version import __version__
from .config import API_VERSION, access_token, server_url
from .errors import Problem, ServerUnreachable, problem_from_response

#: A request body: bytes, or a function that opens it afresh for each attempt
#: (an upload read from disk is not held in memory, and can be sent again).
Body = Union[bytes, Callable[[], IO[bytes]]]


def retry_after_seconds(value: Optional[str]) -> Optional[float]:
    """A ``Retry-After`` header as seconds: delta-seconds or an HTTP date."""
    if not value:
        return None
    value = value.strip()
    if value.isdigit():
        return float(value)
    try:
        when = email.utils.parsedate_to_datetime(value)
    except (TypeError, ValueError):
        return None
    if when.tzinfo is None:
        when = when.replace(tzinfo=timezone.utc)
    return max(0.0, (when - datetime.now(timezone.utc)).total_seconds())


class Transport:
    """Requests to one server. Thread-safe as far as :mod:`requests` sessions are
    (use one client per thread for heavy concurrent use).

    Args:
        server: base URL (``http://host:port``); default ``$CURIO_SERVER`` or
            ``http://127.0.0.1:8080``.
        token: access token; default ``$CURIO_TOKEN``.
        timeout: seconds to wait for the server to answer one request.
        retry_busy_s: the most seconds to spend waiting on ``Retry-After``
            before a :class:`~curio_client.errors.Busy` is raised (0: never wait).
    """

    def __init__(self, server: Optional[str] = None, token: Optional[str] = None, *,
                 timeout: float = 60.0, retry_busy_s: float = 120.0) -> None:
        self.base_url = server_url(server)
        self.token = access_token(token)
        self.timeout = timeout
        self.retry_busy_s = retry_busy_s
        self.http = requests.Session()
        self.http.headers["User-Agent"] = f"curio-client/{__version__}"
        self.http.headers["Accept"] = "application/json, application/problem+json;q=0.9, */*;q=0.5"
        if self.token:
            self.http.headers["Authorization"] = f"Bearer {self.token}"
        self.server_api_version: Optional[str] = None
        self._warned_version = False

    def url(self, path: str) -> str:
        """The absolute URL of an API path (``/api/...``); absolute URLs pass through."""
        return path if "://" in path else self.base_url + path

    def websocket_url(self, path: str) -> str:
        """The ``ws://`` (or ``wss://``) URL of a stream path."""
        url = self.url(path)
        return "ws" + url[len("http"):] if url.startswith("http") else url

    def request(self, method: str, path: str, *, params: Optional[Mapping[str, Any]] = None,
                json: Any = None, body: Optional[Body] = None, content_type: Optional[str] = None,
                stream: bool = False, ok: Iterable[int] = (200, 201, 202, 204)) -> requests.Response:
        """Sends one request (retrying on ``Retry-After``) and returns its response.

        Raises:
            Problem: (a subclass by status) for any status outside *ok*.
            ServerUnreachable: when no answer came.
        """
        url = self.url(path)
        query = {k: _query_value(v) for k, v in (params or {}).items() if v is not None}
        headers: Dict[str, str] = {}
        if content_type:
            headers["Content-Type"] = content_type
        waited = 0.0
        while True:
            opened = body() if callable(body) else None
            try:
                response = self.http.request(method, url, params=query, json=json,
                                             data=opened if opened is not None else body,
                                             headers=headers, stream=stream, timeout=self.timeout)
            except requests.RequestException as e:
                raise ServerUnreachable(f"{method} {url}: {e} (is curio-server running there? "
                                        f"set CURIO_SERVER or pass server=)") from e
            finally:
                if opened is not None:
                    opened.close()
            self._note_version(response)
            if response.status_code in ok:
                return response
            problem = self._problem(response, method, url)
            delay = problem.retry_after
            if response.status_code in (429, 503) and delay is not None and waited + delay <= self.retry_busy_s:
                response.close()
                time.sleep(delay)
                waited += delay
                continue
            raise problem

    def json(self, method: str, path: str, **kwargs: Any) -> Any:
        """:meth:`request`, then the body parsed as JSON (``None`` for a 204)."""
        response = self.request(method, path, **kwargs)
        if response.status_code == 204 or not response.content:
            return None
        return response.json()

    def upgrade_problem(self, path: str) -> Optional[Problem]:
        """Why the server refuses a WebSocket upgrade of *path*, with the body's
        problem fields (a WebSocket library reports only the status): the same
        upgrade request again, its answer read as a problem. ``None`` if it is
        accepted this time (the connection is dropped at once)."""
        url = self.url(path)
        headers = {"Connection": "Upgrade", "Upgrade": "websocket", "Sec-WebSocket-Version": "13",
                   "Sec-WebSocket-Key": "Y3VyaW8tY2xpZW50LWtleQ=="}
        try:
            with self.http.get(url, headers=headers, stream=True, timeout=self.timeout) as response:
                if response.status_code == 101:
                    return None
                return self._problem(response, "GET", url)
        except requests.RequestException as e:
            raise ServerUnreachable(f"GET {url}: {e}") from e

    def _problem(self, response: requests.Response, method: str, url: str) -> Problem:
        return problem_from_response(response.status_code, response.reason or "",
                                     response.headers.get("Content-Type", ""), response.text,
                                     retry_after_seconds(response.headers.get("Retry-After")), method, url)

    def _note_version(self, response: requests.Response) -> None:
        version = response.headers.get("Curio-API-Version")
        if not version:
            return
        self.server_api_version = version
        if version != API_VERSION and not self._warned_version:
            self._warned_version = True
            warnings.warn(f"the server speaks Curio API {version}; this client was written for {API_VERSION}",
                          stacklevel=4)

    def close(self) -> None:
        """Closes the pooled connections."""
        self.http.close()


def _query_value(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    return str(value)
