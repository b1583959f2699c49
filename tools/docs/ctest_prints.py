#!/usr/bin/env python3
"""Prints what tests printed, from `ctest -V` output on stdin, for a docs/ generated block:

    ctest --test-dir "$(dirname "$SPECULA")" -R NAME -V 2>&1 | python3 tools/docs/ctest_prints.py REGEX

Each line a test printed that matches REGEX is printed as "    Suite.Test: line" (indented: a
Markdown code block), in the order ctest ran them. Fails when no line matches or a test failed, so a
block never silently loses its figures.
"""
import re
import sys

if len(sys.argv) != 2:
    sys.exit(__doc__)
wanted = re.compile(sys.argv[1])
names = {}  # ctest's test number -> gtest name
printed = 0
failed = []
for line in sys.stdin:
    line = line.rstrip("\n")
    m = re.match(r"^(\d+): Test command: .*--gtest_filter=([^\" ]+)", line)
    if m:
        names[m.group(1)] = m.group(2)
        continue
    m = re.match(r"^\s*\d+/\d+ Test\s+#\d+: (\S+) \.+\*\*\*Failed", line)
    if m:
        failed.append(m.group(1))
    m = re.match(r"^(\d+): (.*)$", line)
    if m and wanted.search(m.group(2)):
        print(f"    {names.get(m.group(1), 'test ' + m.group(1))}: {m.group(2)}")
        printed += 1
if failed:
    sys.exit(f"ctest_prints.py: failed: {', '.join(failed)}")
if not printed:
    sys.exit(f"ctest_prints.py: no line matched {sys.argv[1]!r}")
