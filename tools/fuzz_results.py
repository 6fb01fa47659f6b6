#!/usr/bin/env python3
"""The figures of a tools/fuzz.sh run as JSON (tools/fuzz.sh --json FILE calls this).

  fuzz_results.py OUT.json SECONDS COMMAND BUILD/fuzz TARGET...

Reads each target's libFuzzer log (BUILD/fuzz/logs/TARGET.log: the final stat:: lines), its
corpus and findings folders, and merges one entry per target into OUT.json (entries of other
targets already there are kept, so a run of some targets adds to a run of the others).
Python's standard library only.
"""
import json
import os
import re
import sys
import time


def main():
    out, secs, command, fuzzdir, targets = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4], sys.argv[5:]
    try:
        with open(out) as f:
            res = json.load(f)
    except (OSError, ValueError):
        res = {"targets": {}}
    for t in targets:
        log = open(os.path.join(fuzzdir, "logs", t + ".log"), errors="replace").read()
        stats = dict(re.findall(r"^stat::(\w+):\s*(\d+)", log, re.M))
        count = lambda d: len(os.listdir(d)) if os.path.isdir(d) else 0
        res["targets"][t] = {
            "seconds": secs,
            "command": command,
            "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime(os.path.getmtime(os.path.join(fuzzdir, "logs", t + ".log")))),
            "inputs_executed": int(stats.get("number_of_executed_units", 0)),
            "inputs_per_second": int(stats.get("average_exec_per_sec", 0)),
            "peak_rss_mb": int(stats.get("peak_rss_mb", 0)),
            "corpus_files": count(os.path.join(fuzzdir, "corpus", t)),
            "findings_open": count(os.path.join(fuzzdir, "findings", t)),
            "regression_inputs": count(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "fuzz",
                                                    "regressions", t)),
        }
    res["machine"] = f"{os.cpu_count()} cores"
    with open(out, "w") as f:
        json.dump(res, f, indent=2, sort_keys=True)
        f.write("\n")


if __name__ == "__main__":
    main()
