#!/usr/bin/python3
"""Runs rostest and command-line scenarios (tests/<name>/) N times each, one at a time, and prints
pass counts per scenario. A run passes when its test passes, ends within --timeout, and leaves no
process behind (process_tags.py: everything a run starts carries its own MAPNBV_RUN_TAG; what
survives is reported, killed, and fails the run). With --load, every core is kept busy by a
background load for the whole session, so timing-dependent tests show up. Called by
stress_tests.sh (see there); the workspace must be built with its tests."""
import argparse
import glob
import os
import re
import signal
import subprocess
import sys
import time
import uuid

HERE = os.path.dirname(os.path.realpath(__file__))
REPO = os.path.dirname(HERE)
TESTS = os.path.join(REPO, "tests")
sys.path.insert(0, HERE)
from process_tags import kill_all, tagged  # noqa: E402


def scenarios():
    """name -> command: every rostest file and every command-line test (test_<folder>.py)."""
    out = {}
    for d in sorted(glob.glob(os.path.join(TESTS, "*", ""))):
        folder = os.path.basename(os.path.dirname(d))
        for t in sorted(glob.glob(os.path.join(d, "*.test"))):
            name = os.path.splitext(os.path.basename(t))[0]
            out[name] = ["rostest", "--text", "mapnbv_integration_tests", os.path.basename(t)]
        script = os.path.join(d, "test_%s.py" % folder)
        if os.path.exists(script):
            out[folder] = ["/usr/bin/python3", script]
    return out


def start_load(cores, command=None):
    """One busy process per core, at the same priority as the tests; or `command` (a shell
    command that keeps every core busy itself, e.g. the completion network's training)."""
    if command:
        return [subprocess.Popen(["bash", "-c", command], start_new_session=True)]
    return [subprocess.Popen(["/usr/bin/python3", "-c", "while True: pass"], start_new_session=True)
            for _ in range(cores)]


def stop_load(procs, grace=120.0):
    """SIGTERM (a training run saves its checkpoint on it), SIGKILL after `grace` seconds."""
    for p in procs:
        try:
            os.killpg(p.pid, signal.SIGTERM)
        except ProcessLookupError:
            pass
    deadline = time.time() + grace
    for p in procs:
        try:
            p.wait(max(0.0, deadline - time.time()))
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait()


def run_once(cmd, timeout, log_path):
    tag = uuid.uuid4().hex[:12]
    env = dict(os.environ, MAPNBV_RUN_TAG=tag)
    t0 = time.time()
    with open(log_path, "w") as log:
        p = subprocess.Popen(cmd, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True,
                             stdin=subprocess.DEVNULL)
        try:
            rc = p.wait(timeout)
            why = "" if rc == 0 else "exit %d" % rc
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait()
            rc, why = -1, "timed out after %.0f s" % timeout
    seconds = time.time() - t0
    time.sleep(1.0)  # children that are just exiting
    left = tagged(tag)
    if left:
        with open(log_path, "a") as log:
            log.write("\n[stress] %d processes left behind:\n" % len(left))
            for pid, c in left:
                log.write("  pid %d: %s\n" % (pid, c[:300]))
        kill_all(tag)
        why = (why + "; " if why else "") + "%d processes left behind" % len(left)
    return not why, why, seconds


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", type=int, help="runs per scenario")
    ap.add_argument("scenario", nargs="*", help="scenario names (default: all); see --list")
    ap.add_argument("--load", action="store_true", help="keep every core busy with a background load")
    ap.add_argument("--load-command", default="", help="with --load: this shell command is the load (it must keep "
                    "every core busy; default: one busy loop per core)")
    ap.add_argument("--timeout", type=float, default=900.0, help="seconds per run (default 900)")
    ap.add_argument("--logs", default=os.path.join(REPO, ".ros_home", "stress"), help="one log per run")
    ap.add_argument("--list", action="store_true", help="print the scenario names and exit")
    a = ap.parse_intermixed_args()  # "N --load scenario" as the README writes it
    known = scenarios()
    if a.list:
        print("\n".join(known))
        return 0
    if a.runs < 1:
        ap.error("runs: expected at least 1")
    unknown = [s for s in a.scenario if s not in known]
    if unknown:
        ap.error("unknown scenarios %s (known: %s)" % (", ".join(unknown), ", ".join(known)))
    names = a.scenario or list(known)
    os.makedirs(a.logs, exist_ok=True)
    # Killed (SIGTERM, SIGHUP), the run still stops its load: the finally below runs.
    for sig in (signal.SIGTERM, signal.SIGHUP):
        signal.signal(sig, lambda signum, frame: sys.exit(128 + signum))
    if not a.load and os.getloadavg()[0] > 0.5 * (os.cpu_count() or 2):
        print("warning: a quiet run, but the load average is %.1f on %d cores: something else is running"
              % (os.getloadavg()[0], os.cpu_count() or 2), flush=True)
    load = start_load(os.cpu_count() or 2, a.load_command) if a.load else []
    if a.load:
        print("load: %s" % (a.load_command or "%d busy loops" % (os.cpu_count() or 2)), flush=True)
    results = {n: [] for n in names}
    t_start = time.time()
    try:
        for k in range(a.runs):
            for n in names:
                log = os.path.join(a.logs, "%s_%s_%02d.log" % (n, "loaded" if a.load else "quiet", k + 1))
                ok, why, sec = run_once(known[n], a.timeout, log)
                results[n].append((ok, why, sec))
                passed = sum(r[0] for r in results[n])
                print("[%s run %d/%d] %-26s %s (%.0f s)%s | %d/%d passed so far | %.0f min elapsed"
                      % ("loaded" if a.load else "quiet", k + 1, a.runs, n, "PASS" if ok else "FAIL", sec,
                         "" if ok else ": " + why + " (log " + log + ")", passed, len(results[n]),
                         (time.time() - t_start) / 60), flush=True)
    finally:
        stop_load(load)
    print("\n%s, %d runs each, %.0f min:" % ("loaded (every core busy)" if a.load else "quiet", a.runs,
                                            (time.time() - t_start) / 60))
    print("| scenario | passed | mean s | failures |\n|---|---|---|---|")
    bad = 0
    for n in names:
        r = results[n]
        passed = sum(x[0] for x in r)
        bad += len(r) - passed
        why = "; ".join(sorted({x[1] for x in r if not x[0]}))
        print("| %s | %d/%d | %.0f | %s |" % (n, passed, len(r), sum(x[2] for x in r) / len(r), why or "-"))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
