#!/usr/bin/env python3
"""Writes issue 14's query-engine block of docs/BENCHMARKS.md (between the issue14 markers) from
docs/bench/issue14: same-hash.json (tools/bench_same_hash.sh: the builds of the commit before
the one A* and of it), shortcut-*.json (bolt_bench_shortcut: Bolt's shortcutter against OMPL's
PathSimplifier) and astar-ur5-cell-{base,new}.json (bolt_bench_astar with both binaries).
    tools/report_issue14.py docs/bench/issue14 docs/BENCHMARKS.md
"""
import glob
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from doc_block import write_block  # noqa: E402

BEGIN = "<!-- issue14 begin: written by tools/report_issue14.py from docs/bench/issue14; do not edit -->"
END = "<!-- issue14 end -->"


def same_hash_rows(same):
    """Per job and binary: the fastest run; a hash that differs between repeats is shown too."""
    by_job = {}
    for r in same["runs"]:
        cur = by_job.setdefault(r["job"], {})
        old = cur.get(r["binary"])
        if old is None:
            cur[r["binary"]] = dict(r)
            continue
        if r["content_hash"] not in old["content_hash"].split(" / "):
            old["content_hash"] += " / " + r["content_hash"]
        old["seconds"] = min(old["seconds"], r["seconds"])
    return by_job


def block(folder):
    lines = [BEGIN, ""]
    same = json.load(open(os.path.join(folder, "same-hash.json")))
    lines += ["**The same roadmaps.** "
              f"Reproduce: `{same['command']}` (BASE: `tools/bolt` of a build of the commit before, 3ab5693; "
              "NEW: this one's; times: the fastest of the repeats, 1 thread).", "",
              "| job | vertices | edges | content hash before | after | same | build s before | after | after / before |",
              "|---|---|---|---|---|---|---|---|---|"]
    all_same = True
    for job, r in same_hash_rows(same).items():
        b, n = r["base"], r["new"]
        ok = b["content_hash"] == n["content_hash"] and b["vertices"] == n["vertices"] and b["edges"] == n["edges"]
        all_same = all_same and ok
        lines.append(f"| `{job}` | {n['vertices']:,} | {n['edges']:,} | {b['content_hash']} | {n['content_hash']} | "
                     f"{'yes' if ok else '**no**'} | {b['seconds']:.2f} | {n['seconds']:.2f} | "
                     f"{n['seconds'] / b['seconds']:.2f} |")
    lines += ["", "Every roadmap " + ("is bit-identical" if all_same else "is **not** bit-identical") +
              " (the builder uses the A\\* for its stretch checks and the shortcutter's greedy pass for "
              "the smoothed-path check).", ""]

    base = os.path.join(folder, "astar-ur5-cell-base.json")
    new = os.path.join(folder, "astar-ur5-cell-new.json")
    if os.path.exists(base) and os.path.exists(new):
        b, n = json.load(open(base)), json.load(open(new))
        lines += ["The Bolt planner's search on a 5-minute UR5 work-cell roadmap (`bolt_bench_astar ROADMAP.h5 "
                  "--queries 2000 --json F`, run with the binary of the commit before and with this one; "
                  f"{n[0]['vertices']:,} vertices, {n[0]['edges']:,} edges):", "",
                  "| heuristic | mean µs before | after | p50 µs before | after | expansions before | after | "
                  "landmark build s before | after |", "|---|---|---|---|---|---|---|---|---|"]
        for x, y in zip(b, n):
            lines.append(f"| {y['heuristic']} | {x['mean_us']:.0f} | {y['mean_us']:.0f} | {x['p50_us']:.0f} | "
                         f"{y['p50_us']:.0f} | {x['expansions']:.1f} | {y['expansions']:.1f} | "
                         f"{x['build_seconds']:.3f} | {y['build_seconds']:.3f} |")
        lines.append("")

    rows = [json.load(open(f)) for f in sorted(glob.glob(os.path.join(folder, "shortcut-*.json")))]
    if rows:
        lines += ["**Bolt's shortcutter against OMPL's PathSimplifier** on the Bolt planner's raw paths of blocked "
                  "query pairs (`bolt_bench_shortcut ROADMAP.h5 JOB.yaml --queries 400 --time-limit 2 --rounds R "
                  "--json F`; both through the same OMPL motion checks, in alternating order; maps: the roadmaps of "
                  "the first table, UR5: `jobs/shared/ur5-cell.yaml` with `budget.max_seconds: 300`, 2 threads). "
                  "The Bolt planner smooths with rounds 1 (the default; 0 is the greedy pass alone):", "",
                  "| roadmap | pairs solved | raw states | rounds | OMPL smoothed / raw | Bolt smoothed / raw | "
                  "**Bolt / OMPL length** | OMPL ms p50 | Bolt ms p50 | Bolt / OMPL time p50 | re-check failed "
                  "(OMPL / Bolt / raw) |",
                  "|---|---|---|---|---|---|---|---|---|---|---|"]
        for r in rows:
            o, b = r["ompl"], r["bolt"]
            name = os.path.basename(r["job"]).replace(".yaml", "")
            lines.append(f"| {name} | {r['solved']} of {r['queries']} | {r['raw_states_mean']:.1f} | {r['rounds']} | "
                         f"{o['ratio_to_raw']:.4f} | {b['ratio_to_raw']:.4f} | **{b['ratio_to_ompl']:.4f}** | "
                         f"{o['ms_p50']:.3f} | {b['ms_p50']:.3f} | {b['ms_p50'] / o['ms_p50']:.2f} | "
                         f"{o['recheck_failed']} / {b['recheck_failed']} / {r.get('raw_recheck_failed', '-')} |")
        lines.append("")
    lines.append(END)
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: report_issue14.py docs/bench/issue14 docs/BENCHMARKS.md")
    write_block(sys.argv[2], BEGIN, END, block(sys.argv[1]))
