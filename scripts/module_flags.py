#!/usr/bin/python3
"""Lists every string literal in the modules' sources that names a command-line flag.

    scripts/module_flags.py [DIR...]     (default: core dem nlde stats validation)

The modules name their options fields and cli/field_flags.hpp maps them to flags
(docs/architecture.md); a literal like "--resume" in a module is a slip. Exits 1 if any is found.
Comments are not looked at."""
import re
import sys
from pathlib import Path

FLAG = re.compile(r'--[a-z][a-z0-9-]*')


def literals(text):
    """(line, literal) of every string literal outside comments (raw strings included)."""
    found, i, n = [], 0, len(text)
    while i < n:
        if text.startswith("//", i):
            i = text.find("\n", i)
            i = n if i < 0 else i
        elif text.startswith("/*", i):
            i = text.find("*/", i + 2)
            i = n if i < 0 else i + 2
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end
            found.append((text.count("\n", 0, i) + 1, text[i:j]))
            i = j + (len(m.group(1)) + 2 if m else 1)
        elif text[i] == "'":
            j = i + 1
            while j < n and text[j] != "'":
                j += 2 if text[j] == "\\" else 1
            i = j + 1
        elif text[i] == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            found.append((text.count("\n", 0, i) + 1, text[i + 1:j]))
            i = j + 1
        else:
            i += 1
    return found


def main(dirs):
    dirs = dirs or ["core", "dem", "nlde", "stats", "validation"]
    bad = 0
    for d in dirs:
        for p in sorted(Path(d).rglob("*")):
            if p.suffix not in (".cpp", ".hpp") or not p.is_file():
                continue
            for line, literal in literals(p.read_text(errors="replace")):
                for flag in FLAG.findall(literal):
                    if literal.startswith("---"):
                        continue
                    print(f"{p}:{line}: {flag} in \"{literal[:60]}\"")
                    bad += 1
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
