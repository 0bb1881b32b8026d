#!/usr/bin/env bash
# The C++ sources follow .clang-format (CTest clang_format). Fix with:
#   git ls-files '*.cpp' '*.h' | xargs clang-format -i
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.cpp' '*.h')
bad=()
for f in "${files[@]}"; do
  clang-format --dry-run --Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
if ((${#bad[@]})); then
  echo "clang-format: ${#bad[@]} of ${#files[@]} files differ from .clang-format:"
  printf '  %s\n' "${bad[@]}"
  echo "fix: git ls-files '*.cpp' '*.h' | xargs clang-format -i"
  exit 1
fi
echo "clang-format: all ${#files[@]} C++ files follow .clang-format"
