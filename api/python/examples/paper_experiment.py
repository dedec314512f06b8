#!/usr/bin/python3
"""The paper's experiment on your own map, and its Fig. 4 as a table.

Uploads MAP with its ground-truth LABELS (or reuses a ready map of the same
name), runs the four planners of Girdhar et al. at every path length from
several random starts on the server, and prints the mutual information of
each planner's labelling with the ground truth per path length, mean ± sd
over the restarts (and NMI beneath). With --out, also saves the runs table,
the aggregate and the server's Fig. 4 plots.

    examples/paper_experiment.py map.png labels.png                   # the paper's design: tens of minutes on 1024²
    examples/paper_experiment.py map.png labels.png --lengths 10,20 --restarts 3 --budget 20000   # seconds

The server is --server or $CURIO_SERVER (default http://127.0.0.1:8080), its
token --token or $CURIO_TOKEN.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # curio_client from this tree, if not installed

from curio_client import PAPER_LENGTHS, PAPER_PLANNERS, PAPER_RESTARTS, Client, CurioError  # noqa: E402


def numbers(text: str) -> list:
    return [int(v) for v in text.split(",") if v]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("map", type=Path, help="the map image (PNG, JPEG or TIFF)")
    parser.add_argument("labels", type=Path, help="its ground-truth label image, same size")
    parser.add_argument("--server", help="server URL (default $CURIO_SERVER or http://127.0.0.1:8080)")
    parser.add_argument("--token", help="access token (default $CURIO_TOKEN)")
    parser.add_argument("--planners", default=",".join(PAPER_PLANNERS), help="comma-separated (default: the paper's four)")
    parser.add_argument("--lengths", type=numbers, default=list(PAPER_LENGTHS), help="path lengths (default 20,40,80,160,320)")
    parser.add_argument("--restarts", type=int, default=PAPER_RESTARTS, help="random starts (default 20)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("-K", type=int, help="topics (default: the server's, 16)")
    parser.add_argument("--budget", type=int, help="token updates per step (default: the server's, 1,000,000)")
    parser.add_argument("--out", type=Path, help="save runs.csv, aggregate.csv and the plots here")
    parser.add_argument("--keep", action="store_true", help="keep the experiment on the server (default: delete it)")
    args = parser.parse_args()

    client = Client(args.server, args.token)
    extra = {k: v for k, v in (("K", args.K), ("budget", args.budget)) if v is not None}
    try:
        existing = client.maps.find(args.map.name)
        if existing is not None and existing.ready and existing.has_labels:
            my_map = existing
            print(f"using map {my_map.id} ({my_map.name}), already on the server", file=sys.stderr)
        else:
            my_map = client.maps.upload(args.map, labels=args.labels, progress=True)
        run = client.experiments.run(my_map, planners=args.planners.split(","), lengths=args.lengths,
                                     restarts=args.restarts, seed=args.seed, progress=True, **extra)
        print(run.fig4_table("mi_truth_words"))
        print()
        print(run.fig4_table("nmi_truth_words"))
        if args.out:
            args.out.mkdir(parents=True, exist_ok=True)
            for name in ("runs.csv", "runs.json", "aggregate.csv", "mi_vs_truth.png", "mi_vs_truth.svg"):
                client.experiments.download(run, name, args.out)
            print(f"\nsaved runs.csv, runs.json, aggregate.csv and the Fig. 4 plots in {args.out}", file=sys.stderr)
        if not args.keep:
            run.delete()
    except CurioError as e:
        print(f"paper_experiment: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
