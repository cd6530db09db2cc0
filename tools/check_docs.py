#!/usr/bin/python3
"""Checks that README.md and docs/*.md name only what exists (issue 48 point 4): every relative link's
file, every repository path in backticks, and in every `waymark SUB ...` command line of a code block the
subcommand and each --option it uses (read from `waymark SUB --help`). Prints each miss with its file and
line; exits 1 when there is one.
Usage: check_docs.py SOURCE_DIR WAYMARK_BINARY"""
import os
import re
import subprocess
import sys

root, waymark = sys.argv[1], sys.argv[2]
docs = [os.path.join(root, "README.md")] + sorted(
    os.path.join(root, "docs", f) for f in os.listdir(os.path.join(root, "docs")) if f.endswith(".md"))
top = ("core/", "ui/", "app/", "tests/", "docs/", "packaging/", "projects/", "tools/", "cmake/", ".ci/")
helps = {}
misses = []


def help_of(sub):
    if sub not in helps:
        r = subprocess.run([waymark, sub, "--help"], capture_output=True, text=True)
        helps[sub] = r.stdout if r.returncode == 0 else None
    return helps[sub]


for doc in docs:
    here = os.path.dirname(doc)
    rel = os.path.relpath(doc, root)
    in_code = False
    for n, line in enumerate(open(doc, encoding="utf-8"), 1):
        if line.startswith("```"):
            in_code = not in_code
            continue
        code = in_code or line.startswith("    ")
        for target in re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", line):
            if "://" in target or target.startswith("mailto:"):
                continue
            if not os.path.exists(os.path.join(here, target)):
                misses.append(f"{rel}:{n}: link to {target}, which does not exist")
        for path in re.findall(r"`([^`\s]+)`", line):
            path = path.rstrip(".,:;")
            if not path.startswith(top) or any(c in path for c in "*{}<>$") or "STEM" in path or "..." in path:
                continue
            if not os.path.exists(os.path.join(root, path.split(":")[0])):
                misses.append(f"{rel}:{n}: `{path}` does not exist")
        if code:
            m = re.match(r"\s*(?:\$ )?waymark\s+([a-z][a-z0-9-]*)\b(.*)", line)
            if m and not m.group(1).endswith(".json"):
                sub, rest = m.group(1), m.group(2)
                text = help_of(sub)
                if text is None:
                    misses.append(f"{rel}:{n}: `waymark {sub}` is no subcommand")
                    continue
                for opt in re.findall(r"(?<![\w-])(--[a-z][a-z0-9-]*)", rest):
                    if not re.search(r"(?<![\w-])" + re.escape(opt) + r"(?![\w-])", text):
                        misses.append(f"{rel}:{n}: `waymark {sub}` has no option {opt}")
for m in misses:
    print(m)
print(f"{len(docs)} documents, {len(helps)} subcommands read, {len(misses)} misses")
sys.exit(1 if misses else 0)
