#!/usr/bin/python3
"""Markdown tables for docs/reproduction.md from a `curio sweep-merge` output
directory (runs.csv + runs.json):

    scripts/reproduction-tables.py DIR WIDTHS [NEW_PLANNER]

WIDTHS is map=width_in_cells,... ; the headline length of a map is the swept
length nearest its width. Per-map tests are the sweep's own (runs.json, paired
Wilcoxon over restarts); the pooled test over every (map, restart) pair uses
scipy.stats.wilcoxon (Debian's python3-scipy) when it is installed."""
import csv
import json
import statistics
import sys
from collections import defaultdict

PAPER = ["random-walk", "stochastic-coverage", "word-perplexity", "topic-perplexity"]


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    out_dir, widths = argv[1], dict((k, int(v)) for k, v in (x.split("=") for x in argv[2].split(",")))
    new = argv[3] if len(argv) > 3 else None
    rows = list(csv.DictReader(open(f"{out_dir}/runs.csv")))
    stats = json.load(open(f"{out_dir}/runs.json"))["statistics"]
    tests = [t for t in stats["paired_tests"] if t["metric"] == "mi_truth_words"]
    ceiling = stats["batch_vs_truth"]
    values = defaultdict(dict)  # (map, planner, length) -> restart -> MI
    for r in rows:
        if r["mi_truth_words"]:
            values[(r["map"], r["planner"], int(r["length"]))][int(r["restart"])] = float(r["mi_truth_words"])
    maps = list(dict.fromkeys(r["map"] for r in rows))
    planners = list(dict.fromkeys(r["planner"] for r in rows))
    lengths = sorted({int(r["length"]) for r in rows})

    def mean(m, p, l):
        v = values.get((m, p, l), {})
        return statistics.mean(v.values()) if v else float("nan")

    def test(m, l, a, b):
        for t in tests:
            if t["map"] == m and t["length"] == l and {t["a"], t["b"]} == {a, b}:
                return t
        return None

    print("### Mean MI with the truth (bits) per map and length\n")
    for m in maps:
        print(f"**{m}** (width {widths.get(m, '?')} cells; Z_b vs truth {ceiling.get(m, {}).get('mi_truth_words', float('nan')):.3f} bits)\n")
        print("| planner | " + " | ".join(str(l) for l in lengths) + " |")
        print("|---|" + "---|" * len(lengths))
        for p in planners:
            cells = []
            for l in lengths:
                v = list(values.get((m, p, l), {}).values())
                cells.append(f"{statistics.mean(v):.3f} ± {statistics.stdev(v):.3f}" if len(v) > 1 else "")
            print(f"| {p} | " + " | ".join(cells) + " |")
        print()

    print("### Headline: the length nearest each map's width\n")
    print("| map | length | best of the paper's four | next best | ratio | p (Wilcoxon) | r | topic-perplexity / best other | "
          + (f"{new} / best of four | p | r |" if new else ""))
    print("|---|---|---|---|---|---|---|---|" + ("---|---|---|" if new else ""))
    ratios, new_ratios, tp_ratios = [], [], []
    pooled_a, pooled_b = [], []
    for m in maps:
        l = min(lengths, key=lambda x: (abs(x - widths.get(m, 80)), x))
        ranked = sorted(PAPER, key=lambda p: -mean(m, p, l))
        best, second = ranked[0], ranked[1]
        t = test(m, l, best, second)
        ratio = mean(m, best, l) / mean(m, second, l)
        ratios.append(ratio)
        other = max((p for p in PAPER if p != "topic-perplexity"), key=lambda p: mean(m, p, l))
        tp = mean(m, "topic-perplexity", l) / mean(m, other, l)
        tp_ratios.append(tp)
        line = (f"| {m} | {l} | {best} {mean(m, best, l):.3f} | {second} {mean(m, second, l):.3f} | {ratio:.2f} | "
                f"{t['p_value']:.3g} | {t['rank_biserial'] * (1 if t['a'] == best else -1):+.2f} | {tp:.2f} |")
        if new:
            tn = test(m, l, new, best)
            nr = mean(m, new, l) / mean(m, best, l)
            new_ratios.append(nr)
            line += f" {nr:.2f} | {tn['p_value']:.3g} | {tn['rank_biserial'] * (1 if tn['a'] == new else -1):+.2f} |"
            common = sorted(set(values[(m, new, l)]) & set(values[(m, best, l)]))
            pooled_a += [values[(m, new, l)][r] for r in common]
            pooled_b += [values[(m, best, l)][r] for r in common]
        print(line)
    print()
    print(f"Median over maps: best-of-four / next best {statistics.median(ratios):.2f}; "
          f"topic perplexity / best other {statistics.median(tp_ratios):.2f} "
          f"(range {min(tp_ratios):.2f}-{max(tp_ratios):.2f})" +
          (f"; {new} / best of four {statistics.median(new_ratios):.2f} (range {min(new_ratios):.2f}-{max(new_ratios):.2f})"
           if new else ""))
    pairs = [("topic-perplexity", p) for p in PAPER if p != "topic-perplexity"]
    pairs += [("stochastic-coverage", "random-walk"), ("word-perplexity", "stochastic-coverage")]
    if new:
        pairs += [(new, p) for p in PAPER]
    extra = [p for p in planners if p not in PAPER and p != new and "@" not in p]
    pairs += [(p, new) for p in extra]
    pooled_table(values, maps, lengths, pairs)
    initialisation_table(rows, values, maps, lengths)
    if new and pooled_a:
        try:
            from scipy import stats as st
            w = st.wilcoxon(pooled_a, pooled_b)
            wins = sum(a > b for a, b in zip(pooled_a, pooled_b))
            print(f"\nPooled over {len(pooled_a)} (map, restart) pairs at the headline lengths: {new} higher in {wins}; "
                  f"Wilcoxon W = {w.statistic:g}, p = {w.pvalue:.3g}")
        except ImportError:
            pass


