#!/usr/bin/env bash
# Deterministic benchmark: the number of instructions (valgrind callgrind) that a
# run executes. Unlike a wall-clock time it does not move with whatever else the
# machine is doing, so a regression shows as a number.
#
#   tools/instruction_count.sh [GROUP...]   # prints one line per scene
#
# GROUPs: mission, steps, ensemble (default: all three). ENSEMBLE_SIZES (default
# "8 100 1000") and ENSEMBLE_ISAS (default "avx2 baseline") choose the ensemble
# scenes; NO_BUILD=1 counts the binaries as they are; CARGO_TARGET_DIR and cargo's CARGO_PROFILE_RELEASE_* variables are
# honoured (tools/build_profiles.sh uses them to count other profiles).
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
#   ensemble scenes     instructions per vehicle per 150 s mission of the ensemble, on one
#                       thread, counted over the mission's window [d, 2d] s as
#                       (count of 2d s - count of d s) / N x 150 s / d, so that start-up
#                       and construction cancel; d = ENSEMBLE_VEHICLE_S / N (default
#                       60 vehicle-seconds: d = 7.5 s, 0.6 s, 0.06 s for N = 8, 100, 1000):
#     ensemble_ISA_N           the library `Ensemble` (examples/ensemble_rate.rs, one
#                              `advance_to`), for N = 8, 100, 1000 and every instruction
#                              set of avx2 and baseline the processor has
#     ensemble_fmu_N           HexaAirshipEnsemble through its fmi3* C entry points
#                              (examples/ensemble_fmu_rate.rs: fmi3DoStep at 0.01 s and one
#                              fmi3GetFloat64 of the 14 N outputs per step), its default
#                              (preferred) instruction set, one CPU (taskset), and its ratio
#                              to the library on that instruction set
#
# The binaries are those of `make fmus`: the release profile, built for the portable
# target by cargo-zigbuild (target/build-tools-venv, `make build-tools`), so the counts
# are of the code the FMUs ship and the build shares `make fmus`'s compilation.
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v valgrind >/dev/null; then
    echo "instruction_count.sh: valgrind is needed (Debian: apt-get install valgrind)" >&2
    exit 2
fi

zigbuild_venv=${ZIGBUILD_VENV:-target/build-tools-venv}
if [ ! -x "$zigbuild_venv/bin/cargo-zigbuild" ]; then
    echo "instruction_count.sh: cargo-zigbuild is needed in $zigbuild_venv (make build-tools)" >&2
    exit 2
fi
out_dir=${CARGO_TARGET_DIR:-target}/callgrind
bin=${CARGO_TARGET_DIR:-target}/x86_64-unknown-linux-gnu/release
mkdir -p "$out_dir"
# Two builds: `make fmus`'s own (airship_mission among its binaries; nothing to do after
# `make fmus`), then the examples. These need the dev-dependencies, which unify other
# features into shared dependencies (serde, serde_json, nalgebra), so cargo compiles the
# two crates once more for them; one command for both would rebuild airship_mission that
# way too, and `make fmus` would then rebuild it back.
zigbuild() {
    PATH="$(cd "$zigbuild_venv/bin" && pwd):$PATH" cargo zigbuild --quiet --locked --release \
        --target x86_64-unknown-linux-gnu.2.17 "$@"
}
if [ -z "${NO_BUILD:-}" ]; then
    zigbuild -p hexa_airship -p hexa_airship_model -p hexa_airship_packaging
    zigbuild -p hexa_airship --example fmu_steps --example ensemble_rate --example ensemble_fmu_rate
fi

# instructions NAME COMMAND...: runs COMMAND under callgrind (started by the command in
# the array $launcher, if any) and prints its instruction count.
launcher=()
instructions() {
    local name=$1
    shift
    local file="$out_dir/$name.out"
    if ! "${launcher[@]}" valgrind --tool=callgrind --callgrind-out-file="$file" "$@" >"$out_dir/$name.stdout" 2>"$out_dir/$name.log"; then
        printf '%-18s failed: `%s` exited with an error (%s)\n' "$name" "$*" "$out_dir/$name.log" >&2
        return 1
    fi
    awk '/^(summary|totals):/ { print $2; exit }' "$file"
}

# A scene whose program failed prints no figure; the script then exits with status 1.
status=0

# count NAME COMMAND...: prints "NAME <instructions>".
count() {
    local name=$1
    shift
    local total
    total=$(instructions "$name" "$@") || { status=1; return 0; }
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
    once=$(instructions "$name.N" "$bin/examples/fmu_steps" "$scene" "$n" "$step") || { status=1; return 0; }
    twice=$(instructions "$name.2N" "$bin/examples/fmu_steps" "$scene" $((2 * n)) "$step") || { status=1; return 0; }
    local allocations=$(($(mallocs "$out_dir/$name.2N.out") - $(mallocs "$out_dir/$name.N.out")))
    printf '%-18s %12d instructions per step ((%d - %d) / %d), %d allocations in the extra %d steps (callgrind_annotate %s)\n' \
        "$name" $(((twice - once) / n)) "$twice" "$once" "$n" "$allocations" "$n" "$out_dir/$name.2N.out"
}

