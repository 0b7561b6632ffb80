#!/usr/bin/python3
"""Processes left behind by a test run: every process the run started inherits the environment
variable MAPNBV_RUN_TAG=<tag> (roslaunch, masters, nodes, xvfb-run and rviz, processes in
network namespaces), so after the run any process that still carries the tag survived it.

  process_tags.py TAG [--kill]   lists them (pid and command line), kills them with --kill,
                                 exits 1 if there were any, 0 if none."""
import argparse
import os
import signal
import sys
import time


def tagged(tag):
    """[(pid, command line)] of the processes whose environment holds MAPNBV_RUN_TAG=tag."""
    needle = ("MAPNBV_RUN_TAG=%s" % tag).encode()
    me = os.getpid()
    out = []
    for d in os.listdir("/proc"):
        if not d.isdigit() or int(d) == me:
            continue
        try:
            with open("/proc/%s/environ" % d, "rb") as f:
                env = f.read().split(b"\0")
            if needle not in env:
                continue
            with open("/proc/%s/cmdline" % d, "rb") as f:
                cmd = f.read().replace(b"\0", b" ").decode(errors="replace").strip()
            out.append((int(d), cmd))
        except OSError:  # gone meanwhile, or not ours to read
            continue
    return out


def kill_all(tag, grace=3.0):
    """SIGTERM, then SIGKILL after `grace` seconds, every process carrying the tag."""
    for sig in (signal.SIGTERM, signal.SIGKILL):
        procs = tagged(tag)
        if not procs:
            return
        for pid, _ in procs:
            try:
                os.kill(pid, sig)
            except OSError:
                pass
        deadline = time.time() + grace
        while time.time() < deadline and tagged(tag):
            time.sleep(0.1)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("tag")
    ap.add_argument("--kill", action="store_true", help="kill what is left")
    a = ap.parse_args()
    left = tagged(a.tag)
    for pid, cmd in left:
        print("left behind: pid %d: %s" % (pid, cmd[:200]))
    if left and a.kill:
        kill_all(a.tag)
    return 1 if left else 0


if __name__ == "__main__":
    sys.exit(main())
