#!/usr/bin/env python3
"""Writes issue 16's memory block of docs/BENCHMARKS.md (between the issue16 markers) from
docs/bench/issue16/memory.json (tools/bench_memory.sh) and, when present, big-checkpoint.json
beside it (bolt_bench_big_checkpoint).
    tools/report_issue16.py docs/bench/issue16/memory.json docs/BENCHMARKS.md
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from doc_block import write_block  # noqa: E402


def gb(kb):
    return kb * 1024 / 1e9


def block(res, extra=()):
    lines = ["<!-- issue16 begin: written by tools/report_issue16.py from docs/bench/issue16/memory.json; do not edit -->",
             "",
             "Reproduce: `FULL=1 BASELINE_BOLT=OLD/tools/bolt tools/bench_memory.sh build docs/bench/issue16/memory.json` "
             "then `tools/report_issue16.py docs/bench/issue16/memory.json docs/BENCHMARKS.md`.",
             "",
             "Bytes of the in-memory roadmap (`bolt_bench_memory`: a lattice with its axis edges, each part measured on "
             "its own; resident bytes, with the heap's count beside it in brackets, which adds vectors' reserved but "
             "untouched capacity):",
             "",
             "| joints | vertices | edges | graph per vertex | neighbour index per vertex | **together (goal 8 d + 32)** "
             "| **per edge (goal 16)** | interface table per vertex (empty) | one interface record |",
             "|---|---|---|---|---|---|---|---|---|"]
    for m in res["bench_memory"]:
        gv, ge, nn = m["graph_bytes_per_vertex"], m["graph_bytes_per_edge"], m["neighbour_index_bytes_per_vertex"]
        it, rec = m["interface_table_bytes_per_vertex"], m["interface_record_bytes"]
        both = gv["resident"] + nn["resident"]
        lines.append(
            f"| {m['dimension']} | {m['vertices']:,} | {m['edges']:,} | {gv['resident']:.1f} ({gv['heap']:.1f}) | "
            f"{nn['resident']:.1f} ({nn['heap']:.1f}) | **{both:.1f}** of {m['goal_bytes_per_vertex']}: "
            f"{'met' if m['vertex_goal_met'] else 'missed'} | **{ge['resident']:.1f}** ({ge['heap']:.1f}): "
            f"{'met' if m['edge_goal_met'] else 'missed'} | {it['resident']:.1f} | {rec['resident']:.0f} |")
    lines += ["",
              "The graph per vertex is its coordinates (8 d), its type (1), its adjacency head (8: slot offset, count, "
              "size class) and its union-find entry (4); per edge, an adjacency entry of 4 bytes at each end, in slots of "
              "a power of two (at most twice the degree). The neighbour index is the kd-tree's ids and splits: it reads "
              "the roadmap's coordinates instead of a copy. Where the heap figure is larger, it is the coordinate "
              "vector's doubling reserve (up to 2x at 12 joints here), address space that is never touched.", ""]
    beta = res.get("arm6_beta", {})
    if beta:
        lines += ["`jobs/arm6/arm6-beta.yaml` built to completion (peak RSS by GNU time; the baseline is the bolt binary "
                  "of an earlier commit, run in the same script at the same time):", "",
                  "| build | threads | peak RSS | wall time | vertices | edges | content hash | file |",
                  "|---|---|---|---|---|---|---|---|"]
        for name in ("baseline", "current"):
            if name in beta:
                b = beta[name]
                lines.append(f"| {name} ({b.get('commit', 'unknown')}) | {b['threads']} | **{gb(b['peak_rss_kb']):.2f} GB** | {b['wall_seconds']:.0f} s | "
                             f"{b['vertices']:,} | {b['edges']:,} | {b['content_hash']} | {b['file_bytes'] / 1e6:.0f} MB |")
        if "current" in beta:
            c = beta["current"]
            verdict = "met" if gb(c["peak_rss_kb"]) <= 1.5 else "missed"
            same = ""
            if "baseline" in beta:
                same = (" The content hash is the baseline's." if beta["baseline"]["content_hash"] == c["content_hash"]
                        else " **The content hash differs from the baseline's.**")
                same += f" Peak RSS {beta['baseline']['peak_rss_kb'] / c['peak_rss_kb']:.2f}x lower."
            lines += ["", f"Goal \"arm6-beta peaks at most 1.5 GB RSS\": {gb(c['peak_rss_kb']):.2f} GB, **{verdict}**.{same}", ""]
    lines += ["The quality criterion's interface data, on its own: 8 bytes per vertex while a vertex has none (a null "
              "table), and the record figure above for a vertex with one (its table included; the four points are one "
              "array of 4 d values). How many records a build holds depends on the space: with the quality criterion on "
              "from the first sample, `jobs/arm6/arm6-small.yaml` held 1.88 per vertex at its end, at most 49 on one "
              "vertex (`tools/bench_interface.sh`, docs/bench/issue13/interface-arm6-small.json, measured before the "
              "records were compacted).", ""] + list(extra) + ["<!-- issue16 end -->"]
    return "\n".join(lines) + "\n"


def big_checkpoint(path):
    """The full checkpoint of a synthetic 10^7-vertex roadmap (bolt_bench_big_checkpoint), against
    the issue's full-size goals."""
    if not os.path.exists(path):
        return []
    b = json.load(open(path))
    write, read = b["write_seconds"], b["read_seconds"]
    return ["A full checkpoint of a synthetic roadmap at the issue's full size (`build/tools/bolt_bench_big_checkpoint "
            f"/tmp/big.h5 {b['vertices']} {round(b['edges'] / b['vertices'])} {b['dimension']} > "
            "docs/bench/issue16/big-checkpoint.json`; random 6-D vertices, each joined to the 5 before it):", "",
            "| vertices | edges | file | full write | read, verify and rebuild (a resume) | peak RSS: built / written / read |",
            "|---|---|---|---|---|---|",
            f"| {b['vertices']:,} | {b['edges']:,} | {b['file_bytes'] / 1e9:.2f} GB | {write:.1f} s | {read:.1f} s | "
            f"{b['peak_rss_gb_built']:.2f} / {b['peak_rss_gb_written']:.2f} / {b['peak_rss_gb_read']:.2f} GB |", "",
            f"Against the full-size goals: resume in at most 60 s: {read:.1f} s here for the file alone, "
            f"**{'met' if read <= 60 else 'missed'}** for this part (a build also rebuilds its neighbour index). A periodic "
            f"checkpoint after 1 % growth in at most 1 s and SIGTERM to exit 75 in at most 10 s: every checkpoint is still "
            f"a full write ({write:.1f} s), so **missed** until the incremental log exists (not built yet); "
            f"the stop would take {write:.1f} s of writing plus the sample in hand.", ""]


def main():
    res = json.load(open(sys.argv[1]))
    doc = sys.argv[2]
    b = block(res, big_checkpoint(os.path.join(os.path.dirname(sys.argv[1]), "big-checkpoint.json")))
    write_block(doc, "<!-- issue16 begin", "<!-- issue16 end -->", b)
    print(b)


if __name__ == "__main__":
    main()
