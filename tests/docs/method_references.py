#!/usr/bin/env python3
"""The project explains itself in docs/method.md: no text a user reads (the README, the help
pages, the window's and the command line's texts and their translations, the Python module's
documentation) and no source, test or comment points at a document that is not shipped, and
every "docs/method.md §N" cited is a section of docs/method.md.

  method_references.py SOURCE_DIR
"""
import pathlib
import re
import sys


def user_texts(src):
    """(path, text) of every file whose strings a user reads."""
    files = [src / "README.md", src / "translations" / "fpilab_hu.ts", src / "python" / "fpilab" / "__init__.py"]
    files += sorted((src / "resources").glob("*.html"))
    out = [(f, f.read_text(encoding="utf-8")) for f in files]
    # The sources, their comments included: a reader of the code is pointed at the shipped
    # account of the method too.
    for sub in ("app", "ui", "core", "tests", "tools", "python", "contrib"):
        for pattern in ("*.cpp", "*.h", "*.inc", "*.py", "*.sh", "CMakeLists.txt"):
            for f in sorted((src / sub).rglob(pattern)):
                if f.name != "method_references.py":
                    out.append((f, f.read_text(encoding="utf-8")))
    return out


def main():
    src = pathlib.Path(sys.argv[1])
    method = src / "docs" / "method.md"
    if not method.is_file():
        sys.exit("docs/method.md is missing")
    sections = set(re.findall(r"^#{2,3} (\d+(?:\.\d+)?)\.? ", method.read_text(encoding="utf-8"), re.M))
    problems = []
    for path, text in user_texts(src):
        rel = path.relative_to(src)
        for m in re.finditer(r"SPEC(?:\.md)?\s*§|SPEC\.md", text):
            problems.append(f"{rel}: cites '{m.group(0)}', which the project does not ship")
        for m in re.finditer(r"method\.md\)? §(\d+(?:\.\d+)?)", text):
            if m.group(1) not in sections:
                problems.append(f"{rel}: cites docs/method.md §{m.group(1)}, which has no such section")
    if len(sections) < 10:
        problems.append(f"docs/method.md has only the sections {sorted(sections)}")
    for p in problems:
        print(p)
    sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()
