#!/usr/bin/env bash
# steady-otg end to end: batch writes one JSON result line per input line (malformed and empty
# lines included, ids in order), through stdin/stdout and --input/--output alike; bench and plan
# run and print what they promise.
set -euo pipefail
otg=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

cat >"$tmp/in.jsonl" <<'EOF'
{"id": "a", "current_position": [0], "target_position": [1], "max_velocity": [1], "max_acceleration": [1], "max_jerk": [1]}

{"id": "b", "current_position": [0,
not json at all
{"id": "c", "interface": "velocity", "current_position": [0, 0], "target_velocity": [1, -1], "max_acceleration": [1, 2], "max_jerk": [3, 4]}
{"id": "d", "current_position": [0], "target_position": [1], "max_velocity": [1], "max_acceleration": [1], "max_jerk": [0]}
EOF

"$otg" batch <"$tmp/in.jsonl" >"$tmp/out1.jsonl"
"$otg" batch --input "$tmp/in.jsonl" --output "$tmp/out2.jsonl"
cmp "$tmp/out1.jsonl" "$tmp/out2.jsonl"
python3 - "$tmp/in.jsonl" "$tmp/out1.jsonl" <<'EOF'
import json, sys
inputs = open(sys.argv[1]).read().split("\n")[:-1]
outputs = open(sys.argv[2]).read().split("\n")[:-1]
assert len(inputs) == len(outputs), (len(inputs), len(outputs))
rows = [json.loads(line) for line in outputs]
assert [r["id"] for r in rows] == ["a", None, None, None, "c", "d"], [r["id"] for r in rows]
for r in rows[1:4]:
    assert r["result"] == "invalid_input" and r["message"], r
assert rows[5]["result"] not in ("ok", "invalid_input") and rows[5]["message"], rows[5]
print("batch: %d lines in, %d lines out" % (len(inputs), len(outputs)))
EOF

"$otg" bench --input "$tmp/in.jsonl" --repeat 3 | tee "$tmp/bench.txt"
grep -Eq '^median [0-9.e+]+ ns, p99 [0-9.e+]+ ns, worst [0-9.e+]+ ns per calculation$' "$tmp/bench.txt"
grep -Eq '^median of 1 blocks per problem: median [0-9.e+]+ ns, p99 [0-9.e+]+ ns, worst [0-9.e+]+ ns per calculation$' \
  "$tmp/bench.txt"
# 25 calculations per problem: two blocks (of 13 and 12).
"$otg" bench --input "$tmp/in.jsonl" --repeat 25 | tee "$tmp/bench25.txt"
grep -Eq '^problems 3 \(malformed 3, errors 1\), repeat 25$' "$tmp/bench25.txt"
grep -Eq '^median of 2 blocks per problem: median [0-9.e+]+ ns, p99 [0-9.e+]+ ns, worst [0-9.e+]+ ns per calculation$' \
  "$tmp/bench25.txt"

if ! "$otg" batch --input "$tmp/missing.jsonl" 2>/dev/null; then echo "batch: missing input refused"; else exit 1; fi
if "$otg" plan "$tmp/missing.json" 2>/dev/null; then exit 1; fi
echo '{"current_position": "x"}' >"$tmp/bad.json"
if "$otg" plan "$tmp/bad.json" 2>/dev/null; then exit 1; fi
echo "plan: bad input refused"

# plan: CSV columns time, then p, v, a per DOF, sampled every cycle up to the duration; a PNG.
cat >"$tmp/plan.json" <<'EOF2'
{"id": "plan-test", "current_position": [0, 1], "target_position": [1, 0],
 "max_velocity": [1, 1], "max_acceleration": [1, 1], "max_jerk": [1, 1]}
EOF2
"$otg" plan "$tmp/plan.json" --cycle 0.01 --csv "$tmp/plan.csv" --plot "$tmp/plan.png"
python3 - "$tmp/plan.csv" <<'EOF'
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
assert rows[0] == ["time", "p_0", "v_0", "a_0", "p_1", "v_1", "a_1"], rows[0]
t = [float(r[0]) for r in rows[1:]]
assert t[0] == 0.0 and abs(t[1] - 0.01) < 1e-15, t[:2]
last = [float(x) for x in rows[-1]]
# Rest to rest over 1 with unit limits lasts 4 * 0.5^(1/3) s (see batch_test.cpp).
assert abs(last[0] - 4 * 0.5 ** (1 / 3)) < 1e-9, last[0]
assert abs(last[1] - 1) < 1e-8 and abs(last[4]) < 1e-8, last
print("plan: %d samples, ends at %.6f s" % (len(rows) - 1, last[0]))
EOF
test -s "$tmp/plan.png"
echo "plan: figure written"
