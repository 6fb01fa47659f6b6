#!/usr/bin/env python3
"""One run of tools/soak.sh (issue 17), and its summary. Not meant to be called by hand.

  soak_run.py run ARGS...    start `bolt build`, watch its JSON progress lines, its temp files and
                             its tile spool, stop it at the moment asked for (kill -9, a SIGTERM
                             storm, or nothing: a full-disk run or a run to the end), wait until
                             its whole process group is gone, then check every file it left in
                             the folder; append one JSON record to --events, print a short line
  soak_run.py summary ARGS...  the results JSON and the closing lines from the records

Moments are positions on the uninterrupted build's timeline (--timeline, written by the
reference run with --timeline-out): seconds of work since its first progress line, with the tile
phase mapped by tiles done and the sampling phase by samples drawn, so that a resumed run, which
starts where its checkpoint was, is stopped at the same place of the build whatever it redid.
Python's standard library only.
"""
import argparse
import glob
import json
import os
import random
import signal
import struct
import subprocess
import sys
import threading
import time

SPOOL_HEADER = 64
SPOOL_MAGIC = b"BOLTTSPL"
RECORD_MAGIC = 0x454C4954  # "TILE"


def spool_state(path):
    """Complete records of a tile spool, bytes after the last one (a torn record), header sanity."""
    out = {"exists": False, "header_ok": False, "records": 0, "torn_bytes": 0, "bad_record": None}
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError:
        return out
    out["exists"] = True
    if len(data) < SPOOL_HEADER or data[:8] != SPOOL_MAGIC:
        out["torn_bytes"] = len(data)
        return out
    out["header_ok"] = True
    off = SPOOL_HEADER
    while len(data) - off >= 32:
        magic, n, index = struct.unpack_from("<IIQ", data, off)
        if magic != RECORD_MAGIC or index != out["records"]:
            out["bad_record"] = out["records"]
            break
        size = 32 + 12 * n
        size = (size + 7) // 8 * 8 + 8
        if off + size > len(data):
            break
        off += size
        out["records"] += 1
    out["torn_bytes"] = len(data) - off
    return out


class SpoolWatch:
    """Counts the complete records of a growing spool, reading only what was appended."""

    def __init__(self, path):
        self.path, self.fd, self.off, self.records, self.ino = path, None, SPOOL_HEADER, 0, None

    def poll(self):
        try:
            st = os.stat(self.path)
        except OSError:
            return self.records
        if self.fd is None or st.st_ino != self.ino or st.st_size < self.off:
            if self.fd is not None:
                os.close(self.fd)
            self.fd, self.ino, self.off, self.records = os.open(self.path, os.O_RDONLY), st.st_ino, SPOOL_HEADER, 0
        while st.st_size - self.off >= 32:
            head = os.pread(self.fd, 32, self.off)
            if len(head) < 32:
                break
            magic, n, index = struct.unpack_from("<IIQ", head)
            if magic != RECORD_MAGIC:
                break
            size = (32 + 12 * n + 7) // 8 * 8 + 8
            if self.off + size > st.st_size:
                break
            self.off += size
            self.records = index + 1
        return self.records


def temp_files(out):
    folder, name = os.path.split(out)
    return sorted(glob.glob(os.path.join(folder or ".", "." + glob.escape(name) + ".tmp.*")))


def position(ev, tl):
    """Where a progress or resume event is on the reference timeline (work seconds)."""
    phase = ev.get("phase")
    if phase == "tiles":
        total = max(1, ev.get("tiles_total", tl["tiles_total"]))
        return tl["tiles_end"] * ev.get("tiles_done", 0) / total
    if phase in ("sampling", "done"):
        frac = min(1.0, ev.get("samples", 0) / max(1, tl["samples"]))
        return tl["sampling_start"] + frac * (tl["end"] - tl["sampling_start"])
    return None


def group_alive(pgid):
    try:
        os.killpg(pgid, 0)
        return True
    except ProcessLookupError:
        return False
    except PermissionError:
        return True


def bolt_json(bolt, *args):
    p = subprocess.run([bolt, *args, "--json"], capture_output=True, text=True)
    if p.returncode != 0:
        return p.returncode, (p.stderr.strip() or p.stdout.strip())
    try:
        return 0, json.loads(p.stdout)
    except ValueError:
        return 99, "not JSON: " + p.stdout[:200]


