#!/usr/bin/env bash
# The runners of the foreign-platform tests (tests/platforms), installed from
# Debian's archive when missing:
#   aarch64 Linux: qemu-user (qemu-aarch64) with Debian's arm64 C library
#     (libc6-arm64-cross, libgcc-s1-arm64-cross under /usr/aarch64-linux-gnu);
#   Windows x86-64: wine 10 in a Debian 13 (trixie) chroot made by debootstrap.
#     The host's Debian 12 has wine 8.0, which cannot load a DLL built by
#     Rust >= 1.78: its std imports ProcessPrng from bcryptprimitives.dll,
#     which wine has from 9.0 on.
# The chroot is kept in $PLATFORM_CACHE (default /var/cache/hexa-airship)
# between runs on the same machine, under a name that changes with this
# script's recipe (RECIPE below), so a stale chroot is never reused: a new
# recipe builds a new chroot and removes the old ones. Prints the chroot's
# path on standard output; what it installs, on standard error.
set -euo pipefail

CACHE="${PLATFORM_CACHE:-/var/cache/hexa-airship}"
# Debian's archive holds one version of each package per suite, so the pin
# is the suite (trixie, Debian 13) and the version check below; the versions
# installed are written to the chroot's versions.txt.
SUITE=trixie
MIRROR=http://deb.debian.org/debian
WINE_PACKAGES=wine64
RECIPE="$SUITE-$WINE_PACKAGES-1"
ROOT="$CACHE/wine-$RECIPE"

need_root() {
    if [ "$(id -u)" -ne 0 ]; then
        echo "ensure-platform-runners: not root; run 'make platform-runners' as root: $1" >&2
        exit 1
    fi
}

apt_install() {
    need_root "apt-get install $*"
    export DEBIAN_FRONTEND=noninteractive
    # Fresh package lists each time (installs are rare: once a machine).
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "$@" >/dev/null
}

# qemu and the arm64 C library.
if ! command -v qemu-aarch64 >/dev/null || [ ! -e /usr/aarch64-linux-gnu/lib/ld-linux-aarch64.so.1 ] ||
    [ ! -e /usr/aarch64-linux-gnu/lib/libgcc_s.so.1 ]; then
    echo "ensure-platform-runners: installing qemu-user and Debian's arm64 C library" >&2
    apt_install qemu-user libc6-arm64-cross libgcc-s1-arm64-cross
fi

# Runs a command in the chroot $1 with /proc mounted (wine finds itself there),
# in a private mount namespace, so that the mount goes when the command ends.
in_chroot() {
    local root="$1"
    shift
    unshare --mount --fork sh -c 'mount -t proc proc "$0/proc" && exec chroot "$0" env HOME=/root XDG_RUNTIME_DIR=/tmp \
        WINEDEBUG=-all "WINEDLLOVERRIDES=mscoree,mshtml=" "$@"' "$root" "$@"
}

# wine in its chroot.
if [ ! -f "$ROOT/.complete" ]; then
    need_root "debootstrap $SUITE $ROOT"
    command -v debootstrap >/dev/null || apt_install debootstrap
    mkdir -p "$CACHE"
    if [ ! -f "$ROOT.partial/.bootstrapped" ]; then
        echo "ensure-platform-runners: building the wine chroot $ROOT (Debian $SUITE, a few minutes once)" >&2
        rm -rf "$ROOT.partial"
        debootstrap --variant=minbase --include="$WINE_PACKAGES" "$SUITE" "$ROOT.partial" "$MIRROR" \
            >"$CACHE/debootstrap.log" 2>&1 || { tail -20 "$CACHE/debootstrap.log" >&2; exit 1; }
        # The downloaded packages (about 200 MB) are not needed once installed.
        rm -f "$ROOT.partial"/var/cache/apt/archives/*.deb
        touch "$ROOT.partial/.bootstrapped"
    fi
    wine_version="$(in_chroot "$ROOT.partial" /usr/lib/wine/wine64 --version)"
    case "$wine_version" in
    wine-9.* | wine-[1-9][0-9].*) ;;
    *)
        echo "ensure-platform-runners: $SUITE's wine is '$wine_version'; the DLL needs wine 9 or newer" >&2
        exit 1
        ;;
    esac
    # The wine prefix, made once, so that each test run starts at once.
    in_chroot "$ROOT.partial" sh -c '/usr/lib/wine/wine64 wineboot --init && /usr/lib/wine/wineserver -w' \
        >"$CACHE/wineboot.log" 2>&1 || { tail -20 "$CACHE/wineboot.log" >&2; exit 1; }
    chroot "$ROOT.partial" dpkg-query -W -f '${Package} ${Version}\n' >"$ROOT.partial/versions.txt"
    touch "$ROOT.partial/.complete"
    mv "$ROOT.partial" "$ROOT"
    # Chroots of other recipes are stale.
    find "$CACHE" -mindepth 1 -maxdepth 1 -name 'wine-*' ! -name "wine-$RECIPE" ! -name "wine-$RECIPE.partial" \
        -exec rm -rf {} +
fi
echo "$ROOT"
