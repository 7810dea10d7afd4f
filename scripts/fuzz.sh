#!/usr/bin/env bash
# Runs each libFuzzer target of fuzz/ for a bounded time (make fuzz) and prints one line per
# target: seconds, executions, corpus entries, and the crash/timeout/OOM inputs it wrote.
# The working corpus lives in FUZZ_WS/run/TARGET/corpus, seeded from fuzz/corpus/TARGET, so
# the repository's seed corpus stays small. Exits non-zero when any target found something.
set -uo pipefail
fuzz_ws=${1:?usage: fuzz.sh FUZZ_WS SECONDS TARGET...}
seconds=${2:?usage: fuzz.sh FUZZ_WS SECONDS TARGET...}
shift 2
repo=$(cd "$(dirname "$0")/.." && pwd)
found=0
printf '%-22s %7s %12s %8s  %s\n' target seconds executions corpus findings
for target in "$@"; do
  run="$fuzz_ws/run/$target"
  mkdir -p "$run/corpus" "$run/artifacts"
  cp -n "$repo/fuzz/corpus/$target/"* "$run/corpus/" 2>/dev/null || true
  dict=()
  [ -f "$repo/fuzz/dict/$target.dict" ] && dict=("-dict=$repo/fuzz/dict/$target.dict")
  before=$(ls "$run/artifacts" | wc -l)
  # -timeout: a slow unit is a finding (inputs must be refused quickly, not ground through).
  (cd "$run" && "$fuzz_ws/build/$target" -max_total_time="$seconds" -timeout=60 \
    -rss_limit_mb=4096 -print_final_stats=1 -artifact_prefix=artifacts/ "${dict[@]}" corpus \
    > "$run/fuzz.log" 2>&1)
  rc=$?
  execs=$(grep -E '^stat::number_of_executed_units:' "$run/fuzz.log" | awk '{print $2}')
  corpus=$(ls "$run/corpus" | wc -l)
  new=$(ls -t "$run/artifacts" | head -n $(($(ls "$run/artifacts" | wc -l) - before)))
  if [ "$rc" -ne 0 ] || [ -n "$new" ]; then
    found=1
    summary=$(grep -m1 -E '^SUMMARY|ERROR: libFuzzer' "$run/fuzz.log")
    printf '%-22s %7s %12s %8s  %s\n' "$target" "$seconds" "${execs:-?}" "$corpus" \
      "rc $rc: $summary ${new:+($run/artifacts/$new)}"
  else
    printf '%-22s %7s %12s %8s  %s\n' "$target" "$seconds" "${execs:-?}" "$corpus" none
  fi
done
exit "$found"
