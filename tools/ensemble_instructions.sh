#!/usr/bin/env bash
# Instructions per vehicle per 150 s mission of the ensemble (valgrind
# callgrind: deterministic, unlike a wall-clock time), the FMU against the
# library it wraps, and the FMU's calls to malloc per communication step:
#
#   tools/ensemble_instructions.sh [N ...]      # default: 8 100 1000
#
#   fmu      examples/ensemble_fmu_rate N S 0.01 fmu: HexaAirshipEnsemble through
#            its FMI 3.0 C entry points, an fmi3DoStep of 0.01 s and an
#            fmi3GetFloat64 of all eight output arrays (14 N values) per step
#   library  examples/ensemble_rate N avx2 2 S: Ensemble::advance_to(S) in one
#            call, nothing read
#
# Each is run for LONG_S and SHORT_S seconds of the mission (default 2 and 1)
# and counted as (I(LONG_S) - I(SHORT_S)) * 150 / (LONG_S - SHORT_S) / N, so
# that start-up, instantiation and initialization cancel; the mallocs per step
# are those of the extra (LONG_S - SHORT_S) / 0.01 steps. PATHS="fmu" (or
# "library") counts one path only. EXAMPLES=DIR runs
# the example binaries in DIR (e.g. of another checkout) instead of building
# this one's.
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v valgrind >/dev/null; then
    echo "ensemble_instructions.sh: valgrind is needed (Debian: apt-get install valgrind)" >&2
    exit 2
fi
long_s=${LONG_S:-2}
short_s=${SHORT_S:-1}
out_dir=target/callgrind
mkdir -p "$out_dir"
if [ -z "${EXAMPLES:-}" ]; then
    cargo build --quiet --locked --release --example ensemble_fmu_rate --example ensemble_rate
    EXAMPLES=target/release/examples
fi

# count FILE COMMAND...: runs COMMAND under callgrind into FILE, prints its instruction count.
count() {
    local file=$1
    shift
    valgrind --tool=callgrind --callgrind-out-file="$file" "$@" >/dev/null 2>"$file.log"
    awk '/^(summary|totals):/ { print $2; exit }' "$file"
}

# per_mission NAME N COMMAND_OF_SECONDS: prints the instructions per vehicle per mission and mallocs per step.
per_mission() {
    local name=$1 n=$2 command=$3
    local long short
    # shellcheck disable=SC2086 # the command's words are split on purpose
    long=$(count "$out_dir/ensemble_$name.$n.long.out" $($command "$long_s"))
    # shellcheck disable=SC2086
    short=$(count "$out_dir/ensemble_$name.$n.short.out" $($command "$short_s"))
    local mallocs=$(($(awk -f tools/callgrind_mallocs.awk "$out_dir/ensemble_$name.$n.long.out") -
        $(awk -f tools/callgrind_mallocs.awk "$out_dir/ensemble_$name.$n.short.out")))
    awk -v name="$name" -v n="$n" -v l="$long" -v s="$short" -v dl="$long_s" -v ds="$short_s" -v m="$mallocs" \
        -v file="$out_dir/ensemble_$name.$n.long.out" 'BEGIN {
            steps = (dl - ds) / 0.01
            printf "%-8s N = %-5d %6.1f M instructions per vehicle per 150 s mission, %.2f mallocs per 0.01 s step (callgrind_annotate %s)\n",
                name, n, (l - s) * 150 / (dl - ds) / n / 1e6, m / steps, file
        }'
}

fmu_command() { echo "$EXAMPLES/ensemble_fmu_rate $n $1 0.01 fmu"; }
library_command() { echo "$EXAMPLES/ensemble_rate $n avx2 2 $1"; }

vehicle_counts=("$@")
[ ${#vehicle_counts[@]} -gt 0 ] || vehicle_counts=(8 100 1000)
for n in "${vehicle_counts[@]}"; do
    for path in ${PATHS:-fmu library}; do
        per_mission "$path" "$n" "${path}_command"
    done
done
