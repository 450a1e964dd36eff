#!/usr/bin/env bash
# Deterministic benchmark: the number of instructions (valgrind callgrind) that a
# run executes. Unlike a wall-clock time it does not move with whatever else the
# machine is doing, so a regression shows as a number.
#
#   tools/instruction_count.sh            # prints one line per scene
#
# Scenes:
#   mission_150s  the `airship_mission` CLI flying the nominal 150 s mission
#                 (h = 1 ms, controller every 1 ms) with 2 output rows, so the
#                 count is the closed loop plus process start-up (~0.3 M).
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v valgrind >/dev/null; then
    echo "instruction_count.sh: valgrind is needed (Debian: apt-get install valgrind)" >&2
    exit 2
fi

out_dir=target/callgrind
mkdir -p "$out_dir"
cargo build --quiet --locked --release --bin airship_mission

# count NAME COMMAND...: runs COMMAND under callgrind and prints "NAME <instructions>".
count() {
    local name=$1
    shift
    local file="$out_dir/$name.out"
    valgrind --tool=callgrind --callgrind-out-file="$file" "$@" >/dev/null 2>"$out_dir/$name.log"
    local total
    total=$(awk '/^(summary|totals):/ { print $2; exit }' "$file")
    printf '%-14s %12d instructions (%s; callgrind_annotate %s for the profile)\n' \
        "$name" "$total" "$(awk -v n="$total" 'BEGIN { printf "%.1f million", n / 1e6 }')" "$file"
}

count mission_150s target/release/airship_mission --duration-s 150 --output-interval-s 150
