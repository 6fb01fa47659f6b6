#!/usr/bin/env python3
"""Tables and plots of the issue-13 measurements, from the committed results in DIR
(docs/bench/issue13): rewrites the block between <!-- issue13:begin --> and <!-- issue13:end -->
of BENCHMARKS.md and, when matplotlib is importable, writes DIR/*.png.

    tools/report_issue13.py docs/bench/issue13 docs/BENCHMARKS.md

Files read (each optional; a missing one leaves its table out):
  anytime/NAME-<T>min.build.json, .verify.json   tools/anytime.sh
  anytime/NAME-tiles.build.json                   its tile-phase stop (the projection's first interval)
  spars2/NAME-<S>.build.json, .verify.json        bolt spars2-ompl + bolt verify
  estimate-NAME.json, tiles-NAME.build.json       bolt estimate --json, the tile-phase build
  stretch.json                                    tools/bench_stretch.sh
  sampling-NAME.json                              tools/bench_sampling.sh
  composite/NAME-composite-<T>min.verify.json,    tools/anytime_composite.sh (T per part)
    .compose.json, composite/PART-<T>min.build.json
  query-ab-NAME.json                              tools/bench_verify_ab.sh
  search-weight-NAME.json                         tools/bench_search_weight.sh
  quick-search-NAME.json                          tools/bench_planner_settings.sh
  lattice-variants-NAME.json                      tools/bench_lattice_variants.sh
  checkpoint-log-NAME.json                        tools/bench_checkpoint_log.sh
  spread-guards-NAME.json                         the coverage-spread experiment (twelfth session)
"""
import glob
import json
import os
import re
import sys


def load(path):
    with open(path) as f:
        return json.load(f)


def named_results(d, prefix):
    """(NAME, contents) of every DIR/PREFIXNAME.json, by name."""
    files = sorted(glob.glob(os.path.join(d, prefix + "*.json")))
    return [(os.path.basename(f)[len(prefix):-len(".json")], load(f)) for f in files]


def pct(x):
    return f"{100 * x:.1f} %"


def anytime_rows(d):
    rows = []
    for b in glob.glob(os.path.join(d, "anytime", "*min.build.json")):
        m = re.match(r"(.*)-(\d+)min\.build\.json$", os.path.basename(b))
        v = b.replace(".build.json", ".verify.json")
        if not m or not os.path.exists(v):
            continue
        rows.append((m.group(1), int(m.group(2)), load(b), load(v)))
    return sorted(rows, key=lambda r: (r[0], r[1]))


def spars2_rows(d):
    rows = []
    for b in glob.glob(os.path.join(d, "spars2", "*.build.json")):
        v = b.replace(".build.json", ".verify.json")
        if os.path.exists(v):
            bj = load(b)
            rows.append((os.path.basename(b).split("-spars2")[0], bj["seconds"], bj, load(v)))
    return sorted(rows, key=lambda r: (r[0], r[1]))


def composite_rows(d):
    """(name, T per part, compose json, [part build jsons], verify json), by name and T."""
    rows = []
    for v in glob.glob(os.path.join(d, "composite", "*-composite-*min.verify.json")):
        m = re.match(r"(.*)-composite-(\d+)min\.verify\.json$", os.path.basename(v))
        c = v.replace(".verify.json", ".compose.json")
        if not m or not os.path.exists(c) or os.path.getsize(v) == 0 or os.path.getsize(c) == 0:
            continue  # a stop still running
        cj = load(c)
        builds = []
        for part in cj["parts"]:
            pname = re.sub(r"-\d+min\.h5$", "", os.path.basename(part["file"]))
            pb = os.path.join(d, "composite", f"{pname}-{m.group(2)}min.build.json")
            builds.append((pname, load(pb) if os.path.exists(pb) and os.path.getsize(pb) else None))
        rows.append((m.group(1), int(m.group(2)), cj, builds, load(v)))
    return sorted(rows, key=lambda r: (r[0], r[1]))


def verify_cells(v):
    r, b = v["random"], v["blocked"]
    return [pct(r["success_rate"]), pct(r["solvable_success_rate"]), f'{b["queries"]}', pct(b["success_rate"]),
            pct(b["solvable_success_rate"]), f'{r["mean_smoothed_ratio"]:.3f}', f'{b["mean_smoothed_ratio"]:.3f}',
            f'{b["within_bound"]}/{b["solved"]}', f'{b["bolt_p50_ms"]:.2f} / {b["bolt_p95_ms"]:.1f}',
            f'{b["rrt_p50_ms"]:.2f} / {b["rrt_p95_ms"]:.1f}', pct(v["coverage"]), f'{v["components"]}']


VERIFY_HEAD = ("success (random) | of solvable | blocked pairs | success (blocked) | of solvable | "
               "smoothed/ref (random) | smoothed/ref (blocked) | within bound (blocked) | "
               "Bolt p50 / p95 ms (blocked) | RRTConnect p50 / p95 ms (blocked) | coverage | components")


