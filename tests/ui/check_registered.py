#!/usr/bin/env python3
"""Every Qt Test function of tests/ui runs in CTest.

A Qt Test function runs in CTest only where tests/ui/CMakeLists.txt names it (each case is
a test of its own, fpi_add_qt_test_cases) or where the whole executable runs as one test.
A function written but not named there is never run by CI; this check names any such.
Functions left out on purpose are listed below with the reason.

Usage: check_registered.py TESTS_UI_DIR
"""
import re
import sys
from pathlib import Path

# Run by hand only, with the reason.
BY_HAND = {
    "reviewScreenshots": "writes screenshots for a person to look at (FPI_SCREENSHOT_DIR)",
    "screenshotOfTheMap": "writes the map's screenshot for a person to look at",
    "randomActionsKeepTheWindowWhole": "the monkey: CTest runs it as ui.monkey.seedN with its own seeds and bounds",
}
SPECIAL = {"initTestCase", "cleanupTestCase", "init", "cleanup"}


def slots_of(source: str):
    """The private slots of the test class: declarations `void name();`."""
    names = []
    for block in re.finditer(r"private slots:(.*?)(?:\n\s*(?:private|public|protected):|\n};)", source, re.S):
        for m in re.finditer(r"^\s*void\s+(\w+)\s*\(\s*\)\s*(?:;|\{)", block.group(1), re.M):
            name = m.group(1)
            if name in SPECIAL or name.endswith("_data"):
                continue
            names.append(name)
    return names


def main() -> int:
    here = Path(sys.argv[1])
    cmake = (here / "CMakeLists.txt").read_text()
    executables = {}  # source file -> executable
    for m in re.finditer(r"add_executable\((\w+)\s+([^)]*)\)", cmake):
        for src in m.group(2).split():
            executables[src] = m.group(1)
    missing = []
    checked = 0
    for path in sorted(here.glob("test_*.cpp")):
        source = path.read_text()
        if "QTEST_MAIN" not in source:
            continue
        stem = path.stem[len("test_"):]
        # Named with the file, or made in a loop over the files' stems (fpi_gui_<stem>_tests).
        exe = executables.get(path.name) or next(
            (e for e in (f"fpi_gui_{stem}_tests", f"fpi_{stem}_tests") if re.search(r"\b" + e + r"\b", cmake) or
             re.search(r"foreach\(exe IN ITEMS[^)]*\b" + stem + r"\b", cmake)), None)
        whole = exe is not None and re.search(r"COMMAND\s+" + re.escape(exe) + r"\s*\)", cmake) is not None
        names = slots_of(source)
        if not names:
            missing.append(f"{path.name}: no test functions found (is this check still reading it right?)")
        for name in names:
            checked += 1
            if whole or name in BY_HAND or re.search(r"\b" + re.escape(name) + r"\b", cmake):
                continue
            missing.append(f"{path.name}: {name} (executable {exe or '?'})")
    print(f"{checked} Qt Test functions in {here}")
    if missing:
        print("not run by CTest (name them in tests/ui/CMakeLists.txt, or say why in check_registered.py):")
        for m in missing:
            print("  " + m)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