def cmd_run(a):
    tl = json.load(open(a.timeline)) if a.timeline else None
    out = a.out
    pre = {"exists": os.path.exists(out), "spool": os.path.exists(out + ".tiles")}
    if pre["exists"] and a.mode == "disk":
        with open(out, "rb") as f:
            before = f.read()
    argv = [a.bolt, "build", a.job, "--out", out, "--progress", "lines"]
    if a.background:
        argv.append("--background-checkpoints")
    if a.threads is not None:
        argv += ["--threads", str(a.threads)]
    if a.mode == "disk":  # as a job script would: (ulimit -f BLOCKS; exec bolt build ...)
        argv = ["bash", "-c", 'ulimit -f "$1" && shift && exec "$@"', "soak", str(a.limit_kb)] + argv
    lines, texts = [], []
    state = {"last": None, "first_t": None, "resume": None, "ckpts": []}
    lock = threading.Lock()
    t0 = time.monotonic()
    p = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                         start_new_session=True)

    def reader():
        for line in p.stderr:
            t = time.monotonic() - t0
            line = line.rstrip("\n")
            ev = None
            if line.startswith("{"):
                try:
                    ev = json.loads(line)
                except ValueError:
                    ev = None
            with lock:
                if ev is None:
                    texts.append(line)
                    continue
                lines.append((t, ev))
                kind = ev.get("event")
                if state["first_t"] is None and kind in ("progress", "resume"):
                    state["first_t"] = t
                if kind == "resume":
                    state["resume"] = ev
                if kind in ("progress", "resume"):
                    state["last"] = (t, ev)
                if kind == "checkpoint":
                    state["ckpts"].append((t, ev))

    th = threading.Thread(target=reader, daemon=True)
    th.start()
    spool = SpoolWatch(out + ".tiles")
    act_at = None  # monotonic seconds since start at which to act
    armed_write = False
    merge_seen = None
    acted = None  # what we did and when
    obs = {}
    rng = random.Random(a.rng)

    def observe():
        with lock:
            last = state["last"]
            o = {"saw_line": state["first_t"] is not None,
                 "last_phase": last[1].get("phase") if last else None,
                 "tiles_done": last[1].get("tiles_done") if last else None,
                 "tiles_total": last[1].get("tiles_total") if last else None,
                 "samples": last[1].get("samples") if last else None,
                 "final_written": any(e.get("status") not in ("in progress",) for _, e in state["ckpts"]),
                 "checkpoints_written": len(state["ckpts"])}
        o["temp_files"] = len(temp_files(out))
        o["spool_records"] = spool.poll() if os.path.exists(out + ".tiles") else None
        return o

    def act():
        nonlocal acted
        obs.update(observe())
        t = time.monotonic() - t0
        if a.mode == "kill":
            if a.group:
                os.killpg(p.pid, signal.SIGKILL)
            else:
                os.kill(p.pid, signal.SIGKILL)
            acted = {"action": "kill-9-group" if a.group else "kill-9", "t": t}
        elif a.mode == "storm":
            for i in range(a.storm):
                try:
                    if a.group:
                        os.killpg(p.pid, signal.SIGTERM)
                    else:
                        os.kill(p.pid, signal.SIGTERM)
                except ProcessLookupError:
                    break
                if i + 1 < a.storm:
                    time.sleep(a.storm_gap)
            acted = {"action": "sigterm-storm-group" if a.group else "sigterm-storm", "t": t,
                     "signals": a.storm}

    deadline = t0 + a.timeout
    hung = False
    while True:
        if p.poll() is not None:
            break
        now = time.monotonic()
        if now > deadline:
            hung = True
            os.killpg(p.pid, signal.SIGKILL)
            p.wait()
            break
        el = now - t0
        if acted is None and a.mode in ("kill", "storm"):
            if a.aim == "start":
                if el >= a.jitter:
                    act()
            elif a.aim in ("position", "write"):
                with lock:
                    last = state["last"]
                if last is not None and tl is not None:
                    pos = position(last[1], tl)
                    if pos is not None:
                        act_at = last[0] + max(0.0, a.target - pos)
                if act_at is not None and el >= act_at:
                    if a.aim == "position":
                        act()
                    else:
                        armed_write = True
                if armed_write and temp_files(out):
                    if a.jitter > 0:
                        time.sleep(rng.uniform(0, a.jitter))
                    act()
            elif a.aim == "merge":
                with lock:
                    last = state["last"]
                total = (last[1].get("tiles_total") if last else None) or (tl or {}).get("tiles_total")
                if last is not None and last[1].get("phase") != "tiles":
                    pass  # past the merge: nothing to aim at, the run goes to its end
                elif merge_seen is None and total and os.path.exists(out + ".tiles") and spool.poll() >= total:
                    merge_seen = el
                if merge_seen is not None and el >= merge_seen + a.jitter:
                    act()
        time.sleep(a.poll)
    rc = p.returncode
    t_exit = time.monotonic() - t0
    th.join(timeout=5)
    # The whole group (a forked checkpoint writer) must be gone before the files are judged.
    linger = 0.0
    while group_alive(p.pid) and linger < 10:
        time.sleep(0.01)
        linger += 0.01
    linger_left = group_alive(p.pid)
    if linger_left:
        os.killpg(p.pid, signal.SIGKILL)

    rec = {"job": a.name, "variant": a.variant, "cycle": a.cycle, "run": a.run_id, "mode": a.mode,
           "aim": a.aim if a.mode in ("kill", "storm") else None, "target": a.target, "jitter": a.jitter,
           "background": a.background, "group": a.group, "limit_kb": a.limit_kb if a.mode == "disk" else None,
           "rng": a.rng, "existed_before": pre["exists"], "rc": rc, "seconds": round(t_exit, 3),
           "hung": hung, "writer_lingered": linger_left, "problems": []}
    if acted:
        rec.update(acted)
        rec["t"] = round(rec["t"], 4)
        rec.update(obs)
        rec["landed"] = rc == -signal.SIGKILL if a.mode == "kill" else rc != 0
        if a.mode == "storm":
            rec["storm_to_exit"] = round(t_exit - acted["t"], 3)
    with lock:
        rec["resumed"] = state["resume"] is not None
        rec["saw_progress"] = state["first_t"] is not None
        rec["messages"] = texts[-6:]
    # Phase the stop landed in.
    if acted and rec["landed"]:
        if not obs["saw_line"]:
            phase = "start"
        elif obs["temp_files"] > 0:
            phase = "checkpoint-write"
        elif obs["final_written"]:
            phase = "end"
        elif obs["last_phase"] == "tiles" and obs["spool_records"] is not None and obs["tiles_total"] and \
                obs["spool_records"] >= obs["tiles_total"]:
            phase = "merge"
        elif obs["last_phase"] == "tiles":
            phase = "tiles-spooled" if obs["spool_records"] is not None else "tiles"
        else:
            phase = obs["last_phase"] or "start"
        rec["phase"] = phase
        if phase == "checkpoint-write":
            rec["write_phase"] = obs["last_phase"] or "start"

    probs = rec["problems"]
    if hung:
        probs.append(f"no exit within {a.timeout} s")
    if linger_left:
        probs.append("a process of the build's group outlived it by 10 s")
    if rc == 2:
        probs.append("refused: " + " | ".join(texts[-3:]))
    if pre["exists"] and rec["saw_progress"] and not rec["resumed"] and rc != 2:
        if not any("already" in t for t in texts):
            probs.append("a checkpoint was there but the run did not resume it")
    if a.mode == "storm" and acted and not hung:
        stopped_msg = any("stopped by SIGTERM" in t and "written" in t for t in texts)
        if rc == 75:
            rec["storm_outcome"] = "exit 75, checkpoint written"
        elif rc == 0:
            rec["storm_outcome"] = "exit 0, finished first"
        elif rc == -signal.SIGTERM and not obs.get("saw_line") and not stopped_msg:
            rec["storm_outcome"] = "killed by SIGTERM during start-up, before bolt's handlers (nothing written yet)"
        elif rc == -signal.SIGTERM and stopped_msg:
            rec["storm_outcome"] = "checkpoint written, then killed by a later SIGTERM of the storm (status 143, not 75)"
            probs.append("exit status lost: bolt wrote its stop checkpoint and said so, then a later SIGTERM of the "
                         "storm killed it (killed by SIGTERM, shell status 143, instead of exit 75)")
        else:
            rec["storm_outcome"] = f"exit {rc}"
            probs.append(f"SIGTERM storm: exit {rc} (killed while bolt's handlers were in place?)")
        if rec.get("storm_to_exit", 0) > a.stop_bound:
            probs.append(f"SIGTERM storm: {rec['storm_to_exit']} s to exit (bound {a.stop_bound} s)")
    if a.mode == "disk":
        rec["disk_outcome"] = {0: "finished under the limit", 1: "write failed, build stopped (exit 1)",
                               -signal.SIGXFSZ: "killed by SIGXFSZ"}.get(rc, f"exit {rc}")
        if rc == 1:
            msg = " ".join(texts)
            if "intact" not in msg and "no checkpoint was written" not in msg:
                probs.append("full disk: exit 1 without saying the last checkpoint is intact: " + msg[-300:])
            rec["says_disk_full"] = "disk full" in msg or "File too large" in msg
            rec["disk_error"] = texts[-1][-300:] if texts else ""
            what = "a spool append" if ".tiles" in rec["disk_error"].split(";")[0] else "a checkpoint write"
            rec["disk_outcome"] = f"{what} failed, build stopped (exit 1)"
            if pre["exists"]:
                try:
                    with open(out, "rb") as f:
                        rec["checkpoint_unchanged"] = f.read() == before
                except OSError:
                    rec["checkpoint_unchanged"] = False
        elif rc not in (0, -signal.SIGXFSZ):
            probs.append(f"full disk: exit {rc}: " + " | ".join(texts[-3:]))
    rec["completed"] = rc == 0
    # Every file the run left must be readable.
    unreadable = []
    status = None
    if os.path.exists(out):
        code, info = bolt_json(a.bolt, "info", out)
        if code != 0:
            unreadable.append(f"{os.path.basename(out)}: bolt info exit {code}: {info}")
        code, st = bolt_json(a.bolt, "status", out)
        if code != 0:
            unreadable.append(f"{os.path.basename(out)}: bolt status exit {code}: {st}")
        else:
            status = st
            rec["left"] = {k: st.get(k) for k in ("build_status", "phase", "tiles_done", "samples", "writes",
                                                  "spooled_tiles")}
            if a.build_hash and st.get("build_hash") != a.build_hash:
                unreadable.append(f"{os.path.basename(out)}: build_hash {st.get('build_hash')}, want {a.build_hash}")
    sp = spool_state(out + ".tiles")
    if sp["exists"]:
        rec["spool"] = sp
        need = (status or {}).get("spooled_tiles", 0) or 0
        if need and (not sp["header_ok"] or sp["records"] < need):
            unreadable.append(f"{os.path.basename(out)}.tiles: {sp['records']} complete records, the checkpoint "
                              f"counts {need} (header ok: {sp['header_ok']})")
    elif status and (status.get("spooled_tiles") or 0) > 0:
        unreadable.append(f"{os.path.basename(out)}.tiles: missing, the checkpoint counts "
                          f"{status['spooled_tiles']} spooled tiles")
    if rc == 75 and status and status.get("build_status") != "interrupted":
        probs.append(f"exit 75 but the checkpoint says '{status.get('build_status')}'")
    if rc == 0 and status and status.get("build_status") not in ("complete", "budget reached"):
        probs.append(f"exit 0 but the file says '{status.get('build_status')}'")
    if rc == 0 and sp["exists"]:
        probs.append("the tile spool is left after a finished build")
    if rc == 2 and not unreadable:
        unreadable.append("refused on resume: " + " | ".join(texts[-2:]))
    rec["unreadable"] = unreadable
    rec["temp_left"] = [os.path.basename(f) for f in temp_files(out)]
    probs.extend(unreadable)
    with open(a.events, "a") as f:
        f.write(json.dumps(rec, sort_keys=True) + "\n")
    if a.timeline_out:
        with lock:
            evs = list(lines)
        first = state["first_t"]
        prog = [(t, e) for t, e in evs if e.get("event") == "progress"]
        ck = [(t, e) for t, e in evs if e.get("event") == "checkpoint"]
        end_tiles = next((t for t, e in ck if e.get("phase") in ("sampling", "done")), None)
        last_tiles = max((t for t, e in prog if e.get("phase") == "tiles"), default=first)
        final = ck[-1][0] if ck else t_exit
        total = next((e.get("tiles_total") for t, e in prog), 0)
        samples = max((e.get("samples", 0) for t, e in prog), default=0)
        tiles_end = (end_tiles if end_tiles is not None else last_tiles) - first
        json.dump({"startup": first, "tiles_end": last_tiles - first, "sampling_start": tiles_end,
                   "end": final - first, "tiles_total": total, "samples": samples,
                   "merge": max(0.0, tiles_end - (last_tiles - first)), "wall": t_exit}, open(a.timeline_out, "w"))
    for pr in probs:
        print(f"soak: PROBLEM in run {a.run_id} ({a.name}, {a.variant}, {a.mode}): {pr}", file=sys.stderr)
    ok = "ok" if not probs else "PROBLEM"
    print(rc, int(rec["completed"]), int(acted is not None), rec.get("phase", "-"), ok, len(unreadable))


