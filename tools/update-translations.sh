#!/usr/bin/env bash
# Brings translations/*.ts up to date with the sources: writes translations/core_strings.cpp
# (the texts of core, from tools/core_strings.cpp) and runs lupdate over ui/, app/ and it.
# New texts arrive as type="unfinished" (the test translations_complete fails until each
# has its translation); texts no longer in the sources are dropped.
#
# Usage: tools/update-translations.sh [BUILD_DIR]   (default build/default, configured)
# Then translate the new entries: Qt Linguist (linguist translations/fpilab_hu.ts), or by
# hand in the .ts (fill <translation> and remove type="unfinished").
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/default}
lupdate=${LUPDATE:-/usr/lib/qt6/bin/lupdate}
[ -x "$lupdate" ] || lupdate=$(command -v lupdate6 || command -v lupdate)

cmake --build "$build" --target fpi_core_strings
"$build/ui/fpi_core_strings" "$root/translations/core_strings.cpp"
# No line numbers in the .ts, so that edits elsewhere in a file do not change it.
"$lupdate" -silent -locations none -no-obsolete "$root/ui" "$root/app" "$root/translations/core_strings.cpp" \
  -ts "$root"/translations/fpilab_*.ts 2> >(grep -v 'Qualifying with unknown namespace/class' >&2)
