#!/usr/bin/python3
"""Dense ORB words against none (docs/reproduction.md §2): Z_b's MI with the truth per map, and
exploration MI paired by (map, planner, restart) with the main run's same restarts.

    scripts/dense-orb-tables.py 'MAIN/*/runs-shard-*.csv' STEP='DENSE/*/runs-shard-0-of-4.csv' ...

MAIN: the 20-restart run's sweep tables; each STEP=GLOB: the sweep tables of one dense step (run
as shard 0 of 20 restarts, so restart r has the main run's seed and start). Headline lengths are
those of docs/reproduction.md. Needs scipy (Debian's python3-scipy)."""
import csv
import glob
import statistics
import sys

from scipy.stats import wilcoxon

HEADLINE = {'dubai-t2': 100, 'dubai-t5': 100, 'dubai-t1': 80, 'dubai-t3': 60, 'dubai-t6': 80, 'dubai-t8': 60}


def load(pattern):
    mi, zb = {}, {}
    for path in glob.glob(pattern):
        for r in csv.DictReader(open(path)):
            mi[(r['map'], r['planner'], int(r['length']), int(r['restart']))] = float(r['mi_truth_words'])
            zb[r['map']] = (float(r['mi_zb_truth_words']), float(r['nmi_zb_truth_words']))
    return mi, zb


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    base, zb0 = load(argv[1])
    dense = {}
    for spec in argv[2:]:
        step, _, pattern = spec.partition('=')
        dense[step] = load(pattern)
    print("| map | Z_b MI (NMI), no dense | " + " | ".join(f"step {s}" for s in dense) + " |")
    print("|---|---|" + "---|" * len(dense))
    for m in HEADLINE:
        cells = [f"{zb0[m][0]:.3f} ({zb0[m][1]:.3f})"]
        for _, zb in dense.values():
            z = zb.get(m)
            cells.append(f"{z[0]:.3f} ({z[1]:.3f}, {100 * (z[0] / zb0[m][0] - 1):+.1f}%)" if z else "")
        print(f"| {m} | " + " | ".join(cells) + " |")
    for step, (mi, _) in dense.items():
        print(f"\nstep {step}: exploration MI with the truth, dense / none, paired by restart")
        print("| planner | length | mean none | mean dense | ratio | pairs higher | p |")
        print("|---|---|---|---|---|---|---|")
        for p in sorted({k[1] for k in mi}):
            for name, length in (("headline", None), ("40", 40), ("160", 160)):
                pairs = [(base[k], x) for k, x in mi.items()
                         if k[1] == p and k[2] == (length or HEADLINE[k[0]]) and k in base]
                if not pairs:
                    continue
                a, b = [x for x, _ in pairs], [y for _, y in pairs]
                higher = sum(y > x for x, y in pairs)
                pv = wilcoxon(b, a).pvalue if any(x != y for x, y in pairs) else 1.0
                print(f"| {p} | {name} | {statistics.mean(a):.3f} | {statistics.mean(b):.3f} | "
                      f"{statistics.mean(b) / statistics.mean(a):.3f} | {higher}/{len(a)} | {pv:.3g} |")


if __name__ == "__main__":
    main(sys.argv)
