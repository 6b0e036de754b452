#!/usr/bin/env python3
"""The manual holds together: every relative link of README.md, CHANGELOG.md
and docs/*.md reaches a file of the package, every #anchor a heading of the
file it points into (GitHub's slugs), and every folder docs/design.md's
layout names exists."""
import glob
import os
import re
import unittest

import rospkg
import rostest

REPO = rospkg.RosPack().get_path("quadrotor_sim")
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
HEADING = re.compile(r"^#{1,6}\s+(.*?)\s*#*\s*$", re.M)
CODE = re.compile(r"```.*?```", re.S)


def slug(heading):
    """GitHub's anchor of a heading: lower case, punctuation dropped, spaces to '-'."""
    text = re.sub(r"`|\*\*|\*", "", heading).strip().lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors(path):
    with open(path, encoding="utf-8") as f:
        text = CODE.sub("", f.read())
    seen, out = {}, set()
    for h in HEADING.findall(text):
        s = slug(h)
        n = seen.get(s, 0)
        out.add(s if n == 0 else "%s-%d" % (s, n))
        seen[s] = n + 1
    return out


def pages():
    return [os.path.join(REPO, "README.md"), os.path.join(REPO, "CHANGELOG.md")] + sorted(
        glob.glob(os.path.join(REPO, "docs", "*.md")))


class Docs(unittest.TestCase):
    def test_every_relative_link_and_anchor_resolves(self):
        broken = []
        for page in pages():
            with open(page, encoding="utf-8") as f:
                text = CODE.sub("", f.read())
            for target in LINK.findall(text):
                if re.match(r"^[a-z]+:", target):
                    continue  # http:, https:, mailto:
                path, _, anchor = target.partition("#")
                where = os.path.normpath(os.path.join(os.path.dirname(page), path)) if path else page
                name = "%s: %s" % (os.path.relpath(page, REPO), target)
                if not os.path.exists(where):
                    broken.append(name + " (no such file)")
                elif anchor and where.endswith(".md") and anchor not in anchors(where):
                    broken.append(name + " (no such heading)")
        self.assertEqual(broken, [])

    def test_the_layout_names_folders_that_exist(self):
        with open(os.path.join(REPO, "docs", "design.md"), encoding="utf-8") as f:
            layout = f.read().split("## Layout", 1)[1]
        folders = [p for p in re.findall(r"`([A-Za-z_./]+/)`", layout)]
        self.assertGreater(len(folders), 20)
        missing = [p for p in folders if not os.path.isdir(os.path.join(REPO, p))]
        self.assertEqual(missing, [])

    def test_the_slugs_are_githubs(self):
        self.assertEqual(slug("Rates on the step grid"), "rates-on-the-step-grid")
        self.assertEqual(slug("`World` and `Vehicle`: the runtime"), "world-and-vehicle-the-runtime")


if __name__ == "__main__":
    rostest.rosrun("quadrotor_sim", "docs", Docs)