def cmd_summary(a):
    recs = [json.loads(l) for l in open(a.events)]
    meta = json.load(open(a.meta))
    jobs = {}
    for name, m in meta["jobs"].items():
        rs = [r for r in recs if r["job"] == name]
        kills = [r for r in rs if r["mode"] == "kill"]
        landed = [r for r in kills if r.get("landed")]
        phases = {}
        for r in landed:
            phases[r["phase"]] = phases.get(r["phase"], 0) + 1
        wphases = {}
        for r in landed:
            if r["phase"] == "checkpoint-write":
                wphases[r["write_phase"]] = wphases.get(r["write_phase"], 0) + 1
        storms = [r for r in rs if r["mode"] == "storm"]
        sout = {}
        for r in storms:
            k = r.get("storm_outcome", f"exit {r['rc']}")
            sout[k] = sout.get(k, 0) + 1
        disks = [r for r in rs if r["mode"] == "disk"]
        dout = {}
        for r in disks:
            k = r["disk_outcome"]
            if r["rc"] == 1 and "checkpoint_unchanged" in r:
                k += ", previous checkpoint " + ("unchanged" if r["checkpoint_unchanged"] else
                                                 "replaced by a later complete one")
            elif r["rc"] == 1:
                k += ", no checkpoint existed"
            dout[k] = dout.get(k, 0) + 1
        cycles = m["cycles"]
        cycle_matched = {c["cycle"]: c["hash"] == m["reference_hash"] for c in cycles}
        jobs[name] = {
            "job": m["job"],
            "reference_hash": m["reference_hash"],
            "reference_hash_spooled": m.get("reference_hash_spooled"),
            "reference_seconds": m["reference_seconds"],
            "kills": len(landed),
            "kills_sent_after_the_build_ended": len(kills) - len(landed),
            "kills_by_phase": dict(sorted(phases.items())),
            "kills_in_checkpoint_writes_by_phase": dict(sorted(wphases.items())),
            "kills_to_the_process_group": sum(1 for r in landed if r["group"]),
            "kills_with_background_writer": sum(1 for r in landed if r["background"]),
            "resumed_builds": sum(1 for c in cycles if c["interruptions"] > 0),
            "matches": sum(1 for c in cycles if c["interruptions"] > 0 and c["hash"] == m["reference_hash"]),
            # Each kill -9 is resumed; the build it was part of (its cycle) ended with the hash.
            "kills_resumed_to_the_hash": sum(1 for r in landed if cycle_matched.get(r["cycle"], False)),
            "cycles": len(cycles),
            "interruptions_per_resumed_build": [c["interruptions"] for c in cycles if c["interruptions"] > 0],
            "unreadable_files": sum(len(r["unreadable"]) for r in rs),
            "unreadable_details": [u for r in rs for u in r["unreadable"]],
            "problems": [f"run {r['run']}: {p}" for r in rs for p in r["problems"] if p not in r["unreadable"]] +
                        [f"cycle {c['cycle']}: {c['temp_files_left']} temp files left at its end" for c in cycles
                         if c["temp_files_left"]] +
                        ([] if m.get("reference_hash_spooled") == m["reference_hash"] else
                         [f"the spooled build's hash {m.get('reference_hash_spooled')} differs"]),
            "stale_temp_files_after_kills": sum(len(r["temp_left"]) for r in rs),
            "torn_spool_tails": sum(1 for r in rs if r.get("spool", {}).get("torn_bytes", 0) > 0),
            "storms": len(storms),
            "storm_outcomes": sout,
            "storm_max_seconds_to_exit": max((r.get("storm_to_exit", 0) for r in storms), default=None),
            "full_disk_runs": len(disks),
            "full_disk_outcomes": dout,
            "runs": len(rs),
            "wall_seconds": m["wall_seconds"],
        }
    res = {"command": meta["command"], "N": meta["N"], "seed": meta["seed"], "bolt": meta["bolt"],
           "threads": meta["threads"], "date": meta["date"], "machine": meta["machine"], "jobs": jobs,
           "wall_seconds": meta["wall_seconds"]}
    res["runs"] = [{k: v for k, v in r.items() if k != "messages" or r["problems"]} for r in recs]
    tot = lambda k: sum(j[k] for j in jobs.values())
    res["totals"] = {k: tot(k) for k in ("kills", "kills_resumed_to_the_hash", "resumed_builds", "matches",
                                         "unreadable_files", "storms", "full_disk_runs")}
    res["totals"]["problems"] = sum(len(j["problems"]) for j in jobs.values())
    if a.json:
        with open(a.json, "w") as f:
            json.dump(res, f, indent=2)
            f.write("\n")
    for name, j in jobs.items():
        print(f"soak: {name}: {j['kills']} kills {j['kills_by_phase']}, {j['matches']}/{j['resumed_builds']} "
              f"resumed builds matched {j['reference_hash']}, {j['unreadable_files']} unreadable, "
              f"{j['storms']} storms {j['storm_outcomes']}, {j['full_disk_runs']} full-disk runs "
              f"{j['full_disk_outcomes']}, {j['wall_seconds']:.0f} s")
        for p in j["problems"]:
            print(f"soak: {name}: PROBLEM {p}")
    t = res["totals"]
    print(f"soak: {t['kills']} kills over {len(jobs)} jobs, {t['kills_resumed_to_the_hash']} of them resumed to "
          f"the uninterrupted hash: {t['matches']}/{t['resumed_builds']} resumed builds "
          f"ended with it, {t['unreadable_files']} unreadable files, {t['storms']} SIGTERM "
          f"storms, {t['full_disk_runs']} full-disk runs, {t['problems']} other problems ({res['wall_seconds']:.0f} s)")
    bad = (t["matches"] != t["resumed_builds"] or t["kills_resumed_to_the_hash"] != t["kills"] or
           t["unreadable_files"] or t["problems"])
    sys.exit(1 if bad else 0)


