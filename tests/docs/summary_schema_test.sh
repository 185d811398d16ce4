#!/usr/bin/env bash
# ctest SummaryJsonSchema: runs tests/docs/validate_summaries.py with Debian's python3 (it needs
# python3-jsonschema). Exit 77 (skipped) without python3, except under CI=true, where that fails.
set -euo pipefail
py=/usr/bin/python3
if [ ! -x "$py" ]; then
  if [ "${CI:-}" = true ]; then echo "summary schema test: FAIL (required under CI=true): no $py"; exit 1; fi
  echo "summary schema test: SKIP: no $py (scripts/install-deps.sh installs python3-jsonschema)"
  exit 77
fi
exec "$py" "$(dirname "$0")/validate_summaries.py" "$@"
