#!/usr/bin/env python3
"""Fails when an include in src/ breaks the block order of src/include_order.txt.

A file in src/<block>/ may include (#include "other/...") only headers of its own block and of blocks
listed above it; every directory of src/ must be listed. Prints one line per offending include
(file:line: what it includes, and why not) and exits 1; exits 0 when all is in order.
"""
import argparse
import pathlib
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
SOURCES = {".hpp", ".cpp", ".inc", ".h"}


def read_order(table: pathlib.Path) -> list[str]:
    blocks = []
    for line in table.read_text().splitlines():
        if line.strip() and not line.startswith("#"):
            blocks.append(line.split()[0])
    return blocks


def problems(src: pathlib.Path) -> list[str]:
    table = src / "include_order.txt"
    order = read_order(table)
    rank = {block: i for i, block in enumerate(order)}
    found = []
    for directory in sorted(p for p in src.iterdir() if p.is_dir()):
        if directory.name not in rank:
            found.append(f"{directory.relative_to(src.parent)}: block {directory.name} is not listed in {table.name}")
    for path in sorted(src.rglob("*")):
        if path.suffix not in SOURCES or not path.is_file():
            continue
        block = path.relative_to(src).parts[0]
        if block not in rank:
            continue  # reported above
        for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
            m = INCLUDE.match(line)
            if not m or "/" not in m.group(1):
                continue  # a file beside it, in its own block
            target = m.group(1).split("/")[0]
            where = f"{path.relative_to(src.parent)}:{number}"
            if target not in rank:
                found.append(f'{where}: includes "{m.group(1)}", but {target} is no block of {table.name}')
            elif rank[target] > rank[block]:
                found.append(f'{where}: {block} includes "{m.group(1)}", but {target} sits above {block} '
                             f"in {table.name} (a back-arrow)")
    return found


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("src", type=pathlib.Path, help="the source tree (src/)")
    args = parser.parse_args()
    found = problems(args.src)
    for p in found:
        print(p)
    if found:
        print(f"{len(found)} problem(s) with the block order")
        return 1
    print(f"includes in order: {', '.join(read_order(args.src / 'include_order.txt'))}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
