"""The binary frame a session's stream sends after every step and hello: the
online topic label of every cell.

Layout (api/openapi.yaml, ``/api/sessions/{id}/stream``), little-endian::

    "CLG1"  u32 session  u32 steps done  u16 cols  u16 rows  cols*rows x u16 label

row-major; :data:`UNVISITED` (65535) marks a cell the robot has not visited.
"""

from __future__ import annotations

import struct
import sys
from array import array
from dataclasses import dataclass, field
from typing import Iterator, List, Optional, Tuple

MAGIC = b"CLG1"
UNVISITED = 0xFFFF
_HEADER = struct.Struct("<4sIIHH")


class LabelGridError(ValueError):
    """Bytes that are not a well-formed CLG1 frame."""


@dataclass(frozen=True)
class LabelGrid:
    """A session's online labels, as of *steps* steps.

    ``labels[row * cols + col]`` is the topic of cell (col, row), or
    :data:`UNVISITED`; :meth:`at` and :meth:`rows_of_labels` read it with
    ``None`` for unvisited cells.
    """

    session: int
    steps: int
    cols: int
    rows: int
    labels: array = field(repr=False)

    def at(self, col: int, row: int) -> Optional[int]:
        """The topic of cell (col, row), or ``None`` if not yet visited."""
        if not (0 <= col < self.cols and 0 <= row < self.rows):
            raise IndexError(f"cell ({col}, {row}) is outside the {self.cols}x{self.rows} grid")
        value = self.labels[row * self.cols + col]
        return None if value == UNVISITED else value

    def rows_of_labels(self) -> List[List[Optional[int]]]:
        """The grid as a list of rows, ``None`` for unvisited cells."""
        return [[None if v == UNVISITED else v for v in self.labels[r * self.cols:(r + 1) * self.cols]]
                for r in range(self.rows)]

    def visited(self) -> Iterator[Tuple[int, int, int]]:
        """(col, row, topic) of every visited cell, row by row."""
        for i, v in enumerate(self.labels):
            if v != UNVISITED:
                yield i % self.cols, i // self.cols, v

    @property
    def visited_count(self) -> int:
        """How many cells have a label."""
        return sum(1 for v in self.labels if v != UNVISITED)


def decode_label_grid(data: bytes) -> LabelGrid:
    """Decodes one CLG1 frame.

    Raises:
        LabelGridError: for a wrong magic or a length that does not match the grid.
    """
    if len(data) < _HEADER.size:
        raise LabelGridError(f"a label grid frame has at least {_HEADER.size} bytes, this one {len(data)}")
    magic, session, steps, cols, rows = _HEADER.unpack_from(data)
    if magic != MAGIC:
        raise LabelGridError(f"not a label grid frame: magic {magic!r}, expected {MAGIC!r}")
    expected = _HEADER.size + 2 * cols * rows
    if len(data) != expected:
        raise LabelGridError(f"a {cols}x{rows} label grid has {expected} bytes, this frame {len(data)}")
    labels = array("H")
    labels.frombytes(data[_HEADER.size:])
    if sys.byteorder != "little":
        labels.byteswap()
    return LabelGrid(session, steps, cols, rows, labels)


def encode_label_grid(grid: LabelGrid) -> bytes:
    """The CLG1 bytes of *grid* (the inverse of :func:`decode_label_grid`; for tests and tools)."""
    labels = array("H", grid.labels)
    if sys.byteorder != "little":
        labels.byteswap()
    return _HEADER.pack(MAGIC, grid.session, grid.steps, grid.cols, grid.rows) + labels.tobytes()
