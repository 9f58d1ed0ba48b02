#!/usr/bin/env python3
"""Checks a Qt Linguist file: every message has a finished, non-empty translation and none
is vanished or obsolete.

  translations_check.py TS
  translations_check.py TS --lupdate LUPDATE --source-dir DIR --core-strings PROGRAM --work DIR

With --lupdate it first runs lupdate over ui/, app/ and translations/core_strings.cpp into a
copy of TS, so that a text of the sources without a translation (or a translation of a text
no longer there) fails too, and checks that translations/core_strings.cpp is what
fpi_core_strings writes from core's tables.
"""
import argparse
import pathlib
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET


def problems_of(ts):
    root = ET.parse(ts).getroot()
    count, problems = 0, []
    for context in root.iter("context"):
        name = context.findtext("name")
        for message in context.iter("message"):
            count += 1
            source = message.findtext("source")
            translation = message.find("translation")
            kind = translation.get("type") if translation is not None else "missing"
            if kind in ("unfinished", "vanished", "obsolete", "missing"):
                problems.append(f"{kind}: [{name}] {source}")
            elif not (translation.text or "").strip() and translation.find("numerusform") is None:
                problems.append(f"empty: [{name}] {source}")
    return count, problems


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("ts")
    parser.add_argument("--lupdate")
    parser.add_argument("--source-dir")
    parser.add_argument("--core-strings")
    parser.add_argument("--work")
    args = parser.parse_args()

    ts = pathlib.Path(args.ts)
    if args.lupdate:
        src = pathlib.Path(args.source_dir)
        work = pathlib.Path(args.work)
        shutil.rmtree(work, ignore_errors=True)
        work.mkdir(parents=True)
        generated = work / "core_strings.cpp"
        subprocess.run([args.core_strings, str(generated)], check=True)
        if generated.read_bytes() != (src / "translations" / "core_strings.cpp").read_bytes():
            sys.exit("translations/core_strings.cpp is not up to date with core's tables: run "
                     "tools/update-translations.sh and translate the new entries")
        copy = work / ts.name
        shutil.copy(ts, copy)
        subprocess.run([args.lupdate, "-silent", "-locations", "none", str(src / "ui"), str(src / "app"),
                        str(src / "translations" / "core_strings.cpp"), "-ts", str(copy)],
                       check=True, stderr=subprocess.DEVNULL)
        ts = copy

    count, problems = problems_of(ts)
    if count < 100:
        sys.exit(f"{ts}: only {count} messages; is it the translation of the sources?")
    if problems:
        what = ("is not up to date with the sources (run tools/update-translations.sh, then translate)"
                if args.lupdate else "lacks translations")
        sys.exit(f"{args.ts} {what}:\n  " + "\n  ".join(problems))
    print(f"{args.ts}: {count} messages, all translated")


if __name__ == "__main__":
    main()
