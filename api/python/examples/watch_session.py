#!/usr/bin/python3
"""Watches a session live in the terminal: the map's grid with each visited
cell in the colour of its online topic (matched to the ground truth's
classes when the map has labels), the robot, and the step's figures.

    examples/watch_session.py --map 1 --planner topic-perplexity --steps 80   # a new session on map 1
    examples/watch_session.py --session 7                                   # one that exists

On a terminal it redraws in place (24-bit colour; --plain for one line per
step, as it prints into a file or a pipe). The stream reconnects by itself
after a network drop or a server restart, and a viewer that falls behind
resyncs from the server's snapshot; both are shown. Ctrl-C stops watching
(the session goes on).
"""

from __future__ import annotations

import argparse
import shutil
import sys
from pathlib import Path
from typing import List, Optional, TextIO, Tuple

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # curio_client from this tree, if not installed

from curio_client import (Client, CurioError, Dropped, Goodbye, Hello, LabelGrid, Reconnecting,  # noqa: E402
                          Results, StateChange, Step)


def rgb(colour: str) -> Tuple[int, int, int]:
    c = colour.lstrip("#")
    return int(c[0:2], 16), int(c[2:4], 16), int(c[4:6], 16)


class Screen:
    """What is drawn: the latest grid, colours, robot, and a status line."""

    def __init__(self, out: TextIO, plain: bool) -> None:
        self.out = out
        self.plain = plain
        self.grid: Optional[LabelGrid] = None
        self.colours: List[str] = []
        self.robot: Optional[Tuple[int, int]] = None
        self.status = "connecting"
        self.steps_total = 0
        self.dropped = 0
        if not plain:
            self.out.write("\x1b[2J")

    def cell(self, label: Optional[int], here: bool) -> str:
        if label is None:
            return "\x1b[0m◉ " if here else "\x1b[0m· "
        if label < len(self.colours):
            r, g, b = rgb(self.colours[label])
            fg = "30" if r * 0.3 + g * 0.59 + b * 0.11 > 140 else "97"
            return f"\x1b[48;2;{r};{g};{b}m\x1b[{fg}m" + ("◉ " if here else "  ")
        return "\x1b[0m" + (f"{label % 100:2d}" if not here else "◉ ")

    def draw(self) -> None:
        if self.plain:
            print(self.status, file=self.out, flush=True)
            return
        lines = []
        if self.grid is not None:
            width = shutil.get_terminal_size((80, 24)).columns
            stride = max(1, -(-2 * self.grid.cols // max(2, width - 1)))  # show every stride-th cell if too wide
            for row in range(0, self.grid.rows, stride):
                cells = [self.cell(self.grid.at(col, row), self.robot == (col, row))
                         for col in range(0, self.grid.cols, stride)]
                lines.append("".join(cells) + "\x1b[0m\x1b[K")
        lines.append("\x1b[0m" + self.status + "\x1b[K")
        self.out.write("\x1b[H" + "\n".join(lines) + "\n")
        self.out.flush()


def watch(client: Client, session_id: int, screen: Screen, start: bool = False) -> int:
    """Draws the session's frames until its stream ends; *start*: start it
    once the stream is open (created with autostart=False, so no step is missed)."""
    with client.sessions.watch(session_id) as stream:
        for frame in stream:
            if isinstance(frame, Hello) and start:
                client.sessions.start(session_id)
                start = False
            if isinstance(frame, Hello):
                screen.colours = frame.data.get("topic_colours", []) or screen.colours
                screen.robot = frame.path[-1] if frame.path else None
                screen.steps_total = int(frame.data["params"]["steps"])
                screen.status = f"session {session_id}: {frame.state}, {frame.steps_done}/{screen.steps_total} steps"
                screen.draw()
            elif isinstance(frame, Step):
                screen.colours = frame.data.get("topic_colours") or screen.colours
                screen.robot = frame.next or frame.cell
                mi = frame.online_vs_truth["mi_bits"] if frame.online_vs_truth else None
                screen.status = (f"step {frame.step + 1}/{screen.steps_total}  cell {frame.cell}  "
                                 f"path word perplexity {frame.path_word_perplexity:.1f}"
                                 + (f"  online MI {mi:.3f} bits" if mi is not None else "")
                                 + f"  late {frame.late_steps}  dropped {screen.dropped}")
                if screen.plain:
                    screen.draw()
            elif isinstance(frame, LabelGrid):
                screen.grid = frame
                if not screen.plain:
                    screen.draw()
            elif isinstance(frame, StateChange):
                screen.status = f"session {session_id}: {frame.state}" + (f" ({frame.error})" if frame.error else "")
                screen.draw()
            elif isinstance(frame, Dropped):
                screen.dropped += frame.count
            elif isinstance(frame, Reconnecting):
                screen.status = f"connection lost ({frame.reason}); reconnecting in {frame.delay_s:.2f} s"
                screen.draw()
            elif isinstance(frame, Results):
                if frame.summary is None:
                    screen.status = f"no results: {frame.error}"
                else:
                    s = frame.summary
                    truth = s["vs_truth"]["words"]
                    screen.status = (f"finished: {s['steps']} steps, {s['distinct_cells']} cells; " +
                                     (f"MI with the truth {truth['mi_bits']:.3f} bits (NMI {truth['nmi']:.3f})"
                                      if truth else "no ground truth") +
                                     f"; MI with Z_b {s['vs_batch']['words']['mi_bits']:.3f} bits")
                screen.draw()
            elif isinstance(frame, Goodbye):
                pass  # the stream's end, or a restart it reconnects after
    return 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    which = parser.add_mutually_exclusive_group(required=True)
    which.add_argument("--map", type=int, help="start a new session on this map")
    which.add_argument("--session", type=int, help="watch this session")
    parser.add_argument("--planner", default="topic-perplexity")
    parser.add_argument("--steps", type=int, default=80)
    parser.add_argument("--period-ms", type=int, default=200, help="time between steps (0: as fast as possible)")
    parser.add_argument("-K", type=int, help="topics (default: the server's)")
    parser.add_argument("--budget", type=int, help="token updates per step (default: the server's)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--plain", action="store_true", help="one line per step, no drawing")
    parser.add_argument("--server", help="server URL (default $CURIO_SERVER or http://127.0.0.1:8080)")
    parser.add_argument("--token", help="access token (default $CURIO_TOKEN)")
    args = parser.parse_args()

    client = Client(args.server, args.token)
    screen = Screen(sys.stdout, args.plain or not sys.stdout.isatty())
    try:
        session_id = args.session
        if session_id is None:
            extra = {k: v for k, v in (("K", args.K), ("budget", args.budget)) if v is not None}
            session = client.sessions.create(args.map, planner=args.planner, steps=args.steps,
                                             period_ms=args.period_ms, seed=args.seed, autostart=False, **extra)
            session_id = session.id
        return watch(client, session_id, screen, start=args.session is None)
    except KeyboardInterrupt:
        print("\x1b[0m\nstopped watching (the session goes on)", file=sys.stderr)
        return 130
    except CurioError as e:
        print(f"\x1b[0mwatch_session: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
