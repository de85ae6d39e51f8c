#!/usr/bin/env bash
# Runs the batch fuzz target for SECONDS (default 30) from the committed seeds, with the JSON
# dictionary; new inputs go to a scratch corpus, findings to fuzz/findings/.
#
#   fuzz/run.sh BUILD-FUZZ/fuzz/fuzz_batch [SECONDS] [extra libFuzzer flags...]
#
# A longer campaign (docs/otg.md, "Fuzzing"): fuzz/run.sh build-fuzz/fuzz/fuzz_batch 3600 -jobs=2
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
target=$1
seconds=${2:-30}
shift $(($# < 2 ? $# : 2))
work=${FUZZ_CORPUS:-$(mktemp -d)}
mkdir -p "$work" "$here/findings"
log=$(mktemp)
if ! "$target" -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
  -dict="$here/batch.dict" -artifact_prefix="$here/findings/" -print_final_stats=1 "$@" \
  "$work" "$here/corpus" >"$log" 2>&1; then
  tail -n 80 "$log"
  echo "fuzz: FINDING, input saved in fuzz/findings/ (replay: $target fuzz/findings/<file>)"
  exit 1
fi
grep -E '^(Done|stat::)' "$log" || true
echo "fuzz: no finding in $seconds s"
