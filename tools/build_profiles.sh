#!/usr/bin/env bash
# What the release profile costs against what it buys: for each candidate, `make fmus`'s
# compilation from scratch (its own target directory, so nothing is shared), timed (CPU:
# user + system; wall), then the instruction counts of the scenes that decide (the scalar
# mission and the ensemble at N = 100, library and FMU) on that build.
#
#   tools/build_profiles.sh [NAME:LTO:CODEGEN_UNITS ...]
#
# Default candidates: fat:fat:1 (the release profile today), thin:thin:16,
# fat16:fat:16, thin1:thin:1, off:false:16 (test-opt's). Each is given to cargo through
# CARGO_PROFILE_RELEASE_LTO and CARGO_PROFILE_RELEASE_CODEGEN_UNITS, so the build
# writes where `make fmus` writes, under target/profiles/NAME/. A full build per
# candidate: several minutes each on an idle 2-core machine (not part of test).
set -euo pipefail
cd "$(dirname "$0")/.."

zigbuild_venv=${ZIGBUILD_VENV:-target/build-tools-venv}
if [ ! -x "$zigbuild_venv/bin/cargo-zigbuild" ]; then
    echo "build_profiles.sh: cargo-zigbuild is needed in $zigbuild_venv (make build-tools)" >&2
    exit 2
fi
venv_bin=$(cd "$zigbuild_venv/bin" && pwd)
candidates=("$@")
[ ${#candidates[@]} -gt 0 ] || candidates=(fat:fat:1 thin:thin:16 fat16:fat:16 thin1:thin:1 off:false:16)

printf '| profile | build CPU s | build wall s | mission_150s | ensemble N = 100 (library, FMU) |\n|---|---|---|---|---|\n'
for candidate in "${candidates[@]}"; do
    IFS=: read -r name lto units <<<"$candidate"
    dir=target/profiles/$name
    rm -rf "$dir"
    mkdir -p "$dir"
    export CARGO_TARGET_DIR=$dir CARGO_PROFILE_RELEASE_LTO=$lto CARGO_PROFILE_RELEASE_CODEGEN_UNITS=$units
    PATH="$venv_bin:$PATH" /usr/bin/time -f '%U %S %e' -o "$dir/build.time" \
        cargo zigbuild --quiet --locked --release -p hexa_airship -p hexa_airship_model -p hexa_airship_packaging \
        --target x86_64-unknown-linux-gnu.2.17
    read -r user sys wall <"$dir/build.time"
    ENSEMBLE_SIZES=100 ENSEMBLE_ISAS=avx2 tools/instruction_count.sh mission ensemble >"$dir/instructions.txt" || true
    mission=$(awk '$1 == "mission_150s" { printf "%.1f M", $2 / 1e6 }' "$dir/instructions.txt")
    library=$(awk '$1 == "ensemble_avx2_100" { printf "%.1f M", $2 / 1e6 }' "$dir/instructions.txt")
    fmu=$(awk '$1 == "ensemble_fmu_100" { printf "%.1f M", $2 / 1e6 }' "$dir/instructions.txt")
    printf '| lto = %s, codegen-units = %s | %.0f | %.0f | %s | %s, %s |\n' "$lto" "$units" \
        "$(awk -v u="$user" -v s="$sys" 'BEGIN { print u + s }')" "$wall" "${mission:--}" "${library:--}" "${fmu:--}"
done
