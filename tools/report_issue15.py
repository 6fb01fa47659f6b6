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
    one_batch = prefetch + commit              # one process, per batch
    for r in (1, 2, 8, 32, 128):
        # Tiles: every rank checks; rank 0 also merges and decodes each tile, so it is the bound once
        # it spends all its time on that: tiles/s = min(R / check-ish, 1 / (merge + recv)).
        serial = merge + recv
        tiles_s = min(r / (check + serial / r) if r > 1 else 1 / one_tile, 1 / serial, LINK / tile_bytes)
        # Sampling: a batch is the commit (rank 0 alone, the workers idle) plus the pre-check spread
        # over R ranks, plus rank 0 decoding all results and sending R - 1 deltas.
        frac_remote = (r - 1) / r
        serial_batch = commit + (chunk_recv * 2 * frac_remote + delta_secs + (r - 1) * delta_bytes / LINK if r > 1 else 0)
        # As built: batch-synchronous, so every batch also pays the measured wait for its last
        # chunks (taken as constant in R: fewer samples per chunk, but more ranks to wait for).
        wait = sc["wait_seconds"] / batches if r > 1 else 0
        t_batch = serial_batch + prefetch / r + wait
        # With the design change below (batch k + 1 pre-checked while batch k commits): the
        # serial part and the spread pre-checks overlap, and nobody waits for a batch's tail.
        t_piped = max(serial_batch, (prefetch + serial_batch) / r)  # rank 0 pre-checks in its spare time
        samples_s = batch / t_batch if r > 1 else batch / one_batch
        piped_s = batch / t_piped if r > 1 else batch / one_batch
        out["rows"].append({"ranks": r, "tiles_per_s": tiles_s, "tile_speedup": tiles_s * one_tile,
                            "samples_per_s": samples_s, "sample_speedup": samples_s * one_batch / batch,
                            "piped_per_s": piped_s, "piped_speedup": piped_s * one_batch / batch,
                            "batch_seconds": t_batch})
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
                  f"| pre-check per sample: one process (its whole sampling phase / samples) | {m['alone_us']:.1f} us |",
                  f"| pre-check per sample: rank 0 / the worker, in the 2-rank run | {m['rank0_us']:.1f} / {m['worker_us']:.1f} us |",
                  f"| rank 0 waiting for the worker's last chunks of a batch | {m['wait_batch'] * 1e3:.2f} ms per batch |", "",
                  "Scaling model (R ranks of one thread each; from the unit costs above; the network is taken as one "
                  f"10 Gb/s link into rank 0, {LINK / 1e9:.2f} GB/s, an assumption; predicted, not measured beyond 2 ranks):", "",
                  "| ranks | tiles/s | tile-phase speedup | samples/s as built | sampling speedup as built | samples/s pipelined | sampling speedup pipelined |",
                  "|---|---|---|---|---|---|---|"]
        for row in m["rows"]:
            lines.append(f"| {row['ranks']} | {row['tiles_per_s']:,.0f} | {row['tile_speedup']:.1f}x | "
                         f"{row['samples_per_s']:,.0f} | {row['sample_speedup']:.1f}x | {row['piped_per_s']:,.0f} | "
                         f"{row['piped_speedup']:.1f}x |")
        lines += ["",
                  f"- Tile phase: rank 0 merges and decodes every tile ({(m['merge'] + m['recv']) * 1e3:.3f} ms per tile) while a "
                  f"check costs {m['check'] * 1e3:.1f} ms, so the merge becomes the bound at about "
                  f"{m['tile_bound_ranks']:.0f} ranks; the network carries {m['tile_bytes']:,.0f} bytes per tile, far below the link.",
                  f"- Sampling phase, as built: a batch is pre-checked by all ranks, then committed by rank 0 while the workers "
                  f"idle, and it ends with its slowest chunk; rank 0 waited {m['wait_batch'] * 1e3:.2f} ms per batch for the "
                  f"worker's last chunks, more than the commit itself ({m['commit'] * 1e3:.2f} ms). That wait is what keeps 2 ranks at "
                  f"{s['speedup']:.2f}x (the model with the measured wait gives {m['rows'][1]['sample_speedup']:.2f}x), and it does not "
                  "shrink with more ranks: the model flattens out well before 32 ranks.",
                  f"- The bound: rank 0's serial part per batch (commit {m['commit'] * 1e3:.2f} ms, decoding and delta "
                  f"{(2 * m['chunk_recv'] + m['delta_secs']) * 1e3:.2f} ms) against {m['prefetch'] * 1e3:.1f} ms of pre-checks: even without "
                  f"the wait, the serial part bounds the phase from about {m['sample_bound_ranks']:.0f} ranks, before 32.",
                  "- The design change that moves it (not built this issue): pipeline the batches. Batch k + 1 is handed out as soon "
                  "as batch k's chunks are all handed out, pre-checked against the replica as it stands (one delta behind); the memo is "
                  "only a cache of pure answers, so a stale pre-check costs misses at the commit (`commit_checks`), never a different "
                  "roadmap. Then rank 0 commits while the workers pre-check and nobody waits for a batch's tail (the 'pipelined' "
                  "columns: the bound becomes rank 0's serial part alone). Past that, the commit itself must be split: commit the "
                  "samples of disjoint regions of the joint space on several ranks (as tile regions could be merged on several "
                  "ranks), with a sequential pass only for samples whose Delta-neighbourhoods cross a region boundary.", ""]
    lines += ["<!-- issue15 end -->"]
    return "\n".join(lines) + "\n"


def main():
    folder, doc = sys.argv[1], sys.argv[2]
    results = [(p, json.load(open(p))) for p in sorted(glob.glob(os.path.join(folder, "cluster-*.json")))]
    text = open(doc).read()
    b = block(results)
    begin, end = "<!-- issue15 begin", "<!-- issue15 end -->"
    if begin in text:
        i = text.index(begin)
        j = text.index(end) + len(end) + 1
        text = text[:i] + b + text[j:]
    else:
        text = text.rstrip("\n") + "\n\n" + b
    open(doc, "w").write(text)
    print(b)


if __name__ == "__main__":
    main()