def table(head, rows):
    cols = head.count("|") + 1
    out = ["| " + head + " |", "|" + "---|" * cols]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def report(d):
    parts = []
    any_rows = anytime_rows(d)
    if any_rows:
        rows = []
        prev = None
        for name, t, b, v in any_rows:
            added = sum(b["outcomes"][k] for k in b["outcomes"] if k != "nothing")
            rate = ""
            if prev is not None and prev[0] == name:
                pb = prev[2]
                padded = sum(pb["outcomes"][k] for k in pb["outcomes"] if k != "nothing")
                ds = b["samples"] - pb["samples"]
                rate = f'{(added - padded) / ds:.4f}' if ds > 0 else ""
            prev = (name, t, b)
            rows.append([name, f"{t} min", b["status"], f'{b["vertices"]:,}', f'{b["edges"]:,}', f'{b["samples"]:,}',
                         rate] + verify_cells(v))
        parts.append("#### Anytime curve (tools/anytime.sh), Bolt\n\n" + table(
            "job | build time | status | vertices | edges | samples | additions per sample since the last stop | "
            + VERIFY_HEAD, rows))
        # Projection to termination: additions per sample p falls with the samples drawn n; fit
        # p = a n^-b through the last two stops' rates and find n where p = 1 / M (a run of M
        # failures then has probability (1 - 1/M)^M ~ 1/e per attempt: termination is near).
        proj = []
        for name in sorted({r[0] for r in any_rows}):
            rs = [r for r in any_rows if r[0] == name]
            tiles = os.path.join(d, "anytime", f"{name}-tiles.build.json")
            if os.path.exists(tiles):  # the tile phase's stop (0 samples drawn) opens the first interval
                rs = [(name, 0, load(tiles), None)] + rs
            pts = []
            for (_, _, pb, _), (_, t, b, _) in zip(rs, rs[1:]):
                adds = lambda x: sum(x["outcomes"][k] for k in x["outcomes"] if k != "nothing")
                ds = b["samples"] - pb["samples"]
                if ds > 0 and adds(b) > adds(pb):
                    pts.append(((b["samples"] + pb["samples"]) / 2, (adds(b) - adds(pb)) / ds, t))
            if len(pts) >= 2:
                import math
                (n1, p1, _), (n2, p2, t2) = pts[-2], pts[-1]
                bexp = -math.log(p2 / p1) / math.log(n2 / n1) if p2 < p1 else 0.0
                m = 15000
                last = rs[-1][2]
                rate = (last["samples"] - rs[-2][2]["samples"]) / max(1e-9, (rs[-1][1] - rs[-2][1]) * 60)
                if bexp > 0:
                    n_end = n2 * (p2 * m) ** (1 / bexp)
                    hours = (n_end - last["samples"]) / rate / 3600
                    proj.append(f"- {name}: additions per sample {p1:.4g} at {n1:,.0f} samples, {p2:.4g} at "
                                f"{n2:,.0f}: p ~ n^-{bexp:.2f}; p = 1/M = {1 / m:.2g} at about {n_end:.3g} samples, "
                                f"about {hours:.3g} more hours at the last stage's {rate:,.0f} samples/s.")
                else:
                    proj.append(f"- {name}: additions per sample did not fall between the last two stops "
                                f"({p1:.4g} -> {p2:.4g}): no projection.")
        if proj:
            parts.append("Projection to termination (M = 15000 consecutive failures), from the last two intervals:\n\n"
                         + "\n".join(proj))
        # The interface-stretch runs (NAME-istretch<S>): the interface criterion's share and the
        # query-side cost, stop by stop.
        irows = []
        for name, t, b, v in any_rows:
            m = re.search(r"-istretch([\d.]+)$", name)
            if not m:
                continue
            o = b["outcomes"]
            added = sum(o[k] for k in o if k != "nothing")
            bl = v["blocked"]
            irows.append([name, f"{b['seconds'] / 60:.1f} min", b.get("interface_stretch", m.group(1)),
                          f'{b["samples"]:,}', f'{b["samples"] / b["seconds"]:,.0f}', f'{b["vertices"]:,}',
                          f'{b["edges"]:,}', f'{o["interface_edge"]:,} ({100 * o["interface_edge"] / max(1, added):.0f} %)',
                          f'{o["interface_vertex"]:,}', f'{bl["solved"]} / {bl["queries"]}',
                          f'{bl["mean_raw_ratio"]:.3f}', f'{bl["mean_smoothed_ratio"]:.3f}',
                          f'{bl["within_bound"]}/{bl["solved"]}', f'{bl["bolt_mean_ms"]["search"]:.2f}',
                          f'{bl["bolt_mean_ms"]["simplify"]:.2f}', f'{bl["bolt_p50_ms"]:.2f}'])
        if irows:
            parts.append("#### Interface stretch (tools/anytime.sh on jobs/shared/ur5-cell.yaml and "
                         "ur5-cell-istretch1.yaml, the same binary)\n\n" + table(
                "run | build time | interface stretch | samples | samples/s | vertices | edges | "
                "interface edges added (share of additions) | interface vertices | blocked solved | "
                "raw/ref (blocked) | smoothed/ref (blocked) | within bound (blocked) | search ms (blocked, mean) | "
                "smoothing ms (blocked, mean) | Bolt p50 ms (blocked)", irows))
    sp = spars2_rows(d)
    if sp:
        rows = [[name, f'{s:.0f} s', b["status"], f'{b["vertices"]:,}', f'{b["edges"]:,}'] + verify_cells(v)
                for name, s, b, v in sp]
        parts.append("#### OMPL SPARStwo on the same job and checker (bolt spars2-ompl, one thread)\n\n" + table(
            "job | build time | status | vertices | edges | " + VERIFY_HEAD, rows))
    est = []
    for e in sorted(glob.glob(os.path.join(d, "estimate-*.json"))):
        name = os.path.basename(e)[len("estimate-"):-5]
        ej = load(e)
        tb = os.path.join(d, f"tiles-{name}.build.json")
        real = load(tb) if os.path.exists(tb) else None
        def cell(pred, actual):
            if actual is None:
                return f"{pred:.4g}"
            return f"{pred:.4g} / {actual:.4g} ({pred / actual:.2f}x)" if actual else f"{pred:.4g} / 0"
        l = real["lattice"] if real else None
        est.append([name, cell(ej["lattice_points"], l["points"] if l else None),
                    cell(ej["lattice_valid"], l["valid"] if l else None),
                    cell(ej["lattice_kept"], l["vertices"] if l else None),
                    cell(ej["tile_phase_seconds"], l["seconds"] if l else None),
                    f'{ej["delta_balls"]:.3g}', f'{ej["state_check_us"]:.1f}', f'{ej["motion_check_us"]:.1f}'])
    if est:
        parts.append("#### bolt estimate against the real tile phase (predicted / real (ratio))\n\n" + table(
            "job | lattice points | valid | kept (lattice.thin) | tile phase s | Delta balls | state check us | "
            "motion check us", est))
    sf = os.path.join(d, "stretch.json")
    if os.path.exists(sf):
        rows = []
        for r in load(sf):
            if r["kind"] == "map":
                rows.append([r["space"], r["t"], f'{r["t_value"]:.2f}', r["vertices"], r["edges"], r["status"],
                             pct(r["success"]), f'{r["raw_ratio"]:.4f}', f'{r["smoothed_ratio"]:.4f}',
                             pct(r["within_bound"]), f'{r["build_seconds"]:.1f}'])
            else:
                b = r["blocked"]
                rows.append([r["space"] + " (blocked pairs)", r["t"], f'{r["t_value"]:.2f}', r["vertices"], r["edges"],
                             r["status"], pct(b["solvable_success_rate"]) + " of solvable",
                             f'{b["mean_raw_ratio"]:.4f}', f'{b["mean_smoothed_ratio"]:.4f}',
                             f'{b["within_bound"]}/{b["solved"]}', f'{r["build_seconds"]:.1f}'])
        parts.append("#### Stretch trade-off (tools/bench_stretch.sh)\n\n" + table(
            "space | t (job) | t | vertices | edges | status | success | raw / reference | smoothed / reference | "
            "within t ref + 4 Delta | build s", rows))
    srows = []
    for f in sorted(glob.glob(os.path.join(d, "sampling-*.json"))):
        s = load(f)
        if "speedups" not in s:  # the old-binary comparison files, read below
            continue
        for sp_ in s["speedups"]:
            one = next(r for r in s["runs"] if r["sample_batch"] == sp_["sample_batch"] and r["threads"] == 1)
            two = next(r for r in s["runs"] if r["sample_batch"] == sp_["sample_batch"] and r["threads"] == 2)
            key = "sampling_seconds" if "sampling_seconds" in one else "wall_seconds"
            t1 = sp_.get("one_thread_seconds", one[key])
            t2 = sp_.get("two_threads_seconds", two[key])
            timed = ("sampling phase" if key == "sampling_seconds" else "wall") + \
                (f', fastest of {sp_["repeats"]}' if "repeats" in sp_ else ", one run")
            srows.append([os.path.basename(f)[9:-5], f'{s["start_samples"]:,}', f'{one["samples"]:,}',
                          sp_["sample_batch"], timed, f'{t1:.1f}', f'{t2:.1f}', f'{sp_["speedup"]:.2f}x',
                          "yes" if sp_["same_hash"] else "NO"])
    base_notes = []
    for f in sorted(glob.glob(os.path.join(d, "sampling-*.json"))):
        s = load(f)
        for sp_ in s.get("speedups", []):
            if "base_ratio" in sp_:
                base_notes.append(f'Row {os.path.basename(f)[9:-5]} (`BASE_BOLT={s["base_bolt"]}`): at 1 thread the '
                                  f'base binary took {sp_["base_one_thread_seconds"]:.2f} s against '
                                  f'{sp_["one_thread_seconds"]:.2f} s, {sp_["base_ratio"]:.2f}x (fastest of '
                                  f'{sp_["repeats"]} each); the same roadmap in every run: '
                                  f'{"yes" if sp_["same_hash"] else "NO"}.')
    if srows:
        parts.append("#### Sampling phase, 1 against 2 threads (tools/bench_sampling.sh)\n\n"
                     "The `prefetch-` rows are the current binary: the pre-check also makes the commit's "
                     "connectivity and interface motion checks, and the next batch is drawn while the commit runs. "
                     "The other rows are the binaries before it (timed by wall clock, one pair each).\n\n" + table(
            "run | from sample | samples | sample_batch | timed | 1 thread s | 2 threads s | speedup | same roadmap",
            srows) + ("\n\n" + "\n".join(base_notes) if base_notes else ""))
    ob, ot = (os.path.join(d, "sampling-ur5-at-30min-old-binary" + x) for x in (".build.json", ".time.json"))
    nf = os.path.join(d, "sampling-ur5-at-30min.json")
    if os.path.exists(ob) and os.path.exists(ot) and os.path.exists(nf):
        new = next(r for r in load(nf)["runs"] if r["threads"] == 2 and r["sample_batch"] == 64)
        old_s = load(ot)["wall_seconds"]
        same = load(ob)["content_hash"] == new["content_hash"]
        parts.append("The same 150,000 samples from the 30-minute checkpoint at 2 threads (sample_batch 64) with the "
                     f"binary from before edge clearing stopped dirtying the union-find: {old_s:.1f} s, against "
                     f"{new['wall_seconds']:.1f} s after it (row ur5-at-30min, batch 64; {old_s / new['wall_seconds']:.2f}x); "
                     "same roadmap: "
                     f"{'yes' if same else 'NO'}.")
    fi = os.path.join(d, "interface-arm6-small.json")
    if os.path.exists(fi):
        x = load(fi)
        rows = [[leg, x[leg]["samples"], x[leg]["vertices"], x[leg]["edges"], f'{x[leg]["sampling_seconds"]:.2f}',
                 f'{x[leg]["peak_rss_kb"] / 1024:.1f}', x[leg]["interface_records"],
                 f'{x[leg]["records_per_vertex"]:.2f}', x[leg]["max_records_per_vertex"],
                 x[leg]["quality_edges"] + x[leg]["quality_paths"]] for leg in ("delayed", "from_start")]
        parts.append("#### The quality criterion's interface data at 6 joints (tools/bench_interface.sh, arm6-small, "
                     "one thread)\n\n" + table(
                         "quality criterion | samples | vertices | edges | sampling s | peak RSS MiB | interface records | "
                         "per vertex | most on one vertex | quality edges + paths", rows)
                     + f"\n\nSampling {x['sampling_time_ratio']:.1f}x slower per sample with quality on; "
                       f"{x['rss_bytes_per_record']:.0f} bytes of peak RSS per interface record.")
    db, dv = (os.path.join(d, "dual_ur5-30min" + x) for x in (".build.json", ".verify.json"))
    if os.path.exists(db) and os.path.exists(dv):
        b, v = load(db), load(dv)
        parts.append("#### Dual UR5 (12 joints), jobs/shared/dual_ur5.yaml, a 30-minute build (nice 10, shared machine)\n\n"
                     + table("status | samples | vertices | edges | " + VERIFY_HEAD,
                             [[b["status"], f'{b["samples"]:,}', f'{b["vertices"]:,}', f'{b["edges"]:,}'] + verify_cells(v)]))
    comp = composite_rows(d)
    if comp:
        rows = []
        for name, t, cj, builds, v in comp:
            secs = sum(b["seconds"] for _, b in builds if b)
            rows.append([name, f"{t} min x {len(builds)}", f"{secs / 60:.1f} min",
                         " / ".join(b["status"] if b else "?" for _, b in builds),
                         " / ".join(f'{p["vertices"]:,}' for p in cj["parts"]),
                         " / ".join(f'{p["edges"]:,}' for p in cj["parts"]),
                         " / ".join(f'{b["samples"]:,}' if b else "?" for _, b in builds)] + verify_cells(v))
        parts.append("#### Dual UR5 as a composite of two 6-joint roadmaps (tools/anytime_composite.sh, 2 threads, "
                     "jobs/shared/dual_ur5-left.yaml and -right.yaml, verified with jobs/shared/dual_ur5.yaml)\n\n"
                     + table("robot | build time per part | build time in all | status (parts) | vertices (parts) | "
                             "edges (parts) | samples (parts) | " + VERIFY_HEAD.replace("| components", "| product components"),
                             rows))
    ab = named_results(d, "query-ab-")
    if ab:
        rows = []
        for name, x in ab:
            mb, mn, r = x["median"]["base"], x["median"]["new"], x["base_over_new"]
            for key, label in (("blocked_p50_ms", "Bolt p50 ms (blocked)"), ("blocked_p95_ms", "Bolt p95 ms (blocked)"),
                               ("blocked_search_mean_ms", "search mean ms (blocked)"),
                               ("blocked_simplify_mean_ms", "smoothing mean ms (blocked)"),
                               ("random_p50_ms", "Bolt p50 ms (random)"),
                               ("rrt_blocked_p50_ms", "RRTConnect p50 ms (blocked; same code: the control)")):
                rows.append([name, label, f"{mb[key]:.3f}", f"{mn[key]:.3f}", f"{r[key]:.2f}x"])
            rows.append([name, "blocked solved (of pairs)", f'{mb["blocked_solved"]:.0f} / {mb["blocked_queries"]:.0f}',
                         f'{mn["blocked_solved"]:.0f} / {mn["blocked_queries"]:.0f}', ""])
            rows.append([name, "smoothed / reference (blocked)", f'{mb["blocked_mean_smoothed_ratio"]:.4f}',
                         f'{mn["blocked_mean_smoothed_ratio"]:.4f}', ""])
        parts.append("#### Query time, two binaries on one roadmap (tools/bench_verify_ab.sh; medians over the runs "
                     "of each binary, alternating)\n\n"
                     + table("run | figure | base | new | base / new", rows))
    sw = named_results(d, "search-weight-")
    if sw:
        rows = []
        for name, x in sw:
            for w, m in sorted(x["median"].items(), key=lambda kv: float(kv[0])):
                rows.append([name, f"{float(w):g}", f'{m["blocked_p50_ms"]:.3f}', f'{m["blocked_p95_ms"]:.3f}',
                             f'{m["blocked_search_mean_ms"]:.3f}', f'{m["blocked_simplify_mean_ms"]:.3f}',
                             f'{m["rrt_blocked_p50_ms"]:.3f}', f'{m["random_p50_ms"]:.3f}',
                             f'{m["random_solved"]:.0f} / {m["random_queries"]:.0f}',
                             f'{m["blocked_solved"]:.0f} / {m["blocked_queries"]:.0f}',
                             f'{m["blocked_mean_raw_ratio"]:.3f} / {m["blocked_worst_raw_ratio"]:.3f}',
                             f'{m["blocked_mean_smoothed_ratio"]:.4f}', f'{m["random_mean_smoothed_ratio"]:.4f}',
                             f'{m["blocked_within_bound"]:.0f}/{m["blocked_solved_with_reference"]:.0f}',
                             f'{m["recheck_failed"]:.0f}'])
        parts.append("#### Search weight (tools/bench_search_weight.sh; medians over the runs of each weight)\n\n"
                     + table("roadmap | weight | Bolt p50 ms (blocked) | p95 ms | search mean ms | smoothing mean ms | "
                             "RRTConnect p50 ms (blocked) | Bolt p50 ms (random) | solved (random) | solved (blocked) | "
                             "raw / ref mean / worst (blocked) | smoothed / ref (blocked) | smoothed / ref (random) | "
                             "within w x bound (blocked) | re-check failures", rows))
    im = named_results(d, "interface-memory-")
    if im:
        rows = []
        for name, x in im:
            for r in x["runs"]:
                gib = lambda b: f"{b / 2**30:.2f}" if b is not None else "?"
                rows.append([name, r["binary"], f'{x["samples"]:,}', str(r["exit"]) + (" (killed)" if r["exit"] == 137 else ""),
                             gib(r["peak_rss_bytes"]), gib(r["peak_machine_bytes_above_start"]),
                             f'{r["wall_seconds"]:.0f}', gib(r["file_bytes"]), gib(r["log_bytes"]),
                             f'{r["vertices"]:,}' if r.get("vertices") else "-", r.get("content_hash") or "-"])
            rows.append([name, "base / new", "", "", f'{x.get("peak_rss_ratio_base_over_new", float("nan")):.2f}x',
                         f'{x.get("peak_machine_above_start_ratio_base_over_new", float("nan")):.2f}x', "", "", "", "",
                         "same" if x["same_roadmap"] else "differ (or base killed)"])
        parts.append("#### The quality phase's memory, two binaries from one checkpoint (tools/bench_interface_memory.sh)\n\n"
                     + table("checkpoint | binary | samples | exit | peak RSS GiB | peak machine GiB (above start) | "
                             "wall s | file GiB | log GiB | vertices | content hash", rows))
    qp = os.path.join(d, "interface-records-ur5-cell.json")
    if os.path.exists(qp):
        q = load(qp)
        rows = []
        prev = None
        adds = lambda o: sum(o[k] for k in o if k != "nothing")
        for st in q["stops"]:
            o = st["outcomes"]
            per, qual, rate, recs = "", "", "", ""
            if prev is not None:
                ds = st["samples"] - prev["samples"]
                po = prev["outcomes"]
                per = f'{(adds(o) - adds(po)) / ds:.4f}'
                qual = f'{(o["quality_edge"] + o["quality_path"] - po["quality_edge"] - po["quality_path"]) / ds:.4f}'
                rate = f'{ds / (st["build_seconds"] - prev["build_seconds"]):,.0f}'
                recs = f'{(st["records"] - prev["records"]) / ds:.2f}'
            mem = os.path.join(d, "anytime", f'{q["run"]}-{st["minutes"]}min.memory.json')
            peak = ""
            if os.path.exists(mem):
                m = load(mem)
                peak = f'{m["peak_rss_gib"]:.2f}' + (f' / {m["peak_rss_gib_from_120s"]:.2f}' if "peak_rss_gib_from_120s" in m else "")
            rows.append([f'{st["minutes"]} min', f'{st["samples"]:,}', f'{st["vertices"]:,}', f'{st["edges"]:,}', per, qual,
                         rate, f'{st["records"]:,}', f'{st["records_both_sides"]:,}', recs,
                         f'{st["named_per_vertex_mean"]:.1f} / {st["named_per_vertex_max"]}',
                         f'{st["records_over_pairs_of_named"]:.2f}', f'{st["file_bytes"] / 1e9:.2f}', peak])
            prev = st
        parts.append(f"#### The quality phase, stop by stop ({q['run']}; tools/interface_records.py on each stop's checkpoint)\n\n"
                     + table("stop | samples | vertices | edges | additions per sample since the stop before | "
                             "quality edges and paths per sample | samples/s | interface records | with both sides | "
                             "records per sample | representatives named per vertex (mean / max) | "
                             "records / pairs of the named | checkpoint GB | peak RSS GiB (stage / after its first 2 min)", rows))
    # Two binaries continuing one checkpoint (tools/bench_quality_stretch.sh): the quality stretch,
    # then bare interface sides.
    kinds = [("quality-stretch-", "The quality stretch"), ("bare-sides-", "Bare interface sides")]
    for prefix, title in kinds:
        for f in sorted(glob.glob(os.path.join(d, prefix + "*.json"))):
            q = load(f)
            name = os.path.basename(f)[len(prefix):-5]
            rows, vrows = [], []
            for label, run in q["runs"].items():
                before = q.get("start_sampling_seconds")
                qs = run["stages"][0].get("quality_stretch")
                who = f"{label} (q = {qs:g})" if qs is not None else label
                for st in run["stages"]:
                    o = st["outcomes_since_previous"]
                    rows.append([who, f'+{st["samples"] - q["start_samples"]:,}', f'{st["vertices"]:,}', f'{st["edges"]:,}',
                                 f'{st["additions_per_sample"]:.4f}', f'{st["quality_additions_per_sample"]:.4f}',
                                 f'{o.get("quality_edge", 0):,} / {o.get("quality_path", 0):,}',
                                 f'{o.get("interface_edge", 0) + o.get("interface_vertex", 0):,}',
                                 f'{o.get("coverage_vertex", 0) + o.get("representative_coverage", 0):,}',
                                 f'{st["records"] / 1e6:.1f} M', f'{st["peak_rss_bytes"] / 2**30:.2f}',
                                 f'{st["file_bytes"] / 2**30:.2f}',
                                 f'{st["sampling_seconds"] - before:.0f}' if before is not None else "", st["content_hash"]])
                    before = st["sampling_seconds"]
                v = run["verify"]
                bl = v["blocked"]
                vrows.append([who] + verify_cells(v)[:8] + [f'{bl["mean_raw_ratio"]:.3f}', f'{bl["bolt_p50_ms"]:.2f}'])
            parts.append(f"#### {title}, two binaries from one checkpoint ({name}; tools/bench_quality_stretch.sh, "
                         f"one thread each, at once; start: {q['start_samples']:,} samples, {q['start_vertices']:,} vertices, "
                         f"{q['start_edges']:,} edges, {q['start_records'] / 1e6:.1f} M interface records)\n\n"
                         + table("binary | samples since the start | vertices | edges | additions per sample since the stage before | "
                                 "quality edges and paths per sample | quality edges / paths | interface edges and vertices | "
                                 "coverage vertices | interface records | peak RSS GiB | checkpoint GiB | "
                                 "sampling s of the stage (shared machine) | content hash", rows)
                         + "\n\n" + table("binary | success (random) | of solvable | blocked pairs | success (blocked) | of solvable | "
                                           "smoothed/ref (random) | smoothed/ref (blocked) | within bound (blocked) | "
                                           "raw/ref (blocked) | Bolt p50 ms (blocked; both verifications at once)", vrows))
    # One checkpoint continued through sample stages (tools/anytime_continue.sh).
    for f in sorted(glob.glob(os.path.join(d, "continue-*.json"))):
        q = load(f)
        name = os.path.basename(f)[len("continue-"):-5]
        rows = []
        before = q.get("start_sampling_seconds")
        per = lambda o, ds, *ks: f'{sum(o.get(k, 0) for k in ks) / ds:.5f}'
        for st in q["stages"]:
            o, ds = st["outcomes_since_previous"], st["added_samples"]
            secs = st["sampling_seconds"] - before if before is not None else None
            rows.append([f'{st["samples"]:,}', f'{st["vertices"]:,}', f'{st["edges"]:,}', f'{st["additions_per_sample"]:.5f}',
                         per(o, ds, "interface_edge"), per(o, ds, "interface_vertex"),
                         per(o, ds, "connectivity_direct_edge", "connectivity_vertex"),
                         per(o, ds, "coverage_vertex"), per(o, ds, "representative_coverage"),
                         per(o, ds, "quality_edge", "quality_path"), f'{st["records"] / 1e6:.1f} M',
                         f'{st["peak_rss_bytes"] / 2**30:.2f}', f'{st["file_bytes"] / 2**30:.2f}',
                         f'{ds / secs:,.0f}' if secs else "", st["content_hash"]])
            before = st["sampling_seconds"]
        fit = q.get("fit") or {}
        n_m = fit.get("samples_at_rate_one_over_m")
        fit_text = (f"Fit over the stages' midpoints: additions per sample ~ n^-{fit['alpha']:.2f}; "
                    + (f"1/M (M = {fit['max_failures']:,}) at about {n_m:.2g} samples." if n_m else
                       "the rate does not fall: no projection to 1/M.")) if fit else ""
        vrow = [f'{q["stages"][-1]["samples"]:,}'] + verify_cells(q["verify"])
        parts.append(f"#### One checkpoint continued ({name}; tools/anytime_continue.sh, {q['threads']} threads; start: "
                     f"{q['start_samples']:,} samples, {q['start_vertices']:,} vertices, {q['start_edges']:,} edges, "
                     f"{q['start_records'] / 1e6:.1f} M interface records)\n\n"
                     + table("samples | vertices | edges | additions per sample since the stage before | interface edges | "
                             "interface vertices | connectivity (direct edges and vertices) | coverage vertices | "
                             "representative coverage | quality edges and paths | interface records | peak RSS GiB | "
                             "checkpoint GiB | samples/s (shared machine) | content hash", rows)
                     + "\n\n" + fit_text + "\n\n"
                     + table("samples | " + VERIFY_HEAD, [vrow]))
    # Planner settings against each other on one roadmap (tools/bench_planner_settings.sh).
    for name, x in named_results(d, "quick-search-"):
        rows = []
        for st in x["settings"]:
            m = st["median"]
            rows.append([st["label"], f'`{st["flags"]}`' if st["flags"] else "(none)", f'{m["blocked_p50_ms"]:.3f}',
                         f'{m["blocked_p95_ms"]:.3f}', f'{m["blocked_search_mean_ms"]:.3f}',
                         f'{m["blocked_simplify_mean_ms"]:.3f}', f'{m["rrt_blocked_p50_ms"]:.3f}',
                         f'{m["random_p50_ms"]:.3f}', f'{m["random_solved"]:.0f} / {m["random_queries"]:.0f}',
                         f'{m["blocked_solved"]:.0f} / {m["blocked_queries"]:.0f}',
                         f'{m["blocked_mean_raw_ratio"]:.3f} / {m["blocked_worst_raw_ratio"]:.3f}',
                         f'{m["blocked_mean_smoothed_ratio"]:.4f}', f'{m["random_mean_smoothed_ratio"]:.4f}',
                         f'{m["blocked_within_bound"]:.0f}/{m["blocked_solved_with_reference"]:.0f}',
                         f'{m["random_within_bound"]:.0f}/{m["random_solved_with_reference"]:.0f}',
                         f'{m["quick_rejected"]:.0f}', f'{m["recheck_failed"]:.0f}'])
        parts.append(f"#### The quick search and the smoothing ({name}; tools/bench_planner_settings.sh, medians over "
                     f"{x['repeats']} runs of each setting, alternating)\n\n"
                     + table("setting | flags | Bolt p50 ms (blocked) | p95 ms | search mean ms | smoothing mean ms | "
                             "RRTConnect p50 ms (blocked) | Bolt p50 ms (random) | solved (random) | solved (blocked) | "
                             "raw / ref mean / worst (blocked) | smoothed / ref (blocked) | smoothed / ref (random) | "
                             "within t ref + 4 Delta (blocked) | (random) | searched again | re-check failures", rows))
    # Where the vertices come from: lattice variants to one sample count (tools/bench_lattice_variants.sh).
    for name, x in named_results(d, "lattice-variants-"):
        rows = []
        for r in x["variants"]:
            b, v = r["build"], r["verify"]
            t = b["vertex_types"]
            rows.append([r["variant"], f'{b["samples"]:,}', f'{b["lattice"]["vertices"]:,}', f'{t["coverage"]:,}',
                         f'{t["lattice"] + t["coverage"]:,}', f'{t["interface"]:,}', f'{t["connectivity"]:,}',
                         f'{b["vertices"]:,}', f'{b["edges"]:,}', f'{b["lattice"]["seconds"]:.1f}',
                         f'{b["sampling_seconds"]:.0f}', pct(v["coverage"]), str(v["components"]),
                         f'{v["random"]["solved"]} / {v["random"]["queries"]}',
                         f'{v["blocked"]["solved"]} / {v["blocked"]["queries"]}', b["content_hash"]])
        parts.append(f"#### Where the vertices come from ({name}; tools/bench_lattice_variants.sh, {x['samples']:,} "
                     f"samples each, one thread)\n\n"
                     + table("variant | samples | lattice vertices | coverage vertices | both (guards) | interface "
                             "vertices | connectivity vertices | vertices | edges | tile phase s | sampling s | "
                             "coverage | components | solved (random) | solved (blocked) | content hash", rows))
    # The coverage-spread experiment: guards moved away from their sample (not kept).
    for name, x in named_results(d, "spread-guards-"):
        rows = []
        for r in x["runs"]:
            b = r["build"]
            t = b["vertex_types"]
            rows.append([r["run"], r["lattice"], f'{r["coverage_spread"]:g}', r["rule"], f'{b["samples"]:,}',
                         f'{t["lattice"]:,}', f'{t["coverage"]:,}', f'{b.get("spread_guards", 0):,}',
                         f'{t["lattice"] + t["coverage"]:,}', f'{b["vertices"]:,}', f'{b["edges"]:,}', b["content_hash"]])
        parts.append(f"#### Spread guards, an experiment not kept ({name}; {x['job']}, one thread each, two at once)\n\n"
                     + table("run | lattice | coverage spread (x Delta) | where the guard goes | samples | lattice "
                             "vertices | coverage vertices | of them moved | guards | vertices | edges | content hash", rows))
    # The checkpoint log of two binaries continuing one checkpoint (tools/bench_checkpoint_log.sh).
    for name, x in named_results(d, "checkpoint-log-"):
        rows = []
        for label in ("base", "new"):
            r = x["runs"][label]
            recs = [e["bytes"] for e in r["events"] if e["incremental"]]
            last = r["polled"][-1] if r["polled"] else {"out_bytes": 0, "log_bytes": 0}
            # the largest log after the first fold (OUT in the current format), against OUT then
            after = [p for p in r["polled"] if p["out_bytes"] < r["polled"][1]["out_bytes"]] if len(r["polled"]) > 1 else []
            peak = max(after, key=lambda p: p["log_bytes"]) if after else None
            rows.append([label, x[label], f'{r["samples"]:,}', str(r["full_writes"]), str(r["records"]),
                         f'{sum(recs) / len(recs) / 2**20:.0f}' if recs else "-",
                         f'{r["max_log_bytes"] / 2**20:.0f} / {r["out_bytes_then"] / 2**20:.0f}',
                         f'{peak["log_bytes"] / 2**20:.0f} / {peak["out_bytes"] / 2**20:.0f}' if peak else "-",
                         f'{peak["log_bytes"] / peak["out_bytes"]:.2f}' if peak and peak["out_bytes"] else "-",
                         r["content_hash"]])
        parts.append(f"#### The checkpoint log, two binaries from one checkpoint ({name}; tools/bench_checkpoint_log.sh, "
                     f"+{x['samples']:,} samples each, one thread each, at once, --checkpoint-interval {x['interval']:g})\n\n"
                     + table("run | binary | samples | full writes | log records | MiB per record | largest log / "
                             "checkpoint MiB (all) | after the first fold | log / checkpoint after it | content hash", rows))
    # Separated pairs: the query pairs no planner can solve (bolt verify's separation estimate).
    rows = []
    for name, v in named_results(d, "separation-"):
        sep = v["separation"]
        bands = ", ".join(f'{b["joint"]} [{b["lo"]:.3f}, {b["hi"]:.3f}]' for b in sep["bands"]) or "none"
        split = ", ".join(" x ".join(p["joints"]) for p in sep["split_projections"]) or "none"
        grids = f'{sep["bins"]} x {sep["samples_per_bin"]}; {sep["pair_bins"]}^2 x {sep["pair_samples"]}'
        if sep.get("triple_bins"):
            grids += f'; {sep["triple_bins"]}^3 x {sep["triple_samples"]}'
        for js in sep.get("sets", []):
            grids += f'; {" x ".join(js)} {sep["set_bins"]}^{len(js)} x {sep["set_samples"]}'
        cells = [name, f'{v["vertices"]:,}', grids]
        for g in (v["random"], v["blocked"]):
            unsolved = g["queries"] - g["solved"]
            cells += [f'{g["solved"]} / {g["queries"]}', str(g["with_reference"]), str(g["separated"]),
                      str(g["separated_solved"]), str(unsolved - g["separated"]),
                      pct(g["unseparated_success_rate"]), pct(1 - g["separated"] / g["queries"])]
        cells += [bands, split, f'{sep["checks"]:,}', f'{sep["seconds"]:.1f}']
        rows.append(cells)
    if rows:
        parts.append("#### Separated pairs: the query pairs no planner can solve (bolt verify; grids: one joint's bins x "
                     "draws per bin; pairs of joints, cells x draws per cell; triples)\n\n"
                     + table("roadmap | vertices | grids | solved (random) | reference solved | separated | of them solved by a "
                             "planner | unsolved, not separated | success among the unseparated | at most any planner "
                             "(random) | solved (blocked) | reference solved | separated | of them solved by a planner | "
                             "unsolved, not separated | success among the unseparated | at most any planner (blocked) | "
                             "bands of one joint with no valid state | projections split | checks | seconds", rows))
    # Where the unsolved pairs are (tools/verify_unsolved.py on bolt verify --records).
    for name, u in named_results(d, "unsolved-"):
        rows2 = []
        for set_name, x in u["sets"].items():
            for g in x["groups"]:
                ranges = "; ".join(f'{j} [{lo:.2f}, {hi:.2f}]' for j, (lo, hi) in g.get("end_ranges", {}).items())
                rows2.append([set_name, f'{x["unsolved"]} / {x["queries"]}', g["why"], g["separated_by"] or "-",
                              g["other_component"] or "-", str(g["pairs"]), str(g["reference_solved"]), ranges or "-"])
        parts.append(f"#### Where the unsolved pairs are ({name}; tools/verify_unsolved.py on bolt verify --records; "
                     f"the roadmap: {u['vertices']:,} vertices, {u['components']} components, the largest "
                     f"{u['largest_component']:,})\n\n"
                     + table("set | unsolved | why | separated by | the smaller component an end sees (vertices) | pairs | "
                             "solved by the reference | joint ranges of the ends off the largest component", rows2))
    return "\n\n".join(parts)


