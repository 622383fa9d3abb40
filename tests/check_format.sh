#!/usr/bin/env bash
# Fails when a C++ file is not as clang-format writes it with the root .clang-format, and names the
# files (the fix: clang-format -i FILE). Formatting differs between clang-format versions, so the
# test is registered only with the version the style was written for (tests/CMakeLists.txt).
set -u
root=${1:?usage: check_format.sh REPO_ROOT CLANG_FORMAT}
clang_format=${2:?usage: check_format.sh REPO_ROOT CLANG_FORMAT}
cd "$root" || exit 2
mapfile -d '' files < <(find app core hardware database ui tests \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \) -print0 | sort -z)
status=0
for f in "${files[@]}"; do
  if ! "$clang_format" --style=file --dry-run -Werror "$f" >/dev/null 2>&1; then
    echo "format: $f is not formatted (clang-format -i $f)"
    status=1
  fi
done
[ "$status" -eq 0 ] && echo "format: ${#files[@]} files as .clang-format says"
exit "$status"
