#!/usr/bin/env bash
# The tree's C++ formatting (.clang-format: Google style, 100 columns) and line length, checked
# on the files changed since BASE (a commit; default: every tracked file, the tree being formatted
# once). Prints each offending file or line and fails; `clang-format -i FILE` fixes the former.
#   scripts/check-format.sh [BASE]
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -gt 0 ]; then
  mapfile -t files < <(git diff --name-only --diff-filter=d "$1" -- '*.cpp' '*.h')
else
  mapfile -t files < <(git ls-files '*.cpp' '*.h')
fi
status=0
for file in "${files[@]}"; do
  [ -f "$file" ] || continue
  if ! clang-format --dry-run -Werror "$file" 2>/dev/null; then
    echo "not formatted: $file (clang-format -i $file)"
    status=1
  fi
  # Columns are characters, not bytes (comments hold a few non-ASCII letters).
  if LC_ALL=C.UTF-8 grep -nP '^.{101,}$' "$file" | sed "s#^#over 100 columns: $file:#"; then
    status=1
  fi
done
echo "format: ${#files[@]} files checked"
exit $status
