#!/usr/bin/env python3
"""The README's list of the keys an event may set is the key table's: the lines of
`fpisim --help` marked "events may set it", in their order, each key once with the kinds it
belongs to. Fails when they differ; --write puts the table's list into the README.

  readme_event_keys.py FPISIM README [--write]
"""
import re
import subprocess
import sys

START = "<!-- event-keys: generated from the key table (tests/docs/readme_event_keys.py) -->"
END = "<!-- /event-keys -->"


def table_list(fpisim):
    help_text = subprocess.run([fpisim, "--help", "--lang", "en"], check=True, capture_output=True,
                               text=True).stdout
    keys, kinds = [], {}
    for line in help_text.splitlines():
        m = re.match(r"^  (\S+)((?: \([^)]*\))*)(?: \[[^\]]*\])?: .*, events may set it$", line)
        if not m:
            continue
        key = m.group(1)
        if key not in kinds:
            keys.append(key)
            kinds[key] = []
        for kind in re.findall(r"\(([^)]*)\)", m.group(2)):
            kinds[key].append(kind)
    if len(keys) < 5:
        sys.exit(f"{fpisim} --help marks only {len(keys)} keys as settable by events")
    lines = []
    for key in keys:
        where = f" ({', '.join(kinds[key])})" if kinds[key] else ""
        lines.append(f"- `{key}`{where}")
    return "\n".join(lines)


def main():
    fpisim, readme = sys.argv[1], sys.argv[2]
    text = open(readme, encoding="utf-8").read()
    if START not in text or END not in text:
        sys.exit(f"{readme} has no {START} … {END} block")
    before, rest = text.split(START, 1)
    current, after = rest.split(END, 1)
    wanted = table_list(fpisim)
    if "--write" in sys.argv[3:]:
        open(readme, "w", encoding="utf-8").write(before + START + "\n" + wanted + "\n" + END + after)
        return
    if current.strip() != wanted:
        sys.exit(f"{readme}: the keys an event may set differ from the key table's:\n"
                 f"--- README\n{current.strip()}\n--- key table\n{wanted}")
    print(f"{readme}: {wanted.count(chr(10)) + 1} keys an event may set, as the key table has them")


if __name__ == "__main__":
    main()
