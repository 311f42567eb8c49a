#!/usr/bin/env python3
"""Lists the longest C++ functions (and lambdas at namespace or class level) of the source tree.

longest_functions.py [--top N] [DIR...]: a brace-matching scan, good enough for this codebase's
style (a definition's opening brace ends its signature line); prints lines, file:line and name.
"""
import argparse
import pathlib
import re

SIGNATURE = re.compile(r"^(\s*)([^;{}()#/][^;{}]*\([^;{}]*\)[^;{}]*)\{\s*(//.*)?$")
NOT_FUNCTIONS = re.compile(r"^\s*(if|for|while|switch|catch|else|do|return|namespace|struct|class|enum|union)\b|=\s*\[|\]\s*\(|^\s*\}")


def functions(path):
    lines = path.read_text(errors="replace").splitlines()
    i = 0
    while i < len(lines):
        m = SIGNATURE.match(lines[i])
        if m and not NOT_FUNCTIONS.search(lines[i]) and len(m.group(1)) <= 2:
            depth, j = 0, i
            while j < len(lines):
                code = re.sub(r'"([^"\\]|\\.)*"|\'([^\'\\]|\\.)*\'|//.*', "", lines[j])
                depth += code.count("{") - code.count("}")
                if depth <= 0 and j > i or (depth == 0 and code.count("{")):
                    break
                j += 1
            name = re.sub(r"\s+", " ", m.group(2)).strip()[:90]
            yield j - i + 1, f"{path}:{i + 1}", name
            i = j + 1 if len(m.group(1)) == 0 else i + 1
        else:
            i += 1


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--top", type=int, default=10)
    ap.add_argument("dirs", nargs="*", default=["core", "render", "grasp", "viewer", "app"])
    a = ap.parse_args()
    found = []
    for d in a.dirs:
        for p in sorted(pathlib.Path(d).rglob("*")):
            if p.suffix in (".cc", ".h", ".cpp"):
                found += list(functions(p))
    for n, where, name in sorted(found, reverse=True)[: a.top]:
        print(f"{n:5d}  {where}  {name}")


if __name__ == "__main__":
    main()
