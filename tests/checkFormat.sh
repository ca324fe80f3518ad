#!/usr/bin/env bash
# The C++ sources are formatted as the checked-in .clang-format says: lists the files clang-format
# would change (and how, for the first) and fails; skipped (77) without clang-format.
#   tests/checkFormat.sh [SOURCE_DIR]          fix with: clang-format -i <the files listed>
set -uo pipefail
cd "${1:-$(dirname "$0")/..}" || exit 1
command -v clang-format > /dev/null || { echo "no clang-format (Debian: apt-get install clang-format)"; exit 77; }
if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
else
  mapfile -t files < <(find applications bench lib tests -name '*.cpp' -o -name '*.hpp' | sort)
fi
bad=()
for f in "${files[@]}"; do
  clang-format --dry-run -Werror "$f" > /dev/null 2>&1 || bad+=("$f")
done
if ((${#bad[@]})); then
  echo "${#bad[@]} of ${#files[@]} files are not formatted as .clang-format says:"
  printf '  %s\n' "${bad[@]}"
  clang-format "${bad[0]}" | diff "${bad[0]}" - | head -20
  exit 1
fi
echo "${#files[@]} files formatted as .clang-format says ($(clang-format --version))"
