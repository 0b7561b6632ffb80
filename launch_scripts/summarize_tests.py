#!/usr/bin/python3
"""Reads catkin's JUnit XML results, prints a per-suite table and the closing line
'N passed, N failed', and exits non-zero if any test failed or none ran."""
import glob
import os
import sys
import xml.etree.ElementTree as ET


def main(results_dir):
    files = sorted(glob.glob(os.path.join(results_dir, "**", "*.xml"), recursive=True))
    passed = failed = skipped = 0
    rows = []
    for path in files:
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError as e:
            rows.append((os.path.relpath(path, results_dir), 0, 1, 0))
            failed += 1
            print(f"unreadable result file {path}: {e}")
            continue
        suites = [root] if root.tag == "testsuite" else root.findall("testsuite")
        for s in suites:
            cases = s.findall("testcase")
            f = sum(1 for c in cases if c.find("failure") is not None or c.find("error") is not None)
            sk = sum(1 for c in cases if c.find("skipped") is not None)
            n = len(cases)
            if n == 0:  # a suite that ran nothing (e.g. a rostest whose node died) is a failure
                f, n = int(s.get("failures", 0)) + int(s.get("errors", 0)) or 1, 1
            rows.append((os.path.relpath(path, results_dir) + ":" + s.get("name", "?"), n - f - sk, f, sk))
            passed += n - f - sk
            failed += f
            skipped += sk
            for c in cases:
                for tag in ("failure", "error"):
                    el = c.find(tag)
                    if el is not None:
                        print(f"FAILED {s.get('name')}.{c.get('name')}: {(el.get('message') or el.text or '')[:500]}")
    for name, p, f, sk in rows:
        print(f"  {'FAIL' if f else 'ok  '} {name}: {p} passed, {f} failed" + (f", {sk} skipped" if sk else ""))
    if passed + failed == 0:
        print("no test results found in", results_dir)
        return 1
    print(f"{passed} passed, {failed} failed" + (f", {skipped} skipped" if skipped else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    import argparse
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("results_dir", nargs="?", default="build/test_results", help="catkin's test_results folder")
    sys.exit(main(ap.parse_args().results_dir))
