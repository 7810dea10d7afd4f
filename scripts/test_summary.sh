#!/usr/bin/env bash
# Prints catkin_test_results' summary and a final "N passed, N failed" line; exits non-zero on
# any failure or when no test ran at all.
set -uo pipefail
results_dir=${1:?usage: test_summary.sh BUILD/test_results}
output=$(catkin_test_results --verbose "$results_dir" 2>&1)
status=$?
echo "$output" | grep -vE '^(Skipping|$)' | tail -n 40
summary=$(echo "$output" | grep -E '^Summary:' | tail -n 1)
read -r total errors failures skipped < <(echo "$summary" |
  sed -E 's/Summary: ([0-9]+) tests?, ([0-9]+) errors?, ([0-9]+) failures?, ([0-9]+) skipped.*/\1 \2 \3 \4/')
total=${total:-0} errors=${errors:-0} failures=${failures:-0} skipped=${skipped:-0}
failed=$((errors + failures))
passed=$((total - failed - skipped))
if [ "$skipped" -gt 0 ]; then
  echo "$passed passed, $failed failed, $skipped skipped"
else
  echo "$passed passed, $failed failed"
fi
if [ "$total" -eq 0 ]; then
  echo "no test ran" >&2
  exit 1
fi
[ "$status" -eq 0 ] && [ "$failed" -eq 0 ]
