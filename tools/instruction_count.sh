#!/usr/bin/env bash
# Deterministic benchmark: the number of instructions (valgrind callgrind) that a
# run executes. Unlike a wall-clock time it does not move with whatever else the
# machine is doing, so a regression shows as a number.
#
#   tools/instruction_count.sh            # prints one line per scene
#
# Scenes:
#   mission_150s        the `airship_mission` CLI flying the nominal 150 s mission
#                       (h = 1 ms, controller every 1 ms) with 2 output rows, so the
#                       count is the closed loop plus process start-up (~0.3 M).
#   per-step scenes     instructions per communication step of tools/fmu_steps.rs,
#                       counted as (count of 2N steps - count of N steps) / N, so
#                       that start-up, instantiation and initialization cancel;
#                       and the calls to malloc the N extra steps made (0: no
#                       allocation per step):
#     derivative               one plant derivative (the state of criterion's a_plant_derivative)
#     core_step_1ms            the closed loop without FMI (ClosedLoop::advance_to)
#     fmu_step_1ms             HexaAirship through its FMI 2.0 C entry points:
#                              fmi2SetReal (6 inputs), fmi2DoStep, fmi2GetReal (45 outputs)
#     pass_through_step        HexaPassThrough the same way: the FMI layer alone
#     core_step_10ms           the closed loop without FMI, 10 ms per call (10 samples)
#     fmu_step_10ms            HexaAirship at FMPy's 0.01 s output interval
#                              (10 controller samples per communication step)
#     instantiate_free         one fmi2Instantiate + fmi2FreeInstance of HexaAirship
#                              (the first, which fills the GUID cache, cancels out)
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v valgrind >/dev/null; then
    echo "instruction_count.sh: valgrind is needed (Debian: apt-get install valgrind)" >&2
    exit 2
fi

out_dir=target/callgrind
mkdir -p "$out_dir"
cargo build --quiet --locked --release --bin airship_mission --example fmu_steps

# instructions NAME COMMAND...: runs COMMAND under callgrind and prints its instruction count.
instructions() {
    local name=$1
    shift
    local file="$out_dir/$name.out"
    valgrind --tool=callgrind --callgrind-out-file="$file" "$@" >/dev/null 2>"$out_dir/$name.log"
    awk '/^(summary|totals):/ { print $2; exit }' "$file"
}

# count NAME COMMAND...: prints "NAME <instructions>".
count() {
    local name=$1
    shift
    local total
    total=$(instructions "$name" "$@")
    printf '%-18s %12d instructions (%s; callgrind_annotate %s for the profile)\n' \
        "$name" "$total" "$(awk -v n="$total" 'BEGIN { printf "%.1f million", n / 1e6 }')" "$out_dir/$name.out"
}

# mallocs FILE: the number of calls to malloc a callgrind output records.
mallocs() {
    awk -f tools/callgrind_mallocs.awk "$1"
}

# per_step NAME N SCENE STEP_S: instructions per step of `fmu_steps SCENE`, from runs of N and 2N steps.
per_step() {
    local name=$1 n=$2 scene=$3 step=$4
    local once twice
    once=$(instructions "$name.N" target/release/examples/fmu_steps "$scene" "$n" "$step")
    twice=$(instructions "$name.2N" target/release/examples/fmu_steps "$scene" $((2 * n)) "$step")
    local allocations=$(($(mallocs "$out_dir/$name.2N.out") - $(mallocs "$out_dir/$name.N.out")))
    printf '%-18s %12d instructions per step ((%d - %d) / %d), %d allocations in the extra %d steps (callgrind_annotate %s)\n' \
        "$name" $(((twice - once) / n)) "$twice" "$once" "$n" "$allocations" "$n" "$out_dir/$name.2N.out"
}

count mission_150s target/release/airship_mission --duration-s 150 --output-interval-s 150
per_step derivative 100000 derivative 0
per_step core_step_1ms 10000 core 0.001
per_step fmu_step_1ms 10000 airship 0.001
per_step pass_through_step 10000 pass-through 0.001
per_step core_step_10ms 1000 core 0.01
per_step fmu_step_10ms 1000 airship 0.01
per_step instantiate_free 20 instantiate 0
