#!/usr/bin/env bash
# The Rust standard library of each target named (e.g. x86_64-pc-windows-gnu,
# aarch64-unknown-linux-gnu) for the toolchain that builds the host's FMUs, so
# that every platform's binary comes from one compiler and one Cargo.lock.
# rustup installs a missing one (its `rust-std` component, tens of MB each);
# the linker of every target is zig, from the pinned build tools (PyPI).
set -euo pipefail
installed="$(rustup target list --installed)"
missing=()
for target in "$@"; do
    grep -qx "$target" <<<"$installed" || missing+=("$target")
done
if [ "${#missing[@]}" -gt 0 ]; then
    echo "ensure-cross-targets: installing the Rust standard library for ${missing[*]}" >&2
    rustup target add "${missing[@]}" >&2
fi
