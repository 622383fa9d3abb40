#!/usr/bin/env bash
# Fails when a layer includes something architecture.md does not allow it to use.
set -u
root=${1:?usage: check_layering.sh REPO_ROOT}
status=0
check() {  # check LAYER REGEX WHY
  local layer=$1 regex=$2 why=$3
  [ -d "$root/$layer" ] || return 0
  local hits
  hits=$(grep -rnE "#include *[<\"]($regex)" "$root/$layer" --include='*.hpp' --include='*.cpp' --include='*.in' || true)
  if [ -n "$hits" ]; then
    echo "layering: $layer/ may not include $why:"
    echo "$hits"
    status=1
  fi
}
check core 'Q[A-Za-z]+|spdlog|sqlite3|thread|mutex|fstream|iostream|hardware/|database/|ui/|app/' \
  'Qt, spdlog, SQLite, threads, I/O streams or upper layers'
check hardware 'Q[A-Za-z]+|database/|ui/|app/' 'Qt or upper layers'
check database 'QtWidgets|QWidget|Q[A-Za-z]*Chart|ui/|app/|hardware/' 'Widgets, charts, hardware or upper layers'
check ui 'database/|hardware/|app/' 'the database, hardware or app layers (only interfaces the app hands it)'
[ $status -eq 0 ] && echo "layering: every include respects the layers"
exit $status
