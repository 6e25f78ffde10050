#!/usr/bin/python3
"""Lists the longest function bodies in the C++ sources of the given folders.

    scripts/function_lengths.py [--top N] [--over L] DIR...   (default: dem nlde stats validation)

A function's length is the number of lines from its opening brace to its closing brace (lambdas
are part of the function they are written in). The scan strips comments and literals and tells a
function body from a namespace, class or initializer brace by the text before it; it is a
measuring tool for docs/architecture.md's limit, not a parser."""
import re
import sys
from pathlib import Path


def strip(text):
    """Comments, string and character literals replaced by spaces, newlines kept."""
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
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(" " * (min(j + 1, n) - i))
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


FUNCTION_END = re.compile(
    r"\)\s*(const|noexcept|override|final|mutable|->[^;{}]*|\[\[[^\]]*\]\]|\s)*$")


def functions(path):
    text = strip(path.read_text(errors="replace"))
    stack, results, head_start = [], [], 0
    line = 1
    for i, c in enumerate(text):
        if c == "\n":
            line += 1
        if c in ";{}":
            head = text[head_start:i]
            head_start = i + 1
        if c == "{":
            inside_function = any(kind == "f" for kind, _, _ in stack)
            kind = "o"
            if not inside_function:
                if re.search(r"\bnamespace\b", head) or head.strip().startswith("extern"):
                    kind = "n"
                elif re.search(r"\b(class|struct|union|enum)\b", head) and ")" not in head:
                    kind = "c"
                elif FUNCTION_END.search(head.rstrip()) or re.search(r"\)\s*:", head):
                    kind = "f"
            name = ""
            if kind == "f":
                m = re.search(r"([~\w:<>]+)\s*\([^()]*(\([^()]*\)[^()]*)*\)[^()]*$", head)
                name = m.group(1) if m else head.strip().split("(")[0][-40:]
            stack.append((kind, line, name))
        elif c == "}" and stack:
            kind, start, name = stack.pop()
            if kind == "f":
                results.append((line - start + 1, f"{path}:{start}", name))
    return results


def main(argv):
    top, over, dirs = 15, 0, []
    it = iter(argv)
    for a in it:
        if a == "--top":
            top = int(next(it))
        elif a == "--over":
            over = int(next(it))
        else:
            dirs.append(a)
    dirs = dirs or ["dem", "nlde", "stats", "validation"]
    found = []
    for d in dirs:
        for p in sorted(Path(d).rglob("*")):
            if p.suffix in (".cpp", ".hpp") and p.is_file():
                found += functions(p)
    found.sort(reverse=True)
    shown = [f for f in found if f[0] > over] if over else found[:top]
    for length, where, name in shown:
        print(f"{length:5d}  {where}  {name}")
    return 1 if over and shown else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
