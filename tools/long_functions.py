#!/usr/bin/python3
"""The product's functions longer than a limit (issue 48 point 1: none over 80 lines without a comment saying why
it must be one). Reads the C++ of core/, ui/ and app/, strips comments and string literals, and takes every brace
block opened at namespace or class level after a parameter list as a function (lambdas and inner blocks count
towards the function that holds them). A function whose definition is preceded by a comment line holding
"one function:" is listed as justified and not counted.
Usage: long_functions.py [SOURCE_DIR] [--max N] [--quiet] [--check]
(prints the count last; exit 0, or with --check 1 when a function is over the limit without a reason)"""
import os
import re
import sys

args = [a for a in sys.argv[1:] if not a.startswith("--")]
root = args[0] if args else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
limit = int(sys.argv[sys.argv.index("--max") + 1]) if "--max" in sys.argv else 80
if "--max" in sys.argv:
    args = [a for a in args if a != str(limit)]
    root = args[0] if args else root
quiet = "--quiet" in sys.argv
check = "--check" in sys.argv
container = re.compile(r"^\s*(template\s*<[^{]*>\s*)?(namespace|class|struct|enum|union|extern)\b")


def strip(text):
    """The text with comments and string/char literals blanked, newlines kept (so line numbers stay)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == 'R' and text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + (m.group(1) if m else "") + '"', i)
            j = n if end < 0 else end + len(m.group(1) if m else "") + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + " " * (min(j, n) - i - 1) + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(path):
    raw = open(path, encoding="utf-8", errors="replace").read()
    lines = raw.split("\n")
    # Preprocessor lines are no part of any declaration.
    text = "\n".join(" " * len(t) if t.lstrip().startswith("#") else t for t in strip(raw).split("\n"))
    stack, header, line = [], [], 1  # stack of (kind, start line, name)
    found = []
    for c in text:
        if c == "\n":
            line += 1
            header.append(" ")
            continue
        if c == "{":
            h = "".join(header).strip()
            if stack and stack[-1][0] in ("fn", "other"):
                stack.append(("other", line, ""))
            elif container.match(h) or h.startswith("namespace"):
                stack.append(("ns", line, ""))
            elif "(" in h and not h.endswith("="):
                name = re.findall(r"([A-Za-z_~][\w:~<>,\s]*?)\s*\(", h)
                stack.append(("fn", line, name[0].split()[-1] if name else h[:40]))
            else:
                stack.append(("other", line, ""))
            header = []
        elif c == "}":
            if stack:
                kind, start, name = stack.pop()
                if kind == "fn":
                    above = lines[max(0, start - 6):start]
                    justified = any("one function:" in a for a in above)
                    found.append((start, line - start + 1, name, justified))
            header = []
        elif c == ";":
            header = []
        else:
            header.append(c)
    return found


long, justified = [], []
for top in ("core", "ui", "app"):
    for d, _, files in os.walk(os.path.join(root, top)):
        for f in sorted(files):
            if not f.endswith((".cpp", ".hpp", ".h", ".inl")):
                continue
            p = os.path.join(d, f)
            for start, length, name, ok in functions(p):
                if length > limit:
                    (justified if ok else long).append((length, os.path.relpath(p, root), start, name))
for length, p, start, name in sorted(long, reverse=True):
    if not quiet:
        print(f"{length:5d}  {p}:{start}  {name}")
for length, p, start, name in sorted(justified, reverse=True):
    if not quiet:
        print(f"{length:5d}  {p}:{start}  {name}  (justified)")
print(f"{len(long)} functions over {limit} lines ({len(justified)} more with a comment saying why)")
sys.exit(1 if check and long else 0)
