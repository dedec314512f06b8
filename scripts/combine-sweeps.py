#!/usr/bin/env python3
"""Combine the runs.csv tables of several `curio sweep` runs over the same maps
and seeds (e.g. one per set of planners, or one per initialisation) into one
table that `curio sweep-merge` reads, so every planner is compared with every
other, paired by restart.

    scripts/combine-sweeps.py OUT.csv TABLE.csv[=SUFFIX[=MAP,MAP...]] ...

A SUFFIX is appended to that table's planner names ("topic-perplexity@sequential").
MAPs name that table's maps in sweep order, for tables whose map column does not
tell them apart (sweeps before maps in folders were named by folder).
Jobs are renumbered in the canonical order map -> planner -> restart. Only the
standard library is used."""
import csv
import sys


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    out, specs = argv[1], argv[2:]
    header, rows = None, []
    maps, planners = [], []
    for spec in specs:
        path, _, rest = spec.partition("=")
        suffix, _, names = rest.partition("=")
        with open(path, newline="") as f:
            table = list(csv.reader(f))
        if header is None:
            header = table[0]
        elif table[0] != header:
            sys.exit(f"{path}: its columns differ from the first table's")
        col = {name: i for i, name in enumerate(header)}
        # A sweep numbers job (m·P + p)·R + r: find its restart count R from the rows.
        restarts = 1 + max(int(r[col["restart"]]) for r in table[1:])
        while any((int(r[col["job"]]) - int(r[col["restart"]])) % restarts for r in table[1:]):
            restarts += 1
        per_map = len({r[col["planner"]] for r in table[1:]}) * restarts
        for r in table[1:]:
            r = list(r)
            if names:
                r[col["map"]] = names.split(",")[int(r[col["job"]]) // per_map]
            if suffix:
                r[col["planner"]] += "@" + suffix
            if r[col["map"]] not in maps:
                maps.append(r[col["map"]])
            if r[col["planner"]] not in planners:
                planners.append(r[col["planner"]])
            rows.append(r)
    col = {name: i for i, name in enumerate(header)}
    key = lambda r: (maps.index(r[col["map"]]), planners.index(r[col["planner"]]), int(r[col["restart"]]))
    rows.sort(key=lambda r: key(r) + (int(r[col["length"]]),))
    jobs, seen = {}, set()
    for r in rows:
        k = key(r)
        jobs.setdefault(k, len(jobs))
        if k + (r[col["length"]],) in seen:
            sys.exit(f"run {r[col['map']]} {r[col['planner']]} restart {r[col['restart']]} length "
                     f"{r[col['length']]} appears twice: give the tables different suffixes")
        seen.add(k + (r[col["length"]],))
        r[col["job"]] = str(jobs[k])
    with open(out, "w", newline="") as f:
        csv.writer(f, lineterminator="\n").writerows([header] + rows)


if __name__ == "__main__":
    main(sys.argv)
