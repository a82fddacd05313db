#!/usr/bin/env python3
"""Fails on a broken relative link or anchor in the Markdown documentation.

    check_doc_links.py [ROOT] [--self-test]

Checks README.md, docs/*.md, tests/README.md and networks/README.md under ROOT (default: the repository):
every link and image `[text](target)` that is not a URL must name a file that exists, and its `#anchor`
(or a bare `#anchor` within the page) a heading of that Markdown file, slugged as GitHub does. Links in
code (fenced blocks, `inline`) are not links. Prints one line per broken link (`file:line: target: why`)
and exits 1 if there is one, 0 otherwise; 2 on bad usage. --self-test checks the checker on made-up
pages in a temporary directory: a good page passes, each kind of break is reported.
"""
import pathlib
import re
import sys
import tempfile

PAGES = ["README.md", "docs/*.md", "tests/README.md", "networks/README.md"]
# Pages another change generates (issue 27 point 2 writes the scenario keys from the schema); a link to
# one is checked once the file exists.
GENERATED = {"docs/scenario-keys.md"}

LINK = re.compile(r"!?\[(?:[^\]\\]|\\.)*\]\(([^()\s]+)(?:\s+\"[^\"]*\")?\)")
FENCE = re.compile(r"^\s*(```|~~~)")
INLINE_CODE = re.compile(r"`[^`]*`")


def prose_lines(text):
    """(line number, line) outside fenced code blocks."""
    fenced = False
    for number, line in enumerate(text.split("\n"), 1):
        if FENCE.match(line):
            fenced = not fenced
            continue
        if not fenced:
            yield number, line


def slug(heading):
    """GitHub's anchor for a heading: lower case, punctuation dropped, spaces to hyphens."""
    text = re.sub(r"<[^>]+>", "", heading)
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)  # a link in a heading keeps its text
    text = text.strip().lower()
    text = "".join(c for c in text if c.isalnum() or c in " -_")
    return text.replace(" ", "-")


def anchors(path):
    """Every anchor of a Markdown file's headings, with GitHub's -1, -2 for repeats."""
    seen = {}
    result = set()
    for _, line in prose_lines(path.read_text(encoding="utf-8")):
        m = re.match(r"^(#{1,6})\s+(.*?)\s*#*\s*$", line)
        if not m:
            continue
        base = slug(m.group(2))
        n = seen.get(base, 0)
        seen[base] = n + 1
        result.add(base if n == 0 else f"{base}-{n}")
    return result


def check(root):
    root = root.resolve()
    files = sorted({p for pattern in PAGES for p in root.glob(pattern)})
    problems = []
    cache = {}
    for page in files:
        for number, line in prose_lines(page.read_text(encoding="utf-8")):
            for m in LINK.finditer(INLINE_CODE.sub("", line)):
                target = m.group(1)
                if re.match(r"^[a-z][a-z0-9+.-]*:", target):  # http:, https:, mailto:
                    continue
                where = f"{page.relative_to(root)}:{number}: {target}"
                path_part, _, anchor = target.partition("#")
                dest = (page.parent / path_part).resolve() if path_part else page
                relative = dest.relative_to(root).as_posix() if dest.is_relative_to(root) else None
                if not dest.exists():
                    if relative not in GENERATED:
                        problems.append(f"{where}: no such file")
                    continue
                if anchor:
                    if dest.suffix != ".md" or dest.is_dir():
                        problems.append(f"{where}: an anchor into a file that is not Markdown")
                        continue
                    if dest not in cache:
                        cache[dest] = anchors(dest)
                    if anchor not in cache[dest]:
                        problems.append(f"{where}: no heading with the anchor '#{anchor}' in "
                                        f"{dest.relative_to(root).as_posix()}")
    return files, problems


def self_test():
    with tempfile.TemporaryDirectory() as tmp:
        root = pathlib.Path(tmp)
        (root / "docs").mkdir()
        (root / "docs" / "a.png").write_bytes(b"")
        (root / "docs" / "page.md").write_text(
            "# A page\n\n## Why `tune` herds, and what it does\n\n## Twice\n\n## Twice\n\n"
            "```\n# not a heading\n[not a link](nowhere.md)\n```\n")
        good = ("# Top\n\n[p](docs/page.md) [h](docs/page.md#why-tune-herds-and-what-it-does) "
                "[t](docs/page.md#twice-1) ![i](docs/a.png) [self](#top) [web](https://example.org/x#y) "
                "`[code](missing.md)`\n")
        (root / "README.md").write_text(good)
        _, problems = check(root)
        if problems:
            print("self-test: a good page was refused:", *problems, sep="\n  ")
            return 1
        bad = {"[x](docs/missing.md)": "no such file",
               "[x](docs/page.md#nope)": "no heading with the anchor '#nope'",
               "[x](docs/page.md#twice-2)": "no heading with the anchor '#twice-2'",
               "[x](#elsewhere)": "no heading with the anchor '#elsewhere'",
               "![x](docs/b.png)": "no such file",
               "[x](docs/a.png#frag)": "not Markdown"}
        for link, why in bad.items():
            (root / "README.md").write_text(good + link + "\n")
            _, problems = check(root)
            if len(problems) != 1 or why not in problems[0] or not problems[0].startswith("README.md:4: "):
                print(f"self-test: {link}: expected one problem '{why}' on README.md:4, got {problems}")
                return 1
    print(f"self-test: a good page passes, {len(bad)} kinds of broken link are reported")
    return 0


def main(argv):
    args = [a for a in argv if a != "--self-test"]
    if len(args) > 1 or any(a.startswith("-") for a in args):
        print("usage: check_doc_links.py [ROOT] [--self-test]", file=sys.stderr)
        return 2
    if "--self-test" in argv and self_test() != 0:
        return 1
    root = pathlib.Path(args[0]) if args else pathlib.Path(__file__).resolve().parent.parent
    files, problems = check(root)
    for p in problems:
        print(p)
    print(f"{len(files)} pages, {len(problems)} broken link(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
