"""The paper's Fig. 4 as a table: one row per planner, one column per path
length, each cell the mean ± sd of a metric over the restarts, read from an
experiment's aggregate (``GET /api/experiments/{id}/aggregate``)."""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass, field
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple

#: What each aggregated metric measures (the server names the metrics; these are for people).
METRIC_TITLES = {
    "mi_truth_words": "MI with the ground truth (bits, over the pixels that carry a word)",
    "nmi_truth_words": "NMI with the ground truth (over the pixels that carry a word)",
    "mi_truth_cells": "MI with the ground truth (bits, per cell)",
    "nmi_truth_cells": "NMI with the ground truth (per cell)",
    "mi_batch_words": "MI with the batch labels Z_b (bits, over the pixels that carry a word)",
    "nmi_batch_words": "NMI with the batch labels Z_b (over the pixels that carry a word)",
    "mi_batch_cells": "MI with the batch labels Z_b (bits, per cell)",
    "nmi_batch_cells": "NMI with the batch labels Z_b (per cell)",
}


@dataclass(frozen=True)
class MeanSd:
    """A metric over restarts: mean, sample sd (``None`` for n < 2) and n."""

    mean: Optional[float]
    sd: Optional[float]
    n: int

    def __str__(self) -> str:
        if self.mean is None:
            return "-"
        return f"{self.mean:.3f}" + (f" ± {self.sd:.3f}" if self.sd is not None else "")


@dataclass(frozen=True)
class Fig4Table:
    """One map's Fig. 4: *metric* per planner (rows) and path length (columns).

    ``table[planner, length]`` is a :class:`MeanSd`; ``str(table)`` is the
    table as text, :meth:`csv` as CSV, :meth:`best` the leading planner.
    """

    map: str
    metric: str
    planners: List[str]
    lengths: List[int]
    cells: Dict[Tuple[str, int], MeanSd] = field(repr=False)

    def __getitem__(self, key: Tuple[str, int]) -> MeanSd:
        return self.cells[key]

    def best(self, length: int) -> Optional[str]:
        """The planner with the highest mean at *length* (``None`` if none has one)."""
        scored = [(self.cells[(p, length)].mean, p) for p in self.planners
                  if (p, length) in self.cells and self.cells[(p, length)].mean is not None]
        return max(scored)[1] if scored else None

    def restarts(self) -> int:
        """The most restarts any cell counts."""
        return max((c.n for c in self.cells.values()), default=0)

    def __str__(self) -> str:
        title = METRIC_TITLES.get(self.metric, self.metric)
        head = [f"{self.map}: {title}, mean ± sd over {self.restarts()} restarts", ""]
        rows = [["planner"] + [f"{length} steps" for length in self.lengths]]
        for p in self.planners:
            rows.append([p] + [str(self.cells.get((p, length), MeanSd(None, None, 0))) for length in self.lengths])
        widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
        lines = ["  ".join(c.ljust(w) if i == 0 else c.rjust(w) for i, (c, w) in enumerate(zip(r, widths)))
                 for r in rows]
        return "\n".join(head + lines)

    def csv(self) -> str:
        """planner, then ``<length>_mean,<length>_sd,<length>_n`` per length."""
        out = io.StringIO()
        writer = csv.writer(out, lineterminator="\n")
        writer.writerow(["planner"] + [f"{length}_{k}" for length in self.lengths for k in ("mean", "sd", "n")])
        for p in self.planners:
            row: List[Any] = [p]
            for length in self.lengths:
                c = self.cells.get((p, length), MeanSd(None, None, 0))
                row += ["" if c.mean is None else c.mean, "" if c.sd is None else c.sd, c.n]
            writer.writerow(row)
        return out.getvalue()


def fig4_tables(aggregate: Mapping[str, Any], metric: str = "mi_truth_words",
                planners: Optional[Sequence[str]] = None) -> List[Fig4Table]:
    """One :class:`Fig4Table` per map of an aggregate (``{"metrics", "rows"}``
    or its ``rows``), planners in *planners*' order (default: as they come)."""
    rows = aggregate["rows"] if isinstance(aggregate, Mapping) else aggregate
    known = aggregate.get("metrics") if isinstance(aggregate, Mapping) else None
    if known is not None and metric not in known:
        raise ValueError(f"metric {metric!r} is not aggregated; the aggregate has {', '.join(known)}")
    by_map: Dict[str, Dict[Tuple[str, int], MeanSd]] = {}
    order: Dict[str, List[str]] = {}
    lengths: Dict[str, List[int]] = {}
    for r in rows:
        m = r["metrics"].get(metric)
        if m is None:
            continue
        cells = by_map.setdefault(r["map"], {})
        cells[(r["planner"], int(r["length"]))] = MeanSd(m.get("mean"), m.get("sd"), int(m.get("n", 0)))
        if r["planner"] not in order.setdefault(r["map"], []):
            order[r["map"]].append(r["planner"])
        if int(r["length"]) not in lengths.setdefault(r["map"], []):
            lengths[r["map"]].append(int(r["length"]))
    return [Fig4Table(name, metric, [p for p in (planners or order[name]) if p in order[name]],
                      sorted(lengths[name]), cells) for name, cells in by_map.items()]
