#!/usr/bin/env python3
"""Writes issue 16's memory block of docs/BENCHMARKS.md (between the issue16 markers) from
docs/bench/issue16/memory.json (tools/bench_memory.sh) and, when present, big-checkpoint.json
(bolt_bench_big_checkpoint) and arm6-beta-log.json (tools/bench_arm6_beta_log.sh) beside it.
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
    for log in res.get("arm6_beta_logs", []):
        cks = log["checkpoints"]
        inc = [c for c in cks if c.get("incremental")]
        peak = log["peak_rss_bytes"] / 1e9
        same = ""
        if beta.get("current"):
            same = (" Same content hash as the rows above." if beta["current"]["content_hash"] == log["content_hash"]
                    else " **The content hash differs from the rows above.**")
        args = log.get("args", "")
        how = "" if args else ", default checkpoint settings"
        name = "arm6-beta-log" + ("-60s" if "60" in args else "")
        shared = (" (run beside the test suite: its times are not comparable, its peak RSS is what it shows)"
                  if args else "")
        recs = ", ".join(f"{c['seconds']:.2f}" for c in inc)
        fulls = [c for c in cks if not c.get("incremental")]
        lines += [f"With the incremental checkpoints (`tools/bench_arm6_beta_log.sh build docs/bench/issue16/{name}.json"
                  f"{' ' + args if args else ''}`, {log['commit']}{how}, {log['threads']} thread){shared}: peak RSS "
                  f"**{peak:.2f} GB** (goal 1.5 GB: **{'met' if peak <= 1.5 else 'missed'}**), "
                  f"{log['wall_seconds']:.0f} s, {log['vertices']:,} vertices, {log['edges']:,} edges, content hash "
                  f"{log['content_hash']}.{same} {len(cks)} checkpoints: {len(fulls)} full ("
                  + ", ".join(f"{c['seconds']:.2f} s, {c['bytes'] / 1e6:.0f} MB, {c['phase']}" for c in fulls) + ")"
                  + (f" and {len(inc)} log records ({recs} s; {sum(c['bytes'] for c in inc) / 1e6:.0f} MB in all)"
                     if inc else "") + ".", ""]
    if res.get("arm6_beta_logs"):
        lines += ["While it records a delta the builder stores nothing for edges that join a new vertex to earlier "
                  "ones in the order of the new vertex (the tile phase): it reads them back from the new vertices' "
                  "neighbour lists when it writes the record. The spool's merge records nothing (a full checkpoint "
                  "follows it). The wall times here are of a later session's machine, slower than the one of the rows "
                  "above (the unit test binary took 66 s there against about 45 s): they are not comparable with the "
                  "454 s above.", ""]
    lines += ["The quality criterion's interface data, on its own: 8 bytes per vertex while a vertex has none (a null "
              "table), and the record figure above for a vertex with one (its table included; the four points are one "
              "array of 4 d values). How many records a build holds depends on the space: with the quality criterion on "
              "from the first sample, `jobs/arm6/arm6-small.yaml` held 1.88 per vertex at its end, at most 49 on one "
              "vertex (`tools/bench_interface.sh`, docs/bench/issue13/interface-arm6-small.json, measured before the "
              "records were compacted).", ""] + list(extra) + ["<!-- issue16 end -->"]
    return "\n".join(lines) + "\n"


def big_checkpoint(path):
    """A synthetic 10^7-vertex roadmap (bolt_bench_big_checkpoint): the full checkpoint, then the
    incremental ones of a build that goes on from it, against the issue's full-size goals."""
    if not os.path.exists(path):
        return []
    b = json.load(open(path))
    write, read = b["write_seconds"], b["read_seconds"]
    inc = b.get("incremental")
    cmd = (f"build/tools/bolt_bench_big_checkpoint /tmp/big.h5 {b['vertices']} {round(b['edges'] / b['vertices'])} "
           f"{b['dimension']}")
    if inc:
        cmd += f" --incremental {inc['interval_s']:g} {inc['growth']:g}"
    out = [f"A synthetic roadmap at the issue's full size (`{cmd} > docs/bench/issue16/big-checkpoint.json`; random "
           "6-D vertices, each joined to the 5 before it), written as a full checkpoint and read back:", "",
           "| vertices | edges | file | full write | read, verify and rebuild | peak RSS: built / written / read |",
           "|---|---|---|---|---|---|",
           f"| {b['vertices']:,} | {b['edges']:,} | {b['file_bytes'] / 1e9:.2f} GB | {write:.1f} s | {read:.1f} s | "
           f"{b['peak_rss_gb_built']:.2f} / {b['peak_rss_gb_written']:.2f} / {b['peak_rss_gb_read']:.2f} GB |", ""]
    if not inc:
        return out + ["Incremental checkpoints: not measured in this results file.", ""]
    cks = inc["checkpoints"]
    recs = [c for c in cks if c["incremental"]]
    d = b["dimension"]

    def size(v, e):  # the roadmap's full checkpoint size, as CheckpointedBuild predicts it
        return v * (8 * d + 1) + 32 * e
    base = size(b["vertices"], b["edges"])
    out += [f"Then the build goes on from that file through `CheckpointedBuild` (a Bolt sampling phase in an "
            f"obstacle-free 6-D box, quality criterion off, edge clearing off: the synthetic edges are long, and a "
            f"spanner search over them explores the whole graph), with a checkpoint every {inc['interval_s']:g} s and a "
            f"stop once the roadmap has grown by {inc['growth'] * 100:g} % (of its full checkpoint's size). Each periodic "
            "checkpoint and the stop:", "",
            "| checkpoint | kind | new vertices | new edges | growth | bytes written | write time |",
            "|---|---|---|---|---|---|---|"]
    for i, c in enumerate(cks):
        g = (size(c["new_vertices"], c["new_edges"])) / base * 100
        kind = "log record" if c["incremental"] else "full"
        last = " (the stop)" if i == len(cks) - 1 else ""
        out.append(f"| {i + 1}{last} | {kind} | {c['new_vertices']:,} | {c['new_edges']:,} | {g:.2f} % | "
                   f"{c['bytes'] / 1e6:.2f} MB | {c['seconds'] * 1000:.1f} ms |")
    out.append("")
    worst = max(recs, key=lambda c: c["seconds"])
    grown = max(recs, key=lambda c: size(c["new_vertices"], c["new_edges"]))
    gpct = size(grown["new_vertices"], grown["new_edges"]) / base * 100
    per1 = grown["seconds"] / gpct if gpct > 0 else 0
    rate = sum(c["bytes"] for c in recs) / max(1e-9, sum(c["seconds"] for c in recs))
    resume = inc["resume_read_s"] + inc["resume_restore_s"]
    t = inc["torn_resume"]
    tres = t["read_s"] + t["restore_s"]
    out += [
        f"- **Periodic checkpoint after 1 % growth in at most 1 s**: every periodic checkpoint was a log record; the "
        f"slowest took {worst['seconds'] * 1000:.1f} ms, the largest ({gpct:.2f} % growth, {grown['bytes'] / 1e6:.2f} MB) "
        f"{grown['seconds'] * 1000:.1f} ms, i.e. {per1 * 1000:.1f} ms per 1 % (records written at "
        f"{rate / 1e6:.0f} MB/s with their fdatasync), against {write:.1f} s for the full write: "
        f"**{'met' if max(worst['seconds'], per1) <= 1 else 'missed'}**.",
        f"- **SIGTERM to exit 75 in at most 10 s**: from the stop request to the build's return (the last record "
        f"appended and flushed) {inc['stop_s']:.2f} s, then {inc.get('teardown_s', 0):.2f} s to free the builder "
        f"({inc.get('stop_vertices', 0):,} vertices), as the process does before it exits: "
        f"{inc['stop_s'] + inc.get('teardown_s', 0):.2f} s, "
        f"**{'met' if inc['stop_s'] + inc.get('teardown_s', 0) <= 10 else 'missed'}**. A signal only sets the flag "
        "the build polls between units (a sample here); `tests/integration/resume.sh` times the whole SIGTERM to "
        "exit 75 through the CLI at small size.",
        f"- **Resume in at most 60 s**: read and verify the file, restore the builder (its neighbour index rebuilt "
        f"over {inc['resume_vertices']:,} vertices) {resume:.1f} s ({inc['resume_read_s']:.1f} + "
        f"{inc['resume_restore_s']:.1f}); with the log's {t['records_replayed']} records replayed (below) "
        f"{tres:.1f} s: **{'met' if max(resume, tres) <= 60 else 'missed'}**. Peak RSS of the whole run "
        f"{inc['peak_rss_gb']:.2f} GB (the read holds the file's arrays beside the roadmap).",
        f"- **kill -9 during a log write, then resume**: the stop's record cut in half ({t['torn_bytes']:,} bytes on "
        f"disk) as a kill during its write leaves it: the resume dropped it, replayed the "
        f"{t['records_replayed']} records before it and gave the content hash {t['hash']} of a resume of the log cut "
        f"cleanly before that record: **{'same' if t['same_hash_as_the_log_cut_before_it'] else 'DIFFERENT'}**. That "
        "the build then ends with the uninterrupted build's hash is tested at small size "
        "(`CheckpointedBuild.ALogRecordTornAtAnyByteResumesToTheSameRoadmap`: every byte of the last record, and "
        "`tests/integration/resume.sh` 2b through the CLI).", ""]
    return out


def main():
    res = json.load(open(sys.argv[1]))
    folder = os.path.dirname(sys.argv[1])
    res["arm6_beta_logs"] = [json.load(open(os.path.join(folder, f))) for f in sorted(os.listdir(folder))
                             if f.startswith("arm6-beta-log") and f.endswith(".json")]
    doc = sys.argv[2]
    b = block(res, big_checkpoint(os.path.join(os.path.dirname(sys.argv[1]), "big-checkpoint.json")))
    write_block(doc, "<!-- issue16 begin", "<!-- issue16 end -->", b)
    print(b)


if __name__ == "__main__":
    main()
