#!/usr/bin/env python3
"""Counts the test cases in JUnit XML result files (gtest and rostest write
them; catkin adds MISSING-*.xml for a test binary that died) and prints one
line `N passed, N failed`. Exits 1 if anything failed or nothing ran.
For each failed case it first prints its name and the start of its message,
so that a CI log says why without the result files."""
import argparse
import glob
import os
import sys
import xml.etree.ElementTree as ET


HEAD_LINES, TAIL_LINES = 10, 15


def why(element):
    """The lines of a failure's message and text (gtest puts the expression
    in both; the traceback of a rostest is in the text): the first and the
    last ones, where a traceback ends."""
    lines = []
    for part in (element.get("message") or "", element.text or ""):
        for line in part.strip().splitlines():
            if line.strip() and line not in lines:
                lines.append(line)
    if len(lines) > HEAD_LINES + TAIL_LINES:
        left_out = len(lines) - HEAD_LINES - TAIL_LINES
        lines = lines[:HEAD_LINES] + ["... (%d lines left out)" % left_out] + lines[-TAIL_LINES:]
    return lines


def count(path):
    passed = failed = skipped = 0
    failures = []
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        return 0, 1, 0, [(os.path.basename(path), ["unreadable result file (%s)" % e])]
    for case in root.iter("testcase"):
        name = "%s.%s" % (case.get("classname", "?"), case.get("name", "?"))
        bad = case.find("failure")
        if bad is None:
            bad = case.find("error")
        if bad is not None:
            failed += 1
            failures.append((name, why(bad)))
        elif case.find("skipped") is not None or case.get("status") == "notrun":
            skipped += 1
        else:
            passed += 1
    return passed, failed, skipped, failures


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("results_dir")
    args = parser.parse_args()
    files = sorted(glob.glob(os.path.join(args.results_dir, "**", "*.xml"), recursive=True))
    passed = failed = skipped = 0
    for path in files:
        p, f, s, names = count(path)
        passed, failed, skipped = passed + p, failed + f, skipped + s
        for name, lines in names:
            print("FAILED: %s (%s)" % (name, os.path.basename(path)))
            for line in lines:
                print("    " + line)
    line = "%d passed, %d failed" % (passed, failed)
    if skipped:
        line += ", %d skipped" % skipped
    print(line)
    if passed + failed == 0:
        print("no test results found in %s" % args.results_dir, file=sys.stderr)
        return 1
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
