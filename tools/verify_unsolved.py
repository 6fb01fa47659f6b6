#!/usr/bin/env python3
"""Where the unsolved queries of a `bolt verify` run are (issue 13), from its --records CSV.

    bolt verify ROADMAP.h5 JOB.yaml --json --records R.csv > V.json
    tools/verify_unsolved.py V.json R.csv OUT.json

Groups the unsolved pairs of each set (random, blocked) by why they may have no solution: the
projection that separates them (bolt verify's separation estimate), a returned path that failed
the fine re-check, else the sizes of the roadmap components their two ends see (the largest one
each end sees; 0: none; a composite roadmap reports none). For each group
of unseparated pairs with an end off the largest component, the joint ranges of those ends: the
region of the joint space the roadmap never joined to the rest. Writes OUT.json
(tools/report_issue13.py tables the files docs/bench/issue13/unsolved-*.json).
"""
import csv
import json
import sys


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    verify = json.load(open(sys.argv[1]))
    rows = list(csv.DictReader(open(sys.argv[2])))
    names = [k[len("start_"):] for k in rows[0] if k.startswith("start_") and k != "start_component"] if rows else []
    largest = verify["largest_component"]
    # A composite's query engine reports no component an end sees (every figure 0).
    seen = any(int(r["start_component"]) or int(r["goal_component"]) for r in rows)
    out = {"file": verify["file"], "job": verify["job"], "vertices": verify["vertices"],
           "components": verify["components"], "largest_component": largest, "sets": {}}
    for name, inset in (("random", lambda r: r["in_random_set"] == "1"), ("blocked", lambda r: r["blocked"] == "1")):
        rs = [r for r in rows if inset(r)]
        unsolved = [r for r in rs if r["solved"] == "0"]
        groups = {}
        for r in unsolved:
            sizes = sorted((int(r["start_component"]), int(r["goal_component"])), reverse=True)
            if r["separated_by"]:
                key = ("separated", r["separated_by"], "")
            elif r["recheck_failed"] == "1":
                key = ("a path that failed the fine re-check", "", "")
            elif not seen:
                key = ("not separated (no component figures: a composite roadmap)", "", "")
            elif sizes[1] < largest:
                key = ("off the largest component", "", f"{sizes[1]:,}")
            else:
                key = ("both ends see the largest component", "", "")
            g = groups.setdefault(key, {"why": key[0], "separated_by": key[1], "other_component": key[2],
                                        "pairs": 0, "reference_solved": 0, "ends": []})
            g["pairs"] += 1
            if key[0] == "separated" and seen and sizes[1] < largest:
                g.setdefault("smaller_components", set()).add(sizes[1])
            g["reference_solved"] += int(r["rrt_runs_solved"]) > 0 or r["reference_found"] == "1"
            if key[0] == "off the largest component":
                end = "start" if int(r["start_component"]) < int(r["goal_component"]) else "goal"
                g["ends"].append([float(r[f"{end}_{n}"]) for n in names])
        listed = []
        for g in sorted(groups.values(), key=lambda g: (-g["pairs"], g["why"], g["other_component"])):
            ends = g.pop("ends")
            if "smaller_components" in g:  # the components the separated pairs' other ends see
                g["other_component"] = ", ".join(f"{c:,}" for c in sorted(g.pop("smaller_components")))
            if ends:
                g["end_ranges"] = {n: [min(e[j] for e in ends), max(e[j] for e in ends)] for j, n in enumerate(names)}
            listed.append(g)
        out["sets"][name] = {"queries": len(rs), "unsolved": len(unsolved), "groups": listed}
    with open(sys.argv[3], "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
