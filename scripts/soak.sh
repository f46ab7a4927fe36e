#!/usr/bin/env bash
# Soak: many explorations in a row, each checked. Run k (0, 1, ...) explores world k mod 4 of
# maze, fence, random, outdoor at seed SEED0 + k, in mode k mod 3 of collab, ugv, uav, with
# planner (k + k / 12) mod 2 of paper, nearest: every combination comes up once in 24 runs, and
# the first 6 runs already cover every world, mode and planner.
# Checks: the tool exits 0 (no crash, no error), 0 collisions, the run ends with one of the named
# reasons; every (RUNS / DETERMINISM)-th run is repeated and must give the same summary apart
# from its timing fields (planning_ms, decision_ms, observable_ms). Prints one line per run and a total; exits 1 on any
# failed check.
#
#   scripts/soak.sh [--runs 200] [--determinism 20] [--seed 1000] [--time-limit S] [--jobs N]
#                   [--bin build/coexplore] [--out out/soak]
set -euo pipefail
cd "$(dirname "$0")/.."
runs=200 determinism=20 seed0=1000 time_limit="" jobs=$(nproc) bin=build/coexplore out=out/soak
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs=$2; shift 2 ;;
    --determinism) determinism=$2; shift 2 ;;
    --seed) seed0=$2; shift 2 ;;
    --time-limit) time_limit=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) echo "soak: unknown option $1" >&2; exit 2 ;;
  esac
done
command -v jq > /dev/null || { echo "soak: needs jq (scripts/setup.sh installs it)" >&2; exit 2; }
[ -x "$bin" ] || { echo "soak: $bin: no such program (make build first)" >&2; exit 2; }
[ "$determinism" -le "$runs" ] || { echo "soak: --determinism must not exceed --runs" >&2; exit 2; }
worlds=(maze fence random outdoor) modes=(collab ugv uav) planners=(paper nearest)
rm -rf "$out" && mkdir -p "$out"
every=$(( determinism > 0 ? runs / determinism : runs + 1 ))

# One run: writes $out/K/ (and $out/K.again/ for a determinism check) and $out/K.result.
one() {
  local k=$1
  local world=${worlds[$((k % 4))]} mode=${modes[$((k % 3))]} planner=${planners[$(((k + k / 12) % 2))]}
  local seed=$((seed0 + k)) dir="$out/$k" args status=ok
  args=(run --env "$world" --seed "$seed" --mode "$mode" --planner "$planner" --config configs/paper.yaml)
  [ -n "$time_limit" ] && args+=(--time-limit "$time_limit")
  local t0=$SECONDS
  if ! "$bin" "${args[@]}" --out "$dir" > "$dir.stdout" 2> "$dir.stderr"; then
    status="FAIL exit $? ($(head -c 200 "$dir.stderr"))"
  else
    local collisions reason
    collisions=$(jq '.collisions' "$dir/summary.json")
    reason=$(jq -r '.end_reason' "$dir/summary.json")
    [ "$collisions" = 0 ] || status="FAIL $collisions collisions"
    case "$reason" in
      "stop_progress reached"|"explored"|"no frontier left"|"no frontier reachable by any vehicle"|"time limit") ;;
      *) status="FAIL end reason '$reason'" ;;
    esac
    if [ "$status" = ok ] && [ $((k % every)) -eq 0 ]; then
      if "$bin" "${args[@]}" --out "$dir.again" > /dev/null 2>&1 &&
         cmp -s <(jq -S 'del(.planning_ms, .decision_ms, .observable_ms)' "$dir/summary.json") <(jq -S 'del(.planning_ms, .decision_ms, .observable_ms)' "$dir.again/summary.json"); then
        status="ok, same summary twice"
      else
        status="FAIL not deterministic"
      fi
    fi
    status="$status; $reason, progress $(jq '.final_progress' "$dir/summary.json"), t = $(jq '.sim_time_s' "$dir/summary.json") s"
  fi
  echo "run $k: $world seed $seed $mode $planner: $status ($((SECONDS - t0)) s wall)" > "$dir.result"
  cat "$dir.result"
}

start=$SECONDS
for ((k = 0; k < runs; ++k)); do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
  one "$k" &
done
wait
failed=$(cat "$out"/*.result | grep -c ": FAIL" || true)
checked=$(cat "$out"/*.result | grep -c "same summary twice" || true)
echo "soak: $runs runs, $failed failed, $checked determinism checks passed, $((SECONDS - start)) s wall" >&2
[ "$failed" -eq 0 ]
