#!/usr/bin/env python3
"""Counts the test cases in JUnit XML result files (gtest and rostest write
them; catkin adds MISSING-*.xml for a test binary that died) and prints one
line `N passed, N failed`. Exits 1 if anything failed or nothing ran."""
import argparse
import glob
import os
import sys
import xml.etree.ElementTree as ET


def count(path):
    passed = failed = skipped = 0
    failures = []
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        return 0, 1, 0, ["%s: unreadable result file (%s)" % (path, e)]
    for case in root.iter("testcase"):
        name = "%s.%s" % (case.get("classname", "?"), case.get("name", "?"))
        if case.find("failure") is not None or case.find("error") is not None:
            failed += 1
            failures.append(name)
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
        for name in names:
            print("FAILED: %s (%s)" % (name, os.path.basename(path)))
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
