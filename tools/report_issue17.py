#!/usr/bin/env python3
"""docs/BENCHMARKS.md's issue-17 block from the committed results (docs/bench/issue17):

  report_issue17.py docs/bench/issue17 docs/BENCHMARKS.md

soak.json (tools/soak.sh --json) and fuzz.json (tools/fuzz.sh --json); rewrites the block between
<!-- issue17:begin --> and <!-- issue17:end --> (appended at the end the first time).
Python's standard library only.
"""
import json
import os
import re
import sys


def fmt_counts(d):
    return ", ".join(f"{k} {v}" for k, v in sorted(d.items(), key=lambda kv: -kv[1])) or "-"


def soak(d):
    s = json.load(open(os.path.join(d, "soak.json")))
    t = s["totals"]
    # Older results lack the per-kill count; when every build matched, every kill's build did.
    per_kill = t.get("kills_resumed_to_the_hash", t["kills"] if t["matches"] == t["resumed_builds"] else None)
    out = [f"#### Soak: `{s['command']}`", "",
           f"{s['date']}, {s['machine']}, threads: {s['threads']}, {s['wall_seconds']:.0f} s in all. "
           f"**{per_kill} of {t['kills']} kills -9 were resumed to the uninterrupted content hash: the kills, "
           f"SIGTERM storms and full disks fell in {t['resumed_builds']} builds of 3 to 6 events each, and "
           f"{t['matches']} of those {t['resumed_builds']} resumed builds ended with the hash; "
           f"{t['unreadable_files']} unreadable files; {t['kills']} kills -9 landed, "
           f"{t['storms']} SIGTERM storms, {t['full_disk_runs']} full-disk runs; {t['problems']} other problems.**", "",
           "| job | uninterrupted hash | uninterrupted build | kills -9 (by phase when it landed) | of them during a checkpoint write | "
           "resumed builds matched | unreadable files | SIGTERM storms | full-disk runs |",
           "|---|---|---|---|---|---|---|---|---|"]
    for name, j in s["jobs"].items():
        out.append(f"| {name} | {j['reference_hash']} | {j['reference_seconds']:.1f} s | {j['kills']}: "
                   f"{fmt_counts(j['kills_by_phase'])} | {fmt_counts(j['kills_in_checkpoint_writes_by_phase'])} | "
                   f"{j['matches']} / {j['resumed_builds']} | {j['unreadable_files']} | {j['storms']}: "
                   f"{fmt_counts(j['storm_outcomes'])} | {j['full_disk_runs']}: {fmt_counts(j['full_disk_outcomes'])} |")
    out += ["", "Kills sent to the whole process group (the build and its forked checkpoint writer): " +
            ", ".join(f"{n} {j['kills_to_the_process_group']}" for n, j in s["jobs"].items()) +
            "; runs with the background writer: " +
            ", ".join(f"{n} {j['kills_with_background_writer']}" for n, j in s["jobs"].items()) +
            ". Longest SIGTERM-storm-to-exit: " +
            ", ".join(f"{n} {j['storm_max_seconds_to_exit']} s" for n, j in s["jobs"].items()) + "."]
    for name, j in s["jobs"].items():
        for p in j["problems"]:
            out.append(f"- {name}: PROBLEM {p}")
    return "\n".join(out)


def fuzz(d):
    f = json.load(open(os.path.join(d, "fuzz.json")))
    ts = f["targets"]
    out = ["#### Fuzzing: `tools/fuzz.sh 600` (libFuzzer, ASan + UBSan, clang 14)", "",
           f"{len(ts)} targets, {f['machine']}, two targets at a time. "
           f"**Open findings: {sum(t['findings_open'] for t in ts.values())}; "
           f"shortest run {min(t['seconds'] for t in ts.values())} s.** Inputs found and fixed are kept in "
           "tests/fuzz/regressions (replayed by the plain suite).", "",
           "| target | seconds | inputs run | inputs/s | corpus | peak RSS | open findings | kept regression inputs | ended |",
           "|---|---|---|---|---|---|---|---|---|"]
    for name in sorted(ts):
        t = ts[name]
        out.append(f"| {name} | {t['seconds']} | {t['inputs_executed']:,} | {t['inputs_per_second']:,} | "
                   f"{t['corpus_files']} | {t['peak_rss_mb']} MB | {t['findings_open']} | {t['regression_inputs']} | "
                   f"{t['date']} |")
    return "\n".join(out)


def main():
    d, md = sys.argv[1], sys.argv[2]
    parts = []
    if os.path.exists(os.path.join(d, "fuzz.json")):
        parts.append(fuzz(d))
    if os.path.exists(os.path.join(d, "soak.json")):
        parts.append(soak(d))
    block = ("<!-- issue17:begin (tools/report_issue17.py writes this block) -->\n" + "\n\n".join(parts) +
             "\n<!-- issue17:end -->")
    text = open(md).read()
    if "<!-- issue17:begin" in text:
        text = re.sub(r"<!-- issue17:begin.*?<!-- issue17:end -->", lambda m: block, text, flags=re.S)
    else:
        text = text.rstrip("\n") + "\n\n" + block + "\n"
    open(md, "w").write(text)


if __name__ == "__main__":
    main()
