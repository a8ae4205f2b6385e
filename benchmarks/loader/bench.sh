#!/bin/bash
# Side by side, in one run: the yaml-cpp loader (a tenon built from commit
# f00cf0c, the last with yaml-cpp) against this tree's loader (libfyaml,
# simdjson), whole-process, on a generated ~1.1 MB workspace of 892 tasks
# and 3,984 features. README.md, "Loading a large workspace".
#
#   benchmarks/loader/bench.sh OLD_TENON [BUILD_DIR] [RUNS]
#
# OLD_TENON: build it once with
#   git worktree add /tmp/tenon-old f00cf0c && cmake -S /tmp/tenon-old -B /tmp/tenon-old/build -G Ninja \
#     -DCMAKE_BUILD_TYPE=RelWithDebInfo && cmake --build /tmp/tenon-old/build -j2 --target tenon
set -euo pipefail
old=${1:?usage: bench.sh OLD_TENON [BUILD_DIR] [RUNS]}
build=${2:-build}
runs=${3:-5}
new=$build/src/tenon
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$build/benchmarks/tenon_make_workspace" 892 3984 7 yaml > "$dir/big.yaml"
"$build/benchmarks/tenon_make_workspace" 892 3984 7 json > "$dir/big.json"
"$build/benchmarks/tenon_make_workspace" 1 1 7 yaml > "$dir/tiny.yaml"
echo "files: big.yaml $(stat -c %s "$dir/big.yaml") bytes, big.json $(stat -c %s "$dir/big.json") bytes"
# One measurement: the minimum wall time over the runs (the least disturbed
# by other load), the minimum CPU time (user + system: on a machine shared
# by more jobs than cores, the wall time is mostly waiting) and the largest
# max RSS.
measure() {  # label binary args...
  local label=$1; shift
  local best=999999 cpu=999999 rss=0
  for _ in $(seq "$runs"); do
    /usr/bin/time -f "%e %U %S %M" -o "$dir/t" "$@" > "$dir/out" 2>/dev/null || true
    read -r t u s m < <(tail -1 "$dir/t")
    best=$(awk -v a="$best" -v b="$t" 'BEGIN { print (b < a) ? b : a }')
    cpu=$(awk -v a="$cpu" -v b="$u" -v c="$s" 'BEGIN { print (b + c < a) ? b + c : a }')
    rss=$(( m > rss ? m : rss ))
  done
  printf '%-52s %8.2f s wall %6.2f s cpu %9d KB\n' "$label" "$best" "$cpu" "$rss"
}
# Interleaved, so that both see the same machine.
for what in "plan --geometry off" "plan --geometry off --max-steps 1"; do  # the second: load, then one search step
  measure "old (yaml-cpp): $what big.yaml" "$old" $what "$dir/big.yaml"
  measure "new (libfyaml): $what big.yaml" "$new" $what "$dir/big.yaml"
  measure "new (simdjson): $what big.json" "$new" $what "$dir/big.json"
done
measure "old (yaml-cpp): plan --geometry off tiny.yaml" "$old" plan --geometry off "$dir/tiny.yaml"
measure "new (libfyaml): plan --geometry off tiny.yaml" "$new" plan --geometry off "$dir/tiny.yaml"
# The same plans from both: the old build does not report ties (issue 14
# item 4 came after it), so the "; tied with ..." notes are left out.
untie() { sed 's/; tied with [^)]*)/)/'; }
"$old" plan --geometry off "$dir/big.yaml" 2>/dev/null | untie > "$dir/old.txt" || true
"$new" plan --geometry off "$dir/big.yaml" 2>/dev/null | untie > "$dir/new.txt" || true
"$new" plan --geometry off "$dir/big.json" 2>/dev/null | untie > "$dir/json.txt" || true
cmp -s "$dir/old.txt" "$dir/new.txt" && cmp -s "$dir/old.txt" "$dir/json.txt" && echo "outputs: identical" || echo "outputs: DIFFER"
echo "in-process load (tenon_load_time):"
"$build/benchmarks/tenon_load_time" "$runs" "$dir/big.yaml" "$dir/big.json"