def main():
    ap = argparse.ArgumentParser()
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run")
    r.add_argument("--bolt", required=True)
    r.add_argument("--job", required=True)
    r.add_argument("--out", required=True)
    r.add_argument("--events", required=True)
    r.add_argument("--name", required=True)
    r.add_argument("--variant", default="")
    r.add_argument("--cycle", type=int, default=0)
    r.add_argument("--run-id", type=int, default=0)
    r.add_argument("--mode", choices=["kill", "storm", "disk", "finish"], required=True)
    r.add_argument("--aim", choices=["position", "write", "start", "merge"], default="position")
    r.add_argument("--target", type=float, default=0.0)
    r.add_argument("--jitter", type=float, default=0.0)
    r.add_argument("--rng", type=int, default=0)
    r.add_argument("--background", action="store_true")
    r.add_argument("--group", action="store_true")
    r.add_argument("--limit-kb", type=int, default=0)
    r.add_argument("--storm", type=int, default=5)
    r.add_argument("--storm-gap", type=float, default=0.01)
    r.add_argument("--stop-bound", type=float, default=30.0)
    r.add_argument("--threads", type=int)
    r.add_argument("--timeline")
    r.add_argument("--timeline-out")
    r.add_argument("--build-hash", default="")
    r.add_argument("--timeout", type=float, default=300.0)
    r.add_argument("--poll", type=float, default=0.002)
    s = sub.add_parser("summary")
    s.add_argument("--events", required=True)
    s.add_argument("--meta", required=True)
    s.add_argument("--json")
    a = ap.parse_args()
    if a.cmd == "run":
        cmd_run(a)
    else:
        cmd_summary(a)


if __name__ == "__main__":
    main()
