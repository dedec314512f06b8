"""Where the server is and how to prove the right to change it: arguments
first, then the environment (``CURIO_SERVER``, ``CURIO_TOKEN``), then the
server's own default address."""

from __future__ import annotations

import os
from typing import Optional

#: What ``curio-server`` listens on when started without ``--bind``/``--port``.
DEFAULT_SERVER = "http://127.0.0.1:8080"

#: The API version this client was written against (``info.version`` of
#: api/openapi.yaml, sent by the server as ``Curio-API-Version``).
API_VERSION = "0.2.0"


def server_url(server: Optional[str] = None) -> str:
    """The server's base URL: *server*, else ``$CURIO_SERVER``, else
    :data:`DEFAULT_SERVER`. A bare ``host:port`` gets ``http://``; a trailing
    slash is dropped."""
    url = (server or os.environ.get("CURIO_SERVER") or DEFAULT_SERVER).strip()
    if "://" not in url:
        url = "http://" + url
    return url.rstrip("/")


def access_token(token: Optional[str] = None) -> Optional[str]:
    """The access token: *token*, else ``$CURIO_TOKEN``, else none (a server
    started without ``--token`` needs none; reads never do)."""
    value = token if token is not None else os.environ.get("CURIO_TOKEN")
    if not value:
        return None
    return value.strip() or None
