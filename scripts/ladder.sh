#!/usr/bin/env bash
# The benchmark ladder: k x k grids with about 10% obstacles, 2 to 6 robots,
# several task kinds. Prints a TSV table: grid, robots, task, status,
# objective, product states, time (ms), peak memory (MiB).
#
# usage: scripts/ladder.sh [TIME-LIMIT-SECONDS] [SIZES] [ROBOTS] [KINDS]
#   e.g. scripts/ladder.sh 60 "4 6 9" "2 3 4" "reach-avoid surveil3"
set -euo pipefail
cd "$(dirname "$0")/.."
limit=${1:-60}
sizes=${2:-"4 6 9 12 16 20"}
teams=${3:-"2 3 4 5 6"}
kinds=${4:-"reach-avoid sequence surveil2 surveil3 surveil4 paper"}
cargo build --release -q -p ltlteam
bin=target/release/ltlteam
tmp=$(mktemp -d)
printf 'grid\trobots\ttask\tstatus\tobjective\tproduct_states\ttime_ms\tpeak_mib\n'
for k in $sizes; do
  for n in $teams; do
    for kind in $kinds; do
      m="$tmp/g${k}_${n}_${kind}.yaml"
      python3 scripts/grid_mission.py "$k" "$n" "$kind" > "$m"
      out="$tmp/out.json"
      /usr/bin/time -f '%M' -o "$tmp/mem" "$bin" plan "$m" --json --quiet --time-limit "$limit" > "$out" 2>/dev/null || true
      peak=$(tail -n 1 "$tmp/mem")
      python3 - "$out" "$k" "$n" "$kind" "$peak" <<'PY'
import json, sys
path, k, n, kind, peak = sys.argv[1:]
try:
    v = json.load(open(path))
except Exception:
    print(f"{k}x{k}\t{n}\t{kind}\terror\t\t\t\t")
    sys.exit()
obj = v.get("cost", {}).get("objective", "")
s = v.get("stats", {})
mib = int(peak) // 1024 if peak.isdigit() else ""
print(f"{k}x{k}\t{n}\t{kind}\t{v['status']}\t{obj}\t{s.get('product_states','')}\t{s.get('time_ms','')}\t{mib}")
PY
    done
  done
done
rm -rf "$tmp"
