#!/usr/bin/env bash
# The oracle check: every case of ../shared/oracle/*.jsonl.gz through `steady-otg batch`, then
# ../shared/tools/verify_otg.py with its default tolerances; prints verify's summary lines per
# file and fails when any case fails.
#
#   oracle_check.sh --steady-otg BIN [--shared DIR] [--subset DIR] [--checker BIN] [FILE...]
#
# FILE: oracle files (default: every *.jsonl.gz of DIR/oracle). Without DIR/tools/verify_otg.py
# (a clone without ../shared), or with STEADY_ORACLE_SUBSET=1, the same-named files of the
# subset folder (tests/data/oracle-subset) are run instead, and checked by verify_otg.py when it
# is there, else by --checker (our own C++ checker, steady_otg_check); the script then says that
# the full check was skipped.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
steady_otg=""
shared="$here/../../../shared"
subset="$here/../data/oracle-subset"
checker=""
files=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --steady-otg) steady_otg=$2; shift 2 ;;
    --shared) shared=$2; shift 2 ;;
    --subset) subset=$2; shift 2 ;;
    --checker) checker=$2; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) files+=("$1"); shift ;;
  esac
done
[[ -x $steady_otg ]] || { echo "oracle_check: --steady-otg BIN is required" >&2; exit 2; }

verify="$shared/tools/verify_otg.py"
have_verify=0
[[ -f $verify && -d $shared/oracle ]] && have_verify=1
use_subset=0
if [[ $have_verify == 0 ]]; then
  use_subset=1
  why="$shared/tools/verify_otg.py not found"
elif [[ ${STEADY_ORACLE_SUBSET:-0} == 1 ]]; then
  use_subset=1
  why="STEADY_ORACLE_SUBSET=1"
fi

if [[ ${#files[@]} -eq 0 ]]; then
  if [[ $use_subset == 1 ]]; then files=("$subset"/*.jsonl.gz); else files=("$shared"/oracle/*.jsonl.gz); fi
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
status=0
checked=0
for file in "${files[@]}"; do
  name=$(basename "$file" .jsonl.gz)
  [[ $use_subset == 1 ]] && file="$subset/$name.jsonl.gz"
  if [[ ! -f $file ]]; then
    echo "$name: no such file $file"
    status=1
    continue
  fi
  zcat "$file" >"$tmp/$name.cases"
  "$steady_otg" batch --input "$tmp/$name.cases" --output "$tmp/$name.results"
  cases=$(wc -l <"$tmp/$name.cases")
  results=$(wc -l <"$tmp/$name.results")
  if [[ $cases != "$results" ]]; then
    echo "$name: $cases cases but $results result lines"
    status=1
  fi
  if [[ $have_verify == 1 ]]; then
    label="verify_otg.py"
    cmd=(python3 "$verify" "$tmp/$name.cases" "$tmp/$name.results")
  elif [[ -n $checker && -x $checker ]]; then
    label="steady_otg_check"
    cmd=("$checker" "$tmp/$name.cases" "$tmp/$name.results")
  else
    echo "$name: $cases cases solved, NOT CHECKED (neither verify_otg.py nor steady_otg_check)"
    continue
  fi
  set +e
  "${cmd[@]}" >"$tmp/$name.report" 2>&1
  rc=$?
  set -e
  # Failing cases first (verify prints up to 10), then the two summary lines.
  head -n -2 "$tmp/$name.report" | head -n 10
  tail -n 2 "$tmp/$name.report" | sed "s|^|$name ($label): |"
  [[ $rc == 0 ]] || status=1
  checked=$((checked + 1))
done

if [[ $use_subset == 1 ]]; then
  echo "FULL ORACLE CHECK SKIPPED ($why): ran the subset in $(cd "$subset" && pwd) instead;" \
    "$checked file(s) checked."
fi
exit $status
