#!/bin/bash
# Side by side, in one run: the yaml-cpp loader (a tenon built from commit
# f00cf0c, the last with yaml-cpp) against this tree's loader (libfyaml,
# simdjson), whole-process, on a generated ~1.1 MB workspace of 892 tasks
# and 3,984 features. README.md, "Loading a large workspace".
#
#   benchmarks/loader/bench.sh OLD_TENON [BUILD_DIR] [RUNS] [OTHER_TENON]
#
# OLD_TENON: build it once with
#   mkdir /tmp/tenon-old && git archive f00cf0c | tar -x -C /tmp/tenon-old && cmake -S /tmp/tenon-old \
#     -B /tmp/tenon-old/build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTENON_BUILD_TESTS=OFF \
#     -DTENON_BUILD_BENCHMARKS=OFF && cmake --build /tmp/tenon-old/build -j2 --target tenon
# OTHER_TENON (optional): a third build to run beside them, e.g. one of the
# commit before a change, on the YAML file.
#
# The runs are interleaved one by one (old, new, new on JSON, other, old,
# ...), so that every binary sees the same machine; each row gives the
# minimum wall time, the minimum CPU time (user + system: on a machine
# shared by more jobs than cores, the wall time is mostly waiting) and the
# largest max RSS over its runs.
set -euo pipefail
old=${1:?usage: bench.sh OLD_TENON [BUILD_DIR] [RUNS] [OTHER_TENON]}
build=${2:-build}
runs=${3:-5}
other=${4:-}
new=$build/src/tenon
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$build/benchmarks/tenon_make_workspace" 892 3984 7 yaml > "$dir/big.yaml"
"$build/benchmarks/tenon_make_workspace" 892 3984 7 json > "$dir/big.json"
"$build/benchmarks/tenon_make_workspace" 1 1 7 yaml > "$dir/tiny.yaml"
echo "files: big.yaml $(stat -c %s "$dir/big.yaml") bytes, big.json $(stat -c %s "$dir/big.json") bytes"
echo "load before: $(uptime)"
# Rows: a label, then the command. Each run of a row appends "wall cpu rss".
labels=() commands=()
row() { labels+=("$1"); shift; commands+=("$*"); }
for what in "plan --geometry off" "plan --geometry off --max-steps 1"; do  # the second: load, then one search step
  row "old (yaml-cpp): $what big.yaml" "$old" $what "$dir/big.yaml"
  row "new (libfyaml): $what big.yaml" "$new" $what "$dir/big.yaml"
  row "new (simdjson): $what big.json" "$new" $what "$dir/big.json"
  [[ -n $other ]] && row "other: $what big.yaml" "$other" $what "$dir/big.yaml"
done
row "old (yaml-cpp): plan --geometry off tiny.yaml" "$old" plan --geometry off "$dir/tiny.yaml"
row "new (libfyaml): plan --geometry off tiny.yaml" "$new" plan --geometry off "$dir/tiny.yaml"
for _ in $(seq "$runs"); do
  for i in "${!commands[@]}"; do
    # shellcheck disable=SC2086  # the command's words
    /usr/bin/time -f "%e %U %S %M" -o "$dir/t" ${commands[$i]} > "$dir/out" 2>/dev/null || true
    read -r t u s m < <(tail -1 "$dir/t")
    echo "$t $(awk -v a="$u" -v b="$s" 'BEGIN { print a + b }') $m" >> "$dir/row$i"
  done
done
for i in "${!commands[@]}"; do
  read -r wall cpu rss < <(awk 'NR == 1 || $1 < w { w = $1 } NR == 1 || $2 < c { c = $2 } $3 > r { r = $3 }
                                END { print w, c, r }' "$dir/row$i")
  printf '%-56s %8.2f s wall %6.2f s cpu %9d KB\n' "${labels[$i]}" "$wall" "$cpu" "$rss"
done
echo "load after: $(uptime)"
# The same plans from both: the old build does not report ties (issue 14
# item 4 came after it), so the "; tied with ..." notes are left out.
untie() { sed 's/; tied with [^)]*)/)/'; }
"$old" plan --geometry off "$dir/big.yaml" 2>/dev/null | untie > "$dir/old.txt" || true
"$new" plan --geometry off "$dir/big.yaml" 2>/dev/null | untie > "$dir/new.txt" || true
"$new" plan --geometry off "$dir/big.json" 2>/dev/null | untie > "$dir/json.txt" || true
cmp -s "$dir/old.txt" "$dir/new.txt" && cmp -s "$dir/old.txt" "$dir/json.txt" && echo "outputs: identical" || echo "outputs: DIFFER"
echo "in-process load (tenon_load_time):"
"$build/benchmarks/tenon_load_time" "$runs" "$dir/big.yaml" "$dir/big.json"
