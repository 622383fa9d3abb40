#!/usr/bin/env bash
# Renders every page of the clinician application with a demo clinic (patients, sessions run on
# the digital twin) to PNG, for the documentation and for review: DIR/<page>.png at 1440x900 plus
# the first-run and sign-in dialogs, in the light and the dark theme (DIR/dark/).
#   packaging/screenshots.sh [DIR] [genu binary]      (defaults: build/screenshots, build/app/genu)
# Under Xvfb when it is installed (real fonts and a window system, as a user sees it), else with
# Qt's offscreen platform.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-"$top/build/screenshots"}
genu=${2:-"$top/build/app/genu"}
if [ ! -x "$genu" ]; then
  echo "screenshots.sh: no $genu; build first (make build)" >&2
  exit 2
fi
mkdir -p "$out/dark"
render() {
  if command -v xvfb-run >/dev/null 2>&1; then
    xvfb-run --auto-servernum --server-args="-screen 0 1920x1080x24" "$genu" "$@"
  else
    QT_QPA_PLATFORM=offscreen "$genu" "$@"
  fi
}
render --screenshot "$out" --theme light
render --screenshot "$out/dark" --theme dark
echo "screenshots.sh: pages in $out and $out/dark" >&2
