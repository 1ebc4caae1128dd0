#!/usr/bin/env bash
# Idempotent set-up: Debian packages, OpenFOAM v1912 headers (from Debian's source
# package, cached), then the CMake build.  A second run on a set-up machine takes seconds.
#
#   tools/setup.sh            install + headers + build
#   CFDDEM_CACHE=<dir>        where the OpenFOAM headers are kept (default ~/.cache/cfddem)
#   CFDDEM_BUILD=<dir>        build folder (default <repo>/build)
#   CFDDEM_PROFILING=1        also Debian's linux-perf (perf), for docs/performance.md's profile
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cache=${CFDDEM_CACHE:-$HOME/.cache/cfddem}
build=${CFDDEM_BUILD:-$repo/build}
say() { printf '[setup] %s\n' "$*"; }
die() { printf '[setup] ERROR: %s\n' "$*" >&2; exit 1; }

# ---------------------------------------------------------------- 1. packages
packages=(liggghts libliggghts-dev openfoam libopenfoam openmpi-bin libopenmpi-dev
          build-essential cmake pkg-config python3 python3-numpy python3-matplotlib
          ca-certificates xz-utils dpkg-dev procps)
[ "${CFDDEM_PROFILING:-0}" = 1 ] && packages+=(linux-perf)
missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    [ "$(id -u)" = 0 ] || die "packages missing (${missing[*]}); run as root or: sudo apt-get install ${missing[*]}"
    say "installing ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq || die "apt-get update failed (is Debian's mirror reachable?)"
    apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null \
        || die "apt-get install ${missing[*]} failed"
else
    say "Debian packages present"
fi

# ------------------------------------------- 2. OpenFOAM v1912 headers (cached)
ofsrc=$cache/openfoam-src
stamp=$ofsrc/.lnInclude-done
if [ ! -f "$stamp" ]; then
    say "fetching Debian's openfoam source package into $cache (once)"
    mkdir -p "$cache/apt/sources" "$cache/apt/lists/partial" "$cache/dl"
    debsrc=/etc/apt/sources.list.d/debian.sources
    [ -f "$debsrc" ] || die "no $debsrc: cannot derive a deb-src entry for Debian's mirror"
    # same URIs/Suites/Signed-By as the machine's Debian entry, Types: deb-src, main only
    awk 'BEGIN{RS="";ORS="\n\n"} /debian\.org\/debian[[:space:]]/ || /URIs:.*\/debian$/ {
            gsub(/Types: deb/,"Types: deb-src"); gsub(/Components:[^\n]*/,"Components: main"); print }' \
        "$debsrc" > "$cache/apt/sources/src.sources"
    grep -q deb-src "$cache/apt/sources/src.sources" || die "could not build a deb-src entry from $debsrc"
    aptopts=(-o Dir::Etc::SourceParts="$cache/apt/sources" -o Dir::Etc::SourceList=/dev/null
             -o Dir::State::Lists="$cache/apt/lists" -o APT::Sandbox::User=root)
    apt-get "${aptopts[@]}" update -qq || die "apt-get update for deb-src failed"
    (cd "$cache/dl" && apt-get "${aptopts[@]}" source --download-only -qq openfoam) \
        || die "apt-get source --download-only openfoam failed"
    orig=$(ls "$cache"/dl/openfoam_*.orig.tar.* 2>/dev/null | head -1 || true)
    [ -n "$orig" ] || die "openfoam orig tarball not found in $cache/dl"
    rm -rf "$ofsrc" "$cache/unpack"; mkdir -p "$cache/unpack"
    tar -xf "$orig" -C "$cache/unpack"
    top=$(find "$cache/unpack" -mindepth 1 -maxdepth 1 -type d | head -1)
    mv "$top" "$ofsrc"; rmdir "$cache/unpack"
    rm -f "$cache"/dl/*.orig.tar.*
    # lnInclude: flat folder of links to every header/template of a library,
    # the layout OpenFOAM's #include "X.H" lines expect.
    say "creating lnInclude folders"
    for lib in OpenFOAM OSspecific/POSIX finiteVolume meshTools fileFormats surfMesh \
               dynamicMesh sampling lagrangian/basic transportModels/incompressible \
               TurbulenceModels/turbulenceModels TurbulenceModels/incompressible \
               transportModels/twoPhaseMixture transportModels; do
        d=$ofsrc/src/$lib
        [ -d "$d" ] || continue
        mkdir -p "$d/lnInclude"
        (cd "$d" && find . -path ./lnInclude -prune -o \( -name '*.H' -o -name '*.C' -o -name '*.h' -o -name '*.hpp' \) -type f -print \
           | while read -r f; do ln -sf "../$f" "lnInclude/$(basename "$f")"; done)
    done
    touch "$stamp"
else
    say "OpenFOAM headers cached in $ofsrc"
fi

# ------------------------------------------------------------------ 3. build
say "configuring and building in $build"
mkdir -p "$build"                # (and its parent, where the cmake log goes)
cmake -S "$repo" -B "$build" -DCMAKE_BUILD_TYPE=Release -DOPENFOAM_SRC="$ofsrc" >"$build.cmake.log" 2>&1 \
    || { cat "$build.cmake.log" >&2; die "cmake configure failed (log: $build.cmake.log)"; }
cmake --build "$build" -j"$(nproc)" || die "build failed (see the compiler messages above)"
say "done. Environment: source $repo/etc/cfddem.sh"