def pooled(values, maps, lengths, a, b):
    """Paired differences a - b over every (map, restart) both have, per length: (n, wins, p)."""
    try:
        from scipy import stats as st
    except ImportError:
        return None
    out = {}
    for l in lengths:
        xa, xb = [], []
        for m in maps:
            va, vb = values.get((m, a, l), {}), values.get((m, b, l), {})
            for r in sorted(set(va) & set(vb)):
                xa.append(va[r])
                xb.append(vb[r])
        if len(xa) >= 2 and any(x != y for x, y in zip(xa, xb)):
            out[l] = (len(xa), sum(x > y for x, y in zip(xa, xb)), st.wilcoxon(xa, xb).pvalue)
    return out


def initialisation_table(rows, values, maps, lengths, suffix="@sequential"):
    """Uniform against sequential initial labels, paired by (map, restart): per planner and length."""
    seq = [p for p in PAPER if any((m, p + suffix, l) in values for m in maps for l in lengths)]
    if not seq:
        return
    print("\n### Initial labels: uniform (default) against sequential\n")
    zb = {}
    for r in rows:
        if r["mi_zb_truth_words"]:
            zb[(r["map"], r["planner"].endswith(suffix))] = float(r["mi_zb_truth_words"])
    for m in maps:
        if (m, True) in zb:
            print(f"- {m}: Z_b's MI with the truth {zb[(m, False)]:.3f} bits uniform, {zb[(m, True)]:.3f} sequential")
    print("\n| planner | " + " | ".join(f"{l}: uniform / sequential (ratio; uniform higher in; p)" for l in lengths) + " |")
    print("|---|" + "---|" * len(lengths))
    all_u, all_s = [], []
    for p in seq:
        cells = []
        for l in lengths:
            u, q = [], []
            for m in maps:
                vu, vs = values.get((m, p, l), {}), values.get((m, p + suffix, l), {})
                for r in sorted(set(vu) & set(vs)):
                    u.append(vu[r])
                    q.append(vs[r])
            all_u += u
            all_s += q
            if not u:
                cells.append("")
                continue
            res = pooled(values, maps, [l], p, p + suffix)
            pv = f"{res[l][2]:.2g}" if res and l in res else "-"
            cells.append(f"{statistics.mean(u):.3f} / {statistics.mean(q):.3f} ({statistics.mean(u) / statistics.mean(q):.2f}; "
                         f"{sum(a > b for a, b in zip(u, q))}/{len(u)}; p={pv})")
        print(f"| {p} | " + " | ".join(cells) + " |")
    if all_u:
        ratios = [a / b for a, b in zip(all_u, all_s) if b > 0]
        print(f"\nOver all {len(all_u)} (map, planner, length, restart) pairs: uniform higher in "
              f"{sum(a > b for a, b in zip(all_u, all_s))}; mean MI {statistics.mean(all_u):.3f} vs {statistics.mean(all_s):.3f} "
              f"({statistics.mean(all_u) / statistics.mean(all_s) - 1:+.0%}); median per-pair ratio {statistics.median(ratios):.2f}")


def pooled_table(values, maps, lengths, pairs):
    print("\n### Pooled over maps: paired by (map, restart), Wilcoxon signed-rank\n")
    print("| a vs b | " + " | ".join(str(l) for l in lengths) + " |")
    print("|---|" + "---|" * len(lengths))
    for a, b in pairs:
        res = pooled(values, maps, lengths, a, b)
        if res is None:
            return
        cells = [f"{res[l][1]}/{res[l][0]} higher, p={res[l][2]:.2g}" if l in res else "" for l in lengths]
        print(f"| {a} vs {b} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main(sys.argv)
