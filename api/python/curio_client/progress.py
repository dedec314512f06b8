"""A progress bar for long waits, in the terminal, with no dependency.

On a terminal it redraws one line in place (``\\r``); into a file or a pipe it
writes a plain line only when the shown percentage moves by a tenth or the
text changes, so logs stay short. Every wait of the client takes
``progress=True`` (a bar on stderr), ``progress=False`` or a
:class:`ProgressBar` of your own.
"""

from __future__ import annotations

import sys
import time
from typing import Optional, TextIO, Union


def _duration(seconds: float) -> str:
    seconds = max(0, int(round(seconds)))
    if seconds < 60:
        return f"{seconds}s"
    if seconds < 3600:
        return f"{seconds // 60}m{seconds % 60:02d}s"
    return f"{seconds // 3600}h{seconds % 3600 // 60:02d}m"


class ProgressBar:
    """One progress line: a label, a bar, the percentage, a count and an ETA.

    Args:
        label: what is being waited for ("words of map 3").
        stream: where to draw (default ``sys.stderr``).
        width: the bar's width in characters.

    Use as a context manager, or call :meth:`close` when done::

        with ProgressBar("experiment 2") as bar:
            bar.update(0.5, "6/12 jobs", eta_s=30)
    """

    def __init__(self, label: str = "", stream: Optional[TextIO] = None, width: int = 30) -> None:
        self.label = label
        self.stream = stream or sys.stderr
        self.width = width
        self.started = time.monotonic()
        self.interactive = bool(getattr(self.stream, "isatty", lambda: False)())
        self._last_line = ""
        self._last_logged: Optional[int] = None
        self._last_text: Optional[str] = None
        self.closed = False

    def update(self, fraction: Optional[float], text: str = "", eta_s: Optional[float] = None) -> None:
        """Shows *fraction* (0..1, or ``None`` when unknown) with *text*; the ETA
        is *eta_s* when given, else estimated from the time so far."""
        if self.closed:
            return
        elapsed = time.monotonic() - self.started
        if fraction is None:
            bar, percent = "." * self.width, "  ?%"
        else:
            fraction = min(1.0, max(0.0, fraction))
            filled = int(round(fraction * self.width))
            bar, percent = "#" * filled + "." * (self.width - filled), f"{fraction * 100:3.0f}%"
            if eta_s is None and 0 < fraction < 1 and elapsed > 1:
                eta_s = elapsed * (1 - fraction) / fraction
        tail = f" {text}" if text else ""
        eta = f" ETA {_duration(eta_s)}" if eta_s is not None and (fraction or 0) < 1 else ""
        line = f"{self.label} [{bar}] {percent}{tail} {_duration(elapsed)}{eta}".lstrip()
        if self.interactive:
            pad = " " * max(0, len(self._last_line) - len(line))
            self.stream.write("\r" + line + pad)
            self.stream.flush()
            self._last_line = line
            return
        tenth = None if fraction is None else int(fraction * 10)
        if tenth != self._last_logged or text != self._last_text:
            self._last_logged, self._last_text = tenth, text
            self.stream.write(line + "\n")
            self.stream.flush()

    def close(self, text: str = "") -> None:
        """Ends the line (with *text* in place of the bar's tail, if given)."""
        if self.closed:
            return
        if text:
            self.update(1.0, text)
        self.closed = True
        if self.interactive and self._last_line:
            self.stream.write("\n")
            self.stream.flush()

    def __enter__(self) -> "ProgressBar":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


#: What the waits take: True (a bar on stderr), False/None (none) or a bar.
ProgressArg = Union[bool, None, ProgressBar]


def progress_bar(progress: ProgressArg, label: str) -> Optional[ProgressBar]:
    """The bar a wait draws on: a new one on stderr for ``True``, *progress*
    itself when it is a bar, else none."""
    if isinstance(progress, ProgressBar):
        if not progress.label:
            progress.label = label
        return progress
    return ProgressBar(label) if progress else None
