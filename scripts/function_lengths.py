#!/usr/bin/env python3
"""Lists the functions and lambdas of the package's headers with their line counts, longest first.

Usage: scripts/function_lengths.py [--over N] [header ...]
Without headers, every header under include/CGAL/Surface_mesh_cut_graph/ (internal/ and IO/ included).
A heuristic brace matcher, not a parser: comments and literals are blanked, then each `{` is classed by
the text before it (a `)` not after a control keyword makes a function, `](...)` a lambda).
"""
import argparse
import pathlib
import re
import sys

CONTROL = {"if", "for", "while", "switch", "catch", "do", "else", "return", "sizeof", "decltype",
           "static_assert", "alignof", "noexcept", "throw"}


def blank_comments_and_literals(text):
    out = []
    i, n = 0, len(text)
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
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + " " * (j - i - 1) + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def classify(before):
    """`before`: the text since the previous `;`, `{` or `}`. Returns (kind, name) or None."""
    s = before.rstrip()
    s = re.sub(r"\b(const|override|final|noexcept|mutable)\b\s*$", "", s).rstrip()
    s = re.sub(r"->\s*[\w:<>,\s&*]+$", "", s).rstrip()  # trailing return type
    if s.endswith("]") and re.search(r"(^|[=(,{\s])\[[^\[\]]*\]$", s):
        return ("lambda", "lambda")  # a lambda without a parameter list
    if not s.endswith(")"):
        return None
    depth, k = 0, len(s) - 1
    while k >= 0:  # find the matching `(`
        if s[k] == ")":
            depth += 1
        elif s[k] == "(":
            depth -= 1
            if depth == 0:
                break
        k -= 1
    head = s[:k].rstrip()
    if head.endswith("]"):
        return ("lambda", "lambda")
    m = re.search(r"([~\w:]+|operator\s*\S+)\s*$", head)
    if not m:
        return None
    name = m.group(1)
    if name.split("::")[-1] in CONTROL:
        return None
    return ("function", name)


def functions(path):
    text = blank_comments_and_literals(path.read_text())
    stack = []  # (kind, name, start_line)
    results = []
    line = 1
    last = 0
    for i, c in enumerate(text):
        if c == "\n":
            line += 1
        elif c == "{":
            before = text[last:i]
            # constructor initializer lists: `X(...) : a(b), c{d} {` -- drop the initializer list
            kind = classify(re.sub(r"\)\s*:[^;]*$", ")", before)) or classify(before)
            stack.append((kind, line))
            last = i + 1
        elif c == "}":
            if stack:
                kind, start = stack.pop()
                if kind:
                    results.append((line - start + 1, kind[0], kind[1], start))
            last = i + 1
        elif c == ";":
            last = i + 1
    return results


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--over", type=int, default=0, help="only functions longer than this")
    parser.add_argument("--longest", action="store_true", help="only the longest function per header")
    parser.add_argument("headers", nargs="*")
    args = parser.parse_args()
    root = pathlib.Path(__file__).resolve().parent.parent / "include/CGAL/Surface_mesh_cut_graph"
    headers = [pathlib.Path(h) for h in args.headers] or sorted(root.rglob("*.h"))
    for header in headers:
        found = sorted(functions(header), reverse=True)
        shown = found[:1] if args.longest else [f for f in found if f[0] > args.over]
        for length, kind, name, start in shown:
            print(f"{length:5d}  {kind:8s} {header.relative_to(root) if header.is_relative_to(root) else header}:{start}  {name}")


if __name__ == "__main__":
    sys.exit(main())