groups=" ${*:-mission steps ensemble} "
if [[ $groups == *" mission "* ]]; then
    count mission_150s "$bin/airship_mission" --duration-s 150 --output-interval-s 150
fi
if [[ $groups == *" steps "* ]]; then
    per_step derivative 100000 derivative 0
    per_step core_step_1ms 10000 core 0.001
    per_step fmu_step_1ms 10000 airship 0.001
    per_step pass_through_step 10000 pass-through 0.001
    per_step core_step_10ms 1000 core 0.01
    per_step fmu_step_10ms 1000 airship 0.01
    per_step instantiate_free 20 instantiate 0
fi
[[ $groups == *" ensemble "* ]] || exit "$status"

# ensemble_run KIND N D NAME: the instructions of N vehicles flying D s of the mission; KIND
# is an instruction set (the library, one thread) or fmu (the FMU, on one CPU: its threads
# follow the affinity). Called in $(...), so $launcher is set for this run only.
ensemble_run() {
    local kind=$1 n=$2 d=$3 name=$4
    if [ "$kind" = fmu ]; then
        launcher=(taskset -c 0)
        instructions "$name" "$bin/examples/ensemble_fmu_rate" "$n" "$d" 0.01 fmu
    else
        instructions "$name" "$bin/examples/ensemble_rate" "$n" "$kind" 1 "$d"
    fi
}

# per_vehicle NAME KIND N: instructions per vehicle per 150 s mission, from runs of d and 2d s;
# prints them and sets $per_vehicle_result.
per_vehicle() {
    local name=$1 kind=$2 n=$3
    local d twice_d once twice
    d=$(awk -v v="$vehicle_s" -v n="$n" 'BEGIN { printf "%g", v / n }')
    twice_d=$(awk -v d="$d" 'BEGIN { printf "%g", 2 * d }')
    per_vehicle_result=
    once=$(ensemble_run "$kind" "$n" "$d" "$name.d") || { status=1; return 0; }
    twice=$(ensemble_run "$kind" "$n" "$twice_d" "$name.2d") || { status=1; return 0; }
    per_vehicle_result=$(awk -v a="$once" -v b="$twice" -v n="$n" -v d="$d" 'BEGIN { printf "%.0f", (b - a) / n * 150 / d }')
    printf '%-18s %12d instructions per vehicle per 150 s mission ((%d - %d) / %d x 150 / %s, the window [%s, %s] s; callgrind_annotate %s)\n' \
        "$name" "$per_vehicle_result" "$twice" "$once" "$n" "$d" "$d" "$twice_d" "$out_dir/$name.2d.out"
}

vehicle_s=${ENSEMBLE_VEHICLE_S:-60}
isas=()
for isa in ${ENSEMBLE_ISAS:-avx2 baseline}; do
    if [ "$isa" = baseline ] || grep -qw "$isa" /proc/cpuinfo; then isas+=("$isa"); fi
done
# The kernel the FMU uses (InstructionSet::preferred), from ensemble_fmu_rate's first line.
# (printed before it flies; a failure of the flight itself is reported by its scene below).
preferred=$({ "$bin/examples/ensemble_fmu_rate" 1 0.01 0.01 fmu 2>/dev/null || true; } |
    sed -n 's/.*, \([a-z0-9]*\) kernel,.*/\1/p')
if [ -n "$preferred" ] && [[ " ${isas[*]} " != *" $preferred "* ]]; then isas=("$preferred" "${isas[@]}"); fi
echo "ensemble scenes: runs of ENSEMBLE_VEHICLE_S = $vehicle_s vehicle-seconds, scaled to the 150 s mission"
for n in ${ENSEMBLE_SIZES:-8 100 1000}; do
    library_on_preferred=
    for isa in "${isas[@]}"; do
        per_vehicle "ensemble_${isa}_$n" "$isa" "$n"
        [ "$isa" != "$preferred" ] || library_on_preferred=$per_vehicle_result
    done
    per_vehicle "ensemble_fmu_$n" fmu "$n"
    [ -n "$per_vehicle_result" ] && [ -n "$library_on_preferred" ] || continue
    awk -v f="$per_vehicle_result" -v l="$library_on_preferred" -v isa="$preferred" -v n="$n" \
        'BEGIN { printf "%-18s %12.3f the FMU / the library (%s), N = %d\n", "ensemble_fmu_ratio", f / l, isa, n }'
done
exit "$status"
