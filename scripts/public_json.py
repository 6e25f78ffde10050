#!/usr/bin/python3
"""Lists the public headers of a module that name a JSON type.

    scripts/public_json.py [MODULE...]   (default: dem)

dem's files are text to the rest of the project (dem/config_json.hpp); its JSON objects live in
dem/detail/, which is not installed (docs/architecture.md). A public header that includes
nlohmann/json.hpp or names nlohmann:: makes every consumer of the library depend on it again.
Exits 1 if any does."""
import re
import sys
from pathlib import Path

JSON = re.compile(r'nlohmann')


def main(argv):
    root = Path(__file__).resolve().parent.parent
    found = []
    for module in argv[1:] or ["dem"]:
        for header in sorted((root / module).rglob("*.hpp")):
            if "detail" in header.relative_to(root / module).parts:
                continue
            for number, line in enumerate(header.read_text().splitlines(), 1):
                code = line.split("//", 1)[0]
                if JSON.search(code):
                    found.append(f"{header.relative_to(root)}:{number}: {line.strip()}")
    for f in found:
        print(f)
    print(f"public_json: {len(found)} public header lines name a JSON type")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
