#!/usr/bin/python3
"""Lists every test file that a source or document cites and that does not exist.

    scripts/cited_tests.py [DIR...]   (default: core dem nlde stats validation cli python docs)

Headers cite the tests that check their claims ("tested in tests/dem/collision_test.cpp"); a
cited file that was renamed or never written leaves the reader with a claim nobody checks
(docs/architecture.md). Tests are named after the source they test where there is one, and
after the behaviour where it spans several sources (whole_run_test, collision_test). Exits 1 if
a citation names a missing file."""
import re
import sys
from pathlib import Path

CITED = re.compile(r'tests/[A-Za-z0-9_/]+_test\.(?:cpp|sh|py)')
SUFFIXES = {".cpp", ".hpp", ".md", ".py", ".sh", ".txt", ".cmake"}


def main(argv):
    dirs = argv[1:] or ["core", "dem", "nlde", "stats", "validation", "cli", "python", "docs"]
    root = Path(__file__).resolve().parent.parent
    missing = []
    cited = 0
    for d in dirs:
        for path in sorted((root / d).rglob("*")):
            if path.suffix not in SUFFIXES or not path.is_file():
                continue
            for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
                for name in CITED.findall(line):
                    cited += 1
                    if not (root / name).is_file():
                        missing.append(f"{path.relative_to(root)}:{number}: cites {name}, "
                                       "which does not exist")
    for m in missing:
        print(m)
    print(f"cited_tests: {cited} citations, {len(missing)} of missing files")
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