def plots(d):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("report_issue13: matplotlib missing (apt-get install python3-matplotlib): no plots")
        return
    rows = anytime_rows(d)
    sp = spars2_rows(d)
    names = sorted({r[0] for r in rows})
    for name in names:
        rs = [r for r in rows if r[0] == name]
        ss = [r for r in sp if r[0] == name]
        fig, ax = plt.subplots(1, 3, figsize=(15, 4.2))
        t = [r[1] for r in rs]
        ax[0].plot(t, [r[2]["vertices"] for r in rs], "o-", label="Bolt vertices")
        ax[0].plot(t, [r[2]["edges"] for r in rs], "s-", label="Bolt edges")
        if ss:
            ax[0].plot([s[1] / 60 for s in ss], [s[2]["vertices"] for s in ss], "o--", label="SPARStwo vertices")
            ax[0].plot([s[1] / 60 for s in ss], [s[2]["edges"] for s in ss], "s--", label="SPARStwo edges")
        ax[0].set_xlabel("build time (min)")
        ax[0].set_yscale("log")
        ax[0].legend()
        ax[0].set_title(f"{name}: size")
        for key, style, lab in (("random", "o-", "random"), ("blocked", "s-", "blocked")):
            ax[1].plot(t, [100 * r[3][key]["success_rate"] for r in rs], style, label=f"Bolt, {lab}")
            ax[1].plot(t, [100 * r[3][key]["solvable_success_rate"] for r in rs], style.replace("-", ":"),
                       label=f"Bolt, {lab}, of solvable")
            if ss:
                ax[1].plot([s[1] / 60 for s in ss], [100 * s[3][key]["success_rate"] for s in ss],
                           style.replace("-", "--"), label=f"SPARStwo, {lab}")
        ax[1].set_xlabel("build time (min)")
        ax[1].set_ylabel("% solved")
        ax[1].legend(fontsize=7)
        ax[1].set_title("success")
        ax[2].plot(t, [r[3]["blocked"]["bolt_p50_ms"] for r in rs], "o-", label="Bolt p50 (blocked)")
        ax[2].plot(t, [r[3]["blocked"]["rrt_p50_ms"] for r in rs], "s-", label="RRTConnect p50 (blocked)")
        ax[2].set_ylabel("ms")
        ax[2].set_ylim(bottom=0)
        cov = ax[2].twinx()
        cov.plot(t, [100 * r[3]["coverage"] for r in rs], "^-", color="green", label="coverage estimate (%)")
        cov.set_ylabel("coverage estimate (%)")
        cov.set_ylim(0, 100)
        ax[2].set_xlabel("build time (min)")
        ax[2].legend(fontsize=8, loc="center left")
        cov.legend(fontsize=8, loc="lower right")
        ax[2].set_title("query time (blocked pairs) and coverage")
        fig.tight_layout()
        out = os.path.join(d, f"anytime-{name}.png")
        fig.savefig(out, dpi=90)
        print("report_issue13: wrote", out)
    comp = composite_rows(d)
    direct = [os.path.join(d, "dual_ur5-30min" + x) for x in (".build.json", ".verify.json")]
    if comp:
        fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
        series = {}
        for r in comp:
            series.setdefault(r[0], []).append(r)
        for name, rs in sorted(series.items()):
            t = [sum(b["seconds"] for _, b in r[3] if b) / 60 for r in rs]
            for key, style in (("random", "o-"), ("blocked", "s-")):
                ax[0].plot(t, [100 * r[4][key]["success_rate"] for r in rs], style, label=f"{name} composite, {key}")
            ax[1].plot(t, [r[4]["blocked"]["bolt_p50_ms"] for r in rs], "o-", label=f"{name} composite p50 (blocked)")
            ax[1].plot(t, [r[4]["blocked"]["rrt_p50_ms"] for r in rs], "s--", label=f"RRTConnect p50 ({name} checker)")
        if all(os.path.exists(f) for f in direct):
            db, dv = load(direct[0]), load(direct[1])
            for key, mk in (("random", "o"), ("blocked", "s")):
                ax[0].plot([db["seconds"] / 60], [100 * dv[key]["success_rate"]], mk, color="black",
                           label=f"direct 12-D, {key}")
        ax[0].set_xlabel("build time in all (min)")
        ax[0].set_ylabel("% solved")
        ax[0].set_ylim(0, 100)
        ax[0].legend(fontsize=8)
        ax[0].set_title("dual UR5: success")
        ax[1].set_xlabel("build time in all (min)")
        ax[1].set_ylabel("ms")
        ax[1].set_ylim(bottom=0)
        ax[1].legend(fontsize=8)
        ax[1].set_title("query time")
        fig.tight_layout()
        out = os.path.join(d, "anytime-dual_ur5-composite.png")
        fig.savefig(out, dpi=90)
        print("report_issue13: wrote", out)
    sf = os.path.join(d, "stretch.json")
    if os.path.exists(sf):
        data = load(sf)
        spaces = sorted({r["space"] for r in data})
        fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
        for s in spaces:
            rs = [r for r in data if r["space"] == s]
            ts = [r["t_value"] for r in rs]
            ax[0].plot(ts, [r["edges"] for r in rs], "o-", label=s)
            q = [r["smoothed_ratio"] if r["kind"] == "map" else r["blocked"]["mean_smoothed_ratio"] for r in rs]
            ax[1].plot(ts, q, "o-", label=s)
        ax[0].set_xscale("log")
        ax[0].set_yscale("log")
        ax[0].set_xlabel("t")
        ax[0].set_ylabel("edges")
        ax[0].legend(fontsize=8)
        ax[1].set_xscale("log")
        ax[1].set_xlabel("t")
        ax[1].set_ylabel("smoothed length / reference")
        ax[1].legend(fontsize=8)
        fig.tight_layout()
        out = os.path.join(d, "stretch.png")
        fig.savefig(out, dpi=90)
        print("report_issue13: wrote", out)


def main():
    d, md = sys.argv[1], sys.argv[2]
    text = open(md).read()
    block = "<!-- issue13:begin (tools/report_issue13.py writes this block) -->\n" + report(d) + "\n<!-- issue13:end -->"
    if "<!-- issue13:begin" in text:
        text = re.sub(r"<!-- issue13:begin.*?<!-- issue13:end -->", lambda m: block, text, flags=re.S)
    else:
        text += "\n" + block + "\n"
    open(md, "w").write(text)
    print("report_issue13: wrote the tables into", md)
    plots(d)


if __name__ == "__main__":
    main()
