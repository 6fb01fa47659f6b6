#!/usr/bin/env python3
"""Writes issue 15's block of docs/BENCHMARKS.md (between the issue15 markers) from
docs/bench/issue15/*.json (tools/bench_cluster.sh): the 1 against 2 rank throughput of both
phases, what one tile and one sample batch cost on rank 0 and on a worker, and the scaling model
for 8, 32 and 128 ranks derived from those measurements.
    tools/report_issue15.py docs/bench/issue15 docs/BENCHMARKS.md
"""
import glob
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from doc_block import write_block  # noqa: E402

LINK = 1.25e9  # bytes/s into rank 0: one 10 Gb/s link (an assumption of the model, not measured)


def fmt(x, digits=2):
    return f"{x:,.{digits}f}"


def model(res):
    """Per-unit costs (seconds, bytes) and predicted throughput for R ranks of one thread."""
    t, s = res["phases"]["tiles"], res["phases"]["sampling"]
    tc, sc = t["cluster"], s["cluster"]
    tiles = tc["tiles_local"] + tc["tiles_remote"]
    check = tc["remote_tile_seconds"] / tc["tiles_remote"]                 # a worker's check, per tile
    merge = tc["merge_seconds"] / tiles                                     # rank 0's merge, per tile
    recv = tc["tile_receive_seconds"] / max(1, tc["tiles_remote"])          # rank 0 decoding one
    tile_bytes = tc["tile_bytes"] / tc["tiles_remote"]
    batches = sc["batches"]
    commit = sc["commit_seconds"] / batches                                 # rank 0, per batch
    prefetch = (sc["local_chunk_seconds"] + sc["remote_chunk_seconds"]) / batches  # thread-seconds
    chunk_recv = sc["chunk_receive_seconds"] / batches                      # rank 0 decoding a batch's results
    delta_bytes = (sc["sample_bytes_out"] - sc["replica_bytes"]) / batches  # to the one worker
    delta_secs = sc["delta_seconds"] / batches
    bytes_in = sc["sample_bytes_in"] / batches                              # the remote half of a batch
    batch = s["units"] / batches
    out = {"check": check, "merge": merge, "recv": recv, "tile_bytes": tile_bytes, "commit": commit,
           "prefetch": prefetch, "chunk_recv": chunk_recv, "delta_bytes": delta_bytes, "delta_secs": delta_secs,
           "bytes_in": bytes_in, "batch": batch, "replica_bytes": sc["replica_bytes"],
           "vertices": s["cluster"] and res["runs"][-1]["vertices"], "rows": []}
    one_tile = check + merge                   # one process, per tile
    one_batch = s["seconds_1x1"] / batches     # one process (no pre-check, no memo), per batch
    for r in (1, 2, 8, 32, 128):
        # Tiles: every rank checks; rank 0 also merges and decodes each tile, so it is the bound once
        # it spends all its time on that: tiles/s = min(R / check-ish, 1 / (merge + recv)).
        serial = merge + recv
        tiles_s = min(r / (check + serial / r) if r > 1 else 1 / one_tile, 1 / serial, LINK / tile_bytes)
        # Sampling, pipelined as built: rank 0's serial part per batch (commit, decoding the results,
        # sending R - 1 deltas) overlaps the pre-checks of the next batch, which all ranks share
        # (rank 0 in its spare time). A batch takes the larger of the serial part and the whole
        # batch's work spread over R ranks.
        frac_remote = (r - 1) / r
        serial_batch = commit + chunk_recv * 2 * frac_remote + delta_secs + (r - 1) * delta_bytes / LINK
        t_batch = max(serial_batch, (prefetch + serial_batch) / r) if r > 1 else one_batch
        samples_s = batch / t_batch
        out["rows"].append({"ranks": r, "tiles_per_s": tiles_s, "tile_speedup": tiles_s * one_tile,
                            "samples_per_s": samples_s, "sample_speedup": samples_s * one_batch / batch,
                            "batch_seconds": t_batch})
    # The work of a batch in the ranked build against the one-process build of the same samples:
    # the pre-check (memo keys and answers, neighbour lists kept) plus the commit with its misses.
    out["work_ratio"] = (prefetch + commit) / one_batch
    out["two_rank_bound"] = 2 / out["work_ratio"]
    chunk = s["units"] / (sc["chunks_local"] + sc["chunks_remote"] - sc["chunks_duplicated"])
    out["alone_us"] = s["seconds_1x1"] / s["units"] * 1e6
    out["rank0_us"] = sc["local_chunk_seconds"] / sc["chunks_local"] / chunk * 1e6
    out["worker_us"] = sc["remote_chunk_seconds"] / sc["chunks_remote"] / chunk * 1e6
    out["wait_batch"] = sc["wait_seconds"] / batches
    out["tile_bound_ranks"] = check / (merge + recv)
    out["sample_bound_ranks"] = prefetch / (commit + 2 * chunk_recv + delta_secs)
    return out


