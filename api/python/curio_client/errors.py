"""What can go wrong talking to a Curio server, as exceptions.

Every error the server answers is an ``application/problem+json`` body (RFC 9457:
``type``, ``title``, ``status``, ``detail`` and, when one request field or query
parameter is at fault, ``field``). :class:`Problem` carries those fields; its
subclasses name the statuses a script may want to catch on their own, so
``except NotFound`` reads as what it means. Errors that never reached the
server's API (no connection, a wait that ran out of time, a run that failed)
have classes of their own, all under :class:`CurioError`.
"""

from __future__ import annotations

import json
from typing import Any, Dict, Mapping, Optional, Type


class CurioError(Exception):
    """The base of every error this client raises."""


class Problem(CurioError):
    """An error answer of the server, with the fields of its problem+json body.

    Attributes:
        status: the HTTP status (400-599).
        title: a short summary, the same for every problem of its kind.
        detail: what was wrong and how to fix it, in the server's words.
        type: a URI naming the kind of problem (``about:blank`` on Curio).
        field: the request field or query parameter at fault, or ``None``.
        retry_after: seconds the server asked to wait before retrying (from
            the ``Retry-After`` header), or ``None``.
        method, url: the request that was refused.
        body: the whole problem object as the server sent it (it may grow
            fields this client does not know yet).
    """

    def __init__(self, status: int, title: str, detail: str, *, type: str = "about:blank",
                 field: Optional[str] = None, retry_after: Optional[float] = None,
                 method: str = "", url: str = "", body: Optional[Mapping[str, Any]] = None) -> None:
        self.status = status
        self.title = title
        self.detail = detail
        self.type = type
        self.field = field
        self.retry_after = retry_after
        self.method = method
        self.url = url
        self.body: Dict[str, Any] = dict(body or {})
        super().__init__(str(self))

    def __str__(self) -> str:
        where = f" (field {self.field})" if self.field else ""
        request = f" [{self.method} {self.url}]" if self.method else ""
        return f"{self.status} {self.title}: {self.detail}{where}{request}"


class BadRequest(Problem):
    """400: the request is malformed (an unknown or invalid query parameter...)."""


class Unauthorized(Problem):
    """401: the server runs with an access token and this request had none, or a wrong one."""


class Forbidden(Problem):
    """403: a request of another origin (a browser page elsewhere)."""


class NotFound(Problem):
    """404: no such map, session, experiment, file or route."""


class MethodNotAllowed(Problem):
    """405: the route exists, not with this method."""


class Conflict(Problem):
    """409: not possible in the current state (the detail names what is)."""


class PayloadTooLarge(Problem):
    """413: a body over the route's limit (uploads: ``--max-upload-mib``)."""


class UnsupportedMedia(Problem):
    """415: a file of a kind the server does not read, or a body that is not JSON."""


class Invalid(Problem):
    """422: the request's content is wrong; :attr:`field` names what."""


class HeadersTooLarge(Problem):
    """431: request headers over ``--max-header-kib``."""


class ServerFault(Problem):
    """500: a fault of the server's own (its log has the cause)."""


class Busy(Problem):
    """503: a limit is reached for now; :attr:`retry_after` says when to try again.

    The client retries by itself, within its ``retry_busy_s`` budget, when the
    server sends ``Retry-After``; this is raised once that budget is spent or
    when the server gave no ``Retry-After`` (an unavailable store).
    """


class StorageFull(Problem):
    """507: the server's disk is full, or it holds ``--max-stored-sessions``."""


PROBLEMS_BY_STATUS: Dict[int, Type[Problem]] = {
    400: BadRequest, 401: Unauthorized, 403: Forbidden, 404: NotFound, 405: MethodNotAllowed,
    409: Conflict, 413: PayloadTooLarge, 415: UnsupportedMedia, 422: Invalid, 431: HeadersTooLarge,
    500: ServerFault, 503: Busy, 507: StorageFull,
}


def problem_from_response(status: int, reason: str, content_type: str, text: str,
                          retry_after: Optional[float], method: str, url: str) -> Problem:
    """The exception for an error answer: its problem+json fields when it has
    them, else (a proxy's page, say) the status with the body's start as detail."""
    body: Dict[str, Any] = {}
    if "json" in content_type:
        try:
            parsed = json.loads(text)
            if isinstance(parsed, dict):
                body = parsed
        except ValueError:
            pass
    cls = PROBLEMS_BY_STATUS.get(status, Problem)
    return cls(
        int(body.get("status", status)),
        str(body.get("title") or reason or f"HTTP {status}"),
        str(body.get("detail") or text.strip()[:500] or "no detail given"),
        type=str(body.get("type", "about:blank")),
        field=body.get("field"),
        retry_after=retry_after,
        method=method,
        url=url,
        body=body,
    )


class ServerUnreachable(CurioError):
    """The server could not be reached (refused, reset, timed out, a bad URL)."""


class WaitTimeout(CurioError, TimeoutError):
    """A wait ran out of time before the awaited state was reached.

    Attributes:
        last: the last record seen (a map, session or experiment), or ``None``.
    """

    def __init__(self, message: str, last: Optional[Mapping[str, Any]] = None) -> None:
        super().__init__(message)
        self.last = last


class RunFailed(CurioError):
    """A map's extraction, a session or an experiment ended in failure.

    Attributes:
        record: the failed resource as the server described it last.
        error: the server's reason.
    """

    def __init__(self, what: str, error: str, record: Mapping[str, Any]) -> None:
        super().__init__(f"{what} failed: {error or 'no reason given'}")
        self.error = error
        self.record = record


class StreamError(CurioError):
    """A stream could not be kept open (reconnects gave up) or sent nonsense."""
