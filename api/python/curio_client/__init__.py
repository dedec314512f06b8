"""curio_client: a Python client for curio-server's API.

The paper's experiment on your own map::

    from curio_client import Client
    client = Client()                                  # $CURIO_SERVER, $CURIO_TOKEN
    my_map = client.maps.upload("map.png", labels="labels.png")
    run = client.experiments.run(my_map, progress=True)
    print(run.fig4_table())

A session, watched live::

    session = client.sessions.create(my_map, steps=80, period_ms=0)
    with session.watch() as stream:
        for frame in stream:
            if isinstance(frame, Step):
                print(frame.step, frame.cell, frame.path_word_perplexity)

Errors the server answers are :class:`Problem` exceptions (``status``,
``title``, ``detail``, ``field``, ``retry_after``). docs/api.md is the guide.
"""

from ._version import __version__
from .client import Client, Version
from .config import API_VERSION, DEFAULT_SERVER
from .errors import (BadRequest, Busy, Conflict, CurioError, Forbidden, HeadersTooLarge, Invalid,
                     MethodNotAllowed, NotFound, PayloadTooLarge, Problem, RunFailed, ServerFault,
                     ServerUnreachable, StorageFull, StreamError, Unauthorized, UnsupportedMedia, WaitTimeout)
from .experiments import PAPER_LENGTHS, PAPER_PLANNERS, PAPER_RESTARTS
from .frames import (Dropped, ErrorFrame, ExperimentUpdate, Goodbye, Hello, Reconnecting, Results, StateChange,
                     Step, UnknownFrame)
from .label_grid import UNVISITED, LabelGrid, decode_label_grid
from .progress import ProgressBar
from .records import Experiment, Map, Session
from .stream import ExperimentStream, SessionStream
from .tables import Fig4Table, MeanSd, fig4_tables

__all__ = [
    "__version__", "Client", "Version", "API_VERSION", "DEFAULT_SERVER",
    "CurioError", "Problem", "BadRequest", "Unauthorized", "Forbidden", "NotFound", "MethodNotAllowed",
    "Conflict", "PayloadTooLarge", "UnsupportedMedia", "Invalid", "HeadersTooLarge", "ServerFault", "Busy",
    "StorageFull", "ServerUnreachable", "WaitTimeout", "RunFailed", "StreamError",
    "PAPER_PLANNERS", "PAPER_LENGTHS", "PAPER_RESTARTS",
    "Hello", "Step", "StateChange", "Results", "Dropped", "ErrorFrame", "Goodbye", "Reconnecting",
    "ExperimentUpdate", "UnknownFrame", "LabelGrid", "UNVISITED", "decode_label_grid",
    "ProgressBar", "Map", "Session", "Experiment", "SessionStream", "ExperimentStream",
    "Fig4Table", "MeanSd", "fig4_tables",
]
