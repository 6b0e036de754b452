#!/usr/bin/env python3
"""Counts the test cases in JUnit XML result files under the folders given
(gtest and rostest write them, catkin adds MISSING-*.xml for a test binary
that died; ctest writes one for the plain CMake build, one case per gtest
case, and scripts/check_layers.py one for its checks) and prints one line
`N passed, N failed`. Exits 1 if anything failed, nothing ran, or a folder
holds no results.
For each failed case it first prints its name and the start of its message,
so that a CI log says why without the result files."""
import argparse
import glob
import os
import sys
import xml.etree.ElementTree as ET


HEAD_LINES, TAIL_LINES = 10, 15


def why(element, case):
    """The lines of a failure's message and text (gtest puts the expression
    in both; the traceback of a rostest is in the text; ctest has only the
    test's output): the first and the last ones, where a traceback ends."""
    lines = []
    parts = [element.get("message") or "", element.text or ""]
    if not parts[1].strip():
        out = case.find("system-out")
        parts.append(out.text or "" if out is not None else "")
    for part in parts:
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
        classname, name = case.get("classname", "?"), case.get("name", "?")
        if classname != name:  # ctest repeats the name
            name = "%s.%s" % (classname, name)
        bad = case.find("failure")
        if bad is None:
            bad = case.find("error")
        if bad is not None:
            failed += 1
            failures.append((name, why(bad, case)))
        elif case.find("skipped") is not None or case.get("status") == "notrun":
            skipped += 1
        else:
            passed += 1
    return passed, failed, skipped, failures


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("results_dirs", nargs="+", metavar="results_dir")
    args = parser.parse_args()
    files, empty = [], []
    for folder in args.results_dirs:
        found = sorted(glob.glob(os.path.join(folder, "**", "*.xml"), recursive=True))
        files += found
        if not found:
            empty.append(folder)
    passed = failed = skipped = 0
    for path in files:
        p, f, s, names = count(path)
        passed, failed, skipped = passed + p, failed + f, skipped + s
        for name, lines in names:
            print("FAILED: %s (%s)" % (name, os.path.basename(path)))
            for line in lines:
                print("    " + line)
    for folder in empty:
        print("no test results found in %s" % folder)
    line = "%d passed, %d failed" % (passed, failed)
    if skipped:
        line += ", %d skipped" % skipped
    print(line)
    if passed + failed == 0 or empty:
        return 1
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