def block(results):
    lines = ["<!-- issue15 begin: written by tools/report_issue15.py from docs/bench/issue15; do not edit -->",
             "### Builds over MPI ranks (issue 15)", ""]
    for path, res in results:
        t, s = res["phases"]["tiles"], res["phases"]["sampling"]
        m = model(res)
        # cluster-JOB-COMMIT.json: the same benchmark, another run (the build of that commit), for comparison
        parts = os.path.basename(path)[len("cluster-"):-len(".json")].split("-")
        if len(parts) > 1:
            lines += [f"The same benchmark, run with the build of commit {parts[-1]} "
                      f"(`{os.path.relpath(path)}`, {res['when']}): tile phase {fmt(t['seconds_1x1'])} s against "
                      f"{fmt(t['seconds_2x1'])} s, **{t['speedup']:.2f}x** (single pairs "
                      + ", ".join(f"{p:.2f}x" for p in t["pairs"]) + f"); sampling phase {fmt(s['seconds_1x1'])} s against "
                      f"{fmt(s['seconds_2x1'])} s, **{s['speedup']:.2f}x** (single pairs "
                      + ", ".join(f"{p:.2f}x" for p in s["pairs"]) + f"); rank 0 waited {m['wait_batch'] * 1e3:.2f} ms a batch; "
                      f"same roadmap: {'yes' if t['same_roadmap'] and s['same_roadmap'] else 'NO'}.", ""]
            continue
        lines += [f"`{res['command']}` ({res['when']}, {res['cores']} cores, fastest of {res['repeats']} alternating runs per layout; "
                  f"results file `{os.path.relpath(path)}`):", "",
                  "| phase | units | 1 rank x 1 thread s | 2 ranks x 1 thread s | speedup | single pairs | same roadmap |",
                  "|---|---|---|---|---|---|---|"]
        for name, ph, unit in (("tile phase", t, "tiles"), ("sampling phase", s, "samples")):
            pairs = ", ".join(f"{p:.2f}x" for p in ph["pairs"])
            lines.append(f"| {name} | {ph['units']:,} {unit} | {fmt(ph['seconds_1x1'])} | {fmt(ph['seconds_2x1'])} | "
                         f"**{ph['speedup']:.2f}x** | {pairs} | {'yes' if ph['same_roadmap'] else 'NO'} |")
        goal_t, goal_s = t["speedup"] >= 1.8, s["speedup"] >= 1.8
        lines += ["", f"Goal \"2 ranks of 1 thread reach at least 1.8x the throughput of 1 rank of 1 thread in both phases\": "
                  f"tile phase {t['speedup']:.2f}x ({'met' if goal_t else 'missed'}), sampling phase {s['speedup']:.2f}x "
                  f"({'met' if goal_s else 'missed'}).", "",
                  "What one unit costs (2-rank runs above; seconds are thread-seconds on this VM):", "",
                  "| quantity | value |", "|---|---|",
                  f"| a worker's check of one tile | {m['check'] * 1e3:.2f} ms |",
                  f"| rank 0's merge of one tile (into the roadmap, or the spool) | {m['merge'] * 1e3:.3f} ms |",
                  f"| rank 0 decoding one tile result | {m['recv'] * 1e3:.3f} ms |",
                  f"| bytes per tile result | {m['tile_bytes']:,.0f} |",
                  f"| samples per batch | {m['batch']:.0f} |",
                  f"| pre-check of one batch (all ranks' thread-seconds) | {m['prefetch'] * 1e3:.2f} ms |",
                  f"| rank 0's commit of one batch | {m['commit'] * 1e3:.3f} ms |",
                  f"| rank 0 decoding one batch's worker results | {m['chunk_recv'] * 1e3:.3f} ms |",
                  f"| rank 0 encoding and sending one batch's delta | {m['delta_secs'] * 1e3:.3f} ms |",
                  f"| bytes per batch: results in (the worker's half) / delta out (per worker) | {m['bytes_in']:,.0f} / {m['delta_bytes']:,.0f} |",
                  f"| replica sent to each worker when sampling starts | {m['replica_bytes'] / 1e6:.1f} MB |",
                  f"| one process, per sample (its whole sampling phase / samples; no pre-check, no memo) | {m['alone_us']:.1f} us |",
                  f"| pre-check per sample: rank 0 / the worker, in the 2-rank run | {m['rank0_us']:.1f} / {m['worker_us']:.1f} us |",
                  f"| rank 0 waiting with nothing it may take | {m['wait_batch'] * 1e3:.2f} ms per batch |", "",
                  "Scaling model (R ranks of one thread each; from the unit costs above; the network is taken as one "
                  f"10 Gb/s link into rank 0, {LINK / 1e9:.2f} GB/s, an assumption; predicted, not measured beyond 2 ranks):", "",
                  "| ranks | tiles/s | tile-phase speedup | samples/s | sampling speedup |",
                  "|---|---|---|---|---|"]
        for row in m["rows"]:
            lines.append(f"| {row['ranks']} | {row['tiles_per_s']:,.0f} | {row['tile_speedup']:.1f}x | "
                         f"{row['samples_per_s']:,.0f} | {row['sample_speedup']:.1f}x |")
        lines += ["",
                  f"- Tile phase: rank 0 merges and decodes every tile ({(m['merge'] + m['recv']) * 1e3:.3f} ms per tile) while a "
                  f"check costs {m['check'] * 1e3:.1f} ms, so the merge becomes the bound at about "
                  f"{m['tile_bound_ranks']:.0f} ranks; the network carries {m['tile_bytes']:,.0f} bytes per tile, far below the link.",
                  "- Sampling phase, pipelined: while rank 0 commits batch k, the workers pre-check batch k + 1 against a replica "
                  "one delta old, and rank 0 takes chunks of batch k + 1 while it waits for batch k's last ones (but leaves the "
                  "workers one chunk per thread of theirs). Rank 0 pre-checks its own chunks in pieces of a few samples, reading "
                  "the workers' results and handing out chunks between them, so that a worker does not wait out a whole chunk "
                  "of rank 0's for its next one. The memo is only a cache of pure answers, so a stale pre-check costs misses at the "
                  "commit, never a different roadmap (the same content hash in every run).",
                  (f"- Why 2 ranks stop short of 1.8x: " if s["speedup"] < 1.8 else f"- What 2 ranks lose against a perfect split: ") +
                  f"a batch's work in the ranked build (pre-check {m['prefetch'] * 1e3:.1f} ms + "
                  f"commit {m['commit'] * 1e3:.2f} ms) is {m['work_ratio']:.2f}x the one-process build's "
                  f"({m['alone_us'] * m['batch'] / 1e3:.1f} ms a batch, no memo), so even a perfect split over 2 ranks gives at "
                  f"most {m['two_rank_bound']:.2f}x; rank 0 also waited {m['wait_batch'] * 1e3:.2f} ms a batch (it leaves the worker "
                  f"its share" + (f", and the two cores of this VM do not run at the same speed: pre-check per sample {m['rank0_us']:.1f} us "
                  f"on rank 0 against {m['worker_us']:.1f} us on the worker" if abs(m['rank0_us'] / m['worker_us'] - 1) > 0.05 else
                  f"; pre-check per sample {m['rank0_us']:.1f} us on rank 0 against {m['worker_us']:.1f} us on the worker") +
                  "). The model's 2-rank row assumes that perfect split; "
                  f"the measured {s['speedup']:.2f}x is what this VM gave.",
                  f"- The bound at scale: rank 0's serial part per batch (commit {m['commit'] * 1e3:.2f} ms, decoding and delta "
                  f"{(2 * m['chunk_recv'] + m['delta_secs']) * 1e3:.2f} ms) against {m['prefetch'] * 1e3:.1f} ms of pre-checks: the "
                  f"pipelined phase is bound by rank 0 from about {m['sample_bound_ranks']:.0f} ranks. The design change that moves "
                  "it past that (not built): commit the samples of disjoint regions of the joint space on several ranks (as tile "
                  "regions could be merged on several ranks), with a sequential pass only for samples whose Delta-neighbourhoods "
                  "cross a region boundary.", ""]
    lines += ["<!-- issue15 end -->"]
    return "\n".join(lines) + "\n"


def main():
    folder, doc = sys.argv[1], sys.argv[2]
    # the current build's file first, then any earlier commit's (cluster-JOB-COMMIT.json)
    paths = sorted(glob.glob(os.path.join(folder, "cluster-*.json")), key=lambda p: (os.path.basename(p).count("-"), p))
    results = [(p, json.load(open(p))) for p in paths]
    b = block(results)
    write_block(doc, "<!-- issue15 begin", "<!-- issue15 end -->", b)
    print(b)


if __name__ == "__main__":
    main()
