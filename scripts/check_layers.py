#!/usr/bin/env python3
"""Checks that core and control stay free of ROS, in a plain CMake build of
them (cmake/libraries): two checks, each a test case of the JUnit file that
--junit writes, and a third that reads the sources alone.

- includes: every file under include/quadrotor_sim/{core,control}, and every
  source the plain build compiles (src/core, src/control, the offline runner,
  the Python module's glue in src/python, their gtests), is preprocessed
  again with its compile command (g++ -E -H) and fails if any header it
  reaches belongs to a ROS package. Debian installs ROS headers in
  /usr/include, so the build alone would not notice.
  The message names the file that includes the ROS header.
- links: no library or program of the plain build links a ROS library,
  directly (readelf NEEDED) or through another library (ldd).

A file belongs to a ROS package when dpkg says a package built from a ROS
source package (ros-*, ros2-*, or a homepage on ros.org or github.com/ros)
installed it, or when it lies under /opt/ros.
- directions: a file of core includes only core, one of control only core
  and control, one of identification only core and identification.
Exits 1 if any check fails."""
import argparse
import glob
import json
import os
import re
import shlex
import subprocess
import sys
import xml.etree.ElementTree as ET
from concurrent.futures import ThreadPoolExecutor

REPO = os.path.realpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
LAYERS = ("core", "control", "identification")
JOBS = int(os.environ.get("QUADROTOR_SIM_JOBS", "2"))
ROS_HOMEPAGE = re.compile(r"(^|[/.])ros\.org(/|$)|//github\.com/ros2?/")
# Used only for a library ldd cannot find.
ROS_SONAME = re.compile(r"^lib(ros[a-z_]*|cpp_common|xmlrpcpp|tf2[a-z_]*|class_loader|nodeletlib|"
                        r"dynamic_reconfigure[a-z_]*|message_filters|image_transport|actionlib|"
                        r"topic_tools|console_bridge)\.so")


def ros_files():
    """Real path of each file of the installed ROS packages -> package."""
    owner = {}
    try:
        out = subprocess.run(["dpkg-query", "-W", "-f", "${binary:Package}\t${source:Package}\t${Homepage}\n"],
                             check=True, capture_output=True, text=True).stdout
    except (OSError, subprocess.CalledProcessError):
        print("check_layers: no dpkg here; only files under /opt/ros count as ROS", file=sys.stderr)
        return owner
    for line in out.splitlines():
        package, source, homepage = (line.split("\t") + ["", ""])[:3]
        if not (source.startswith(("ros-", "ros2-")) or ROS_HOMEPAGE.search(homepage)):
            continue
        name = package.split(":")[0]
        lists = [p for p in ("/var/lib/dpkg/info/%s.list" % package, "/var/lib/dpkg/info/%s.list" % name)
                 if os.path.exists(p)]
        if lists:
            paths = open(lists[0], encoding="utf-8", errors="replace").read().splitlines()
        else:
            paths = subprocess.run(["dpkg-query", "-L", package], capture_output=True, text=True).stdout.splitlines()
        for path in paths:
            if path.startswith("/") and not os.path.isdir(path):
                owner[os.path.realpath(path)] = name
    return owner


class Ros:
    def __init__(self):
        self.owner = ros_files()

    def package(self, path):
        """The ROS package a file comes from, or None."""
        real = os.path.realpath(path)
        if real in self.owner:
            return self.owner[real]
        if "/opt/ros/" in real + "/":
            return "/opt/ros"
        return None


def shown(path):
    real = os.path.realpath(path)
    return os.path.relpath(real, REPO) if real.startswith(REPO + os.sep) else real


def preprocess_command(entry, source=None, as_header=False):
    """The compile command of a compile_commands.json entry, turned into
    one that only preprocesses (source, or the entry's own file) and prints
    each header it opens (-H)."""
    args = entry["arguments"] if "arguments" in entry else shlex.split(entry["command"])
    own = os.path.realpath(os.path.join(entry["directory"], entry["file"]))
    kept, skip = [], False
    for arg in args:
        if skip:
            skip = False
            continue
        if arg in ("-o", "-MF", "-MT", "-MQ"):
            skip = True
            continue
        if arg in ("-c", "-MD", "-MMD") or os.path.realpath(os.path.join(entry["directory"], arg)) == own:
            continue
        kept.append(arg)
    kept += ["-E", "-H", "-o", os.devnull]
    # A header through a one-line source: as the main file, #pragma once warns.
    kept += ["-x", "c++", "-"] if as_header else [source or own]
    return kept, ('#include "%s"\n' % source) if as_header else None


def includes_of(unit):
    """The preprocessor's exit code, its messages and (depth, path) of each
    header it opens, in order."""
    path, (cmd, stdin), directory = unit
    run = subprocess.run(cmd, cwd=directory, input=stdin, capture_output=True, text=True)
    found, messages = [], []
    for line in run.stderr.splitlines():
        m = re.match(r"^(\.+) (\S.*)$", line)
        if m:
            found.append((len(m.group(1)), m.group(2)))
        elif not (line.startswith("Multiple include guards") or (line.startswith("/") and ": " not in line)):
            messages.append(line)
    return run.returncode, "\n".join(messages), found


