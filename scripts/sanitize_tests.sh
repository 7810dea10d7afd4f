#!/usr/bin/env bash
# Runs the gtest binaries of a sanitizer build (make test-sanitize) one after the other and
# prints one line per binary and a final "N passed, N failed" line; exits non-zero when any
# binary failed (a failed test or an ASan/UBSan/LSan report: both end the process non-zero).
set -uo pipefail
bin_dir=${1:?usage: sanitize_tests.sh DEVEL/lib/tracked_planner LOG_DIR TEST...}
log_dir=${2:?usage: sanitize_tests.sh DEVEL/lib/tracked_planner LOG_DIR TEST...}
shift 2
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$log_dir"
# Children (the CLI under test_cli) inherit these. UBSan is built without recovery, so the
# first report aborts; LSan reports leaks at exit; suppressions cover third-party code only.
export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1:strict_init_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$here/sanitizers/lsan.supp:print_suppressions=0"
passed=0 failed=0
for test in "$@"; do
  log="$log_dir/$test.log"
  start=$(date +%s)
  if "$bin_dir/$test" > "$log" 2>&1; then
    result=ok
    passed=$((passed + 1))
  else
    result="FAILED (rc $?)"
    failed=$((failed + 1))
  fi
  tests=$(grep -E '^\[==========\] [0-9]+ tests? from' "$log" | tail -n 1 | awk '{print $2}')
  reports=$(grep -cE '^(==[0-9]+==ERROR|SUMMARY: (Address|Undefined|Leak)Sanitizer|.*runtime error:)' "$log")
  printf '%-22s %-14s %4s tests  %3s sanitizer reports  %5ss  %s\n' "$test" "$result" \
    "${tests:-?}" "$reports" "$(($(date +%s) - start))" "$log"
  [ "$result" = ok ] || grep -E 'runtime error:|ERROR: .*Sanitizer|^SUMMARY|\[  FAILED  \]' "$log" | head -n 20
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ] && [ "$passed" -gt 0 ]