def check_includes(build_dir, ros):
    """Problems (strings): ROS headers reached from the repository's files."""
    with open(os.path.join(build_dir, "compile_commands.json")) as f:
        entries = json.load(f)
    if not entries:
        return ["compile_commands.json of %s lists no source" % build_dir]
    units = []  # (file, command, directory)
    for entry in entries:
        units.append((entry["file"], preprocess_command(entry), entry["directory"]))
    # Headers, also the ones no source includes, with the flags of a control
    # source (control sees everything the core does).
    flags_of = next((e for e in entries if "/src/control/" in e["file"]), entries[0])
    for layer in LAYERS:
        for header in sorted(glob.glob(os.path.join(REPO, "include", "quadrotor_sim", layer, "**", "*.h*"),
                                       recursive=True)):
            units.append((header, preprocess_command(flags_of, header, as_header=True), flags_of["directory"]))
    problems, seen = [], set()
    with ThreadPoolExecutor(max_workers=JOBS) as pool:
        outcomes = list(pool.map(includes_of, units))
    for (path, _, _), (rc, err, found) in zip(units, outcomes):
        if rc != 0:
            problems.append("%s: the preprocessor failed:\n%s" % (shown(path), err.strip()[-2000:]))
            continue
        # chain[d]: the file the header at depth d + 1 is included from (a
        # header unit's own file comes at depth 1, included from itself).
        chain = [path]
        for depth, header in found:
            del chain[depth:]
            includer = chain[-1]
            chain.append(header)
            package = ros.package(header)
            if package is None or ros.package(includer) is not None:
                continue  # not ROS, or a ROS header's own include
            key = (os.path.realpath(includer), os.path.realpath(header))
            if key in seen:
                continue
            seen.add(key)
            route = []
            for p in chain[:-1]:
                if not route or route[-1] != shown(p):
                    route.append(shown(p))
            via = "" if len(route) == 1 else " (reached from %s)" % " -> ".join(route)
            problems.append("%s includes the ROS header %s (package %s)%s" %
                            (shown(includer), os.path.realpath(header), package, via))
    return problems


def binaries(build_dir):
    for root, dirs, files in os.walk(build_dir):
        dirs[:] = [d for d in dirs if d != "CMakeFiles"]
        for name in sorted(files):
            path = os.path.join(root, name)
            if name.endswith(".o") or os.path.islink(path) or not os.access(path, os.R_OK):
                continue
            with open(path, "rb") as f:
                if f.read(4) == b"\x7fELF":
                    yield path


def check_links(build_dir, ros):
    """Problems (strings): ROS libraries linked by the plain build's binaries."""
    problems, count = [], 0
    for path in binaries(build_dir):
        count += 1
        name = os.path.relpath(path, build_dir)
        dynamic = subprocess.run(["readelf", "-d", path], capture_output=True, text=True).stdout
        needed = set(re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", dynamic))
        ldd = subprocess.run(["ldd", path], capture_output=True, text=True).stdout
        direct, through = [], []
        for soname, target in re.findall(r"^\s*(\S+) => (\S+)", ldd, re.M):
            if target == "not":
                found = "%s (not found)" % soname if ROS_SONAME.match(soname) else None
            else:
                package = ros.package(target)
                found = "%s (package %s)" % (os.path.realpath(target), package) if package else None
            if found:
                (direct if soname in needed else through).append(found)
        if direct:
            problems.append("%s links the ROS library %s%s" % (
                name, ", ".join(direct),
                "; through it %d more" % len(through) if through else ""))
        elif through:
            problems.append("%s links, through another library, the ROS library %s" % (name, ", ".join(through)))
    if count == 0:
        problems.append("no library or program found in %s" % build_dir)
    return problems


# Each layer may include only the layers below it (quadrotor_sim/<layer>/...).
BELOW = {"core": {"core"}, "control": {"core", "control"}, "identification": {"core", "identification"}}
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]quadrotor_sim/([a-z_]+)/', re.M)


def check_directions():
    """Problems (strings): a file of a layer that includes a layer above it."""
    problems, count = [], 0
    for layer, allowed in sorted(BELOW.items()):
        for top in (os.path.join(REPO, "include", "quadrotor_sim", layer), os.path.join(REPO, "src", layer)):
            for path in sorted(glob.glob(os.path.join(top, "**", "*.[ch]*"), recursive=True)):
                count += 1
                with open(path, encoding="utf-8") as f:
                    text = f.read()
                for included in INCLUDE.findall(text):
                    if included not in allowed:
                        problems.append("%s (layer %s) includes quadrotor_sim/%s/, a layer above it" %
                                        (shown(path), layer, included))
    if count == 0:
        problems.append("no file of core, control or identification found")
    return problems


def write_junit(path, results):
    suite = ET.Element("testsuite", name="layers", tests=str(len(results)),
                       failures=str(sum(1 for _, p in results if p)))
    for name, problems in results:
        case = ET.SubElement(suite, "testcase", classname="layers", name=name)
        if problems:
            failure = ET.SubElement(case, "failure", message=problems[0])
            failure.text = "\n".join(problems)
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    ET.ElementTree(suite).write(path, encoding="utf-8", xml_declaration=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("build_dir", help="a build folder of cmake/libraries, built")
    parser.add_argument("--junit", help="write the results here as JUnit XML")
    args = parser.parse_args()
    ros = Ros()
    results = [("core_and_control_include_no_ros_header", check_includes(args.build_dir, ros)),
               ("plain_build_links_no_ros_library", check_links(args.build_dir, ros)),
               ("layers_include_only_layers_below", check_directions())]
    for name, problems in results:
        print("check_layers: %s: %s" % (name, "FAILED" if problems else "ok"))
        for line in problems:
            print("  " + line)
    if args.junit:
        write_junit(args.junit, results)
    return 1 if any(p for _, p in results) else 0


if __name__ == "__main__":
    sys.exit(main())
