#!/usr/bin/env bash
# A deliberately broken environment must fail with a message that names what is missing
# and how to fix it - not a compiler error wall.  Each case configures the project in a
# scratch folder and checks the exit status and the message.
set -u
repo=${CFDDEM_ROOT:?}; work=${CFDDEM_TEST_WORK:-$(mktemp -d)}
fails=0; passed=0
expect() { # name, expected-regex, command...
    local name=$1 rx=$2; shift 2
    local out rc
    out=$("$@" 2>&1); rc=$?
    out=$(tr -s " \n" "  " <<<"$out")   # CMake wraps long messages
    if [ $rc -ne 0 ] && grep -qE "$rx" <<<"$out"; then
        echo "ok   $name (exit $rc)"; passed=$((passed+1))
    else
        echo "FAIL $name: exit $rc, expected a non-zero exit and /$rx/; got:"; echo "${out: -600}"
        fails=$((fails+1))
    fi
}
# 1. OpenFOAM headers missing
expect "OpenFOAM headers missing" "OpenFOAM v1912 headers not found under OPENFOAM_SRC=$work/nowhere.*run tools/setup.sh" \
    cmake -S "$repo" -B "$work/b1" -DOPENFOAM_SRC="$work/nowhere"
# 2. source tree present but without lnInclude folders (interrupted set-up)
mkdir -p "$work/half/src/OpenFOAM" "$work/half/src/finiteVolume"
expect "lnInclude folders missing" "headers not found under OPENFOAM_SRC=$work/half.*lnInclude" \
    cmake -S "$repo" -B "$work/b2" -DOPENFOAM_SRC="$work/half"
# 3. the driver rejects an unknown command and a missing case
expect "unknown driver command" "unknown command 'frobnicate'" "$repo/cfddem" frobnicate
expect "an option before the case" "the case comes first, then its options: \./cfddem run quickstart --short" "$repo/cfddem" run --short
expect "missing case" "'no-such-case' is not a case: no executable Allrun.*the shipped cases: .*quickstart" \
    "$repo/cfddem" run no-such-case
expect "missing benchmark" "no benchmark 'no-such' \(plugin, solver" "$repo/cfddem" bench no-such
expect "benchmark named by a path" "no benchmark '\.\./benchmarks/plugin'" "$repo/cfddem" bench ../benchmarks/plugin
expect "benchmark argument not a number" "usage: coupling_bench.py.*argument steps: invalid int value: 'abc'" \
    /usr/bin/python3 "$repo/tests/benchmarks/coupling_bench.py" abc
# ranks the benchmark cannot run (its np 2 grid is 2 1 1): refused before its work folder is
# touched, not run on 2 ranks and filed as np4
mkdir -p "$work/bench-build/bench-coupling" && : > "$work/bench-build/bench-coupling/kept"
expect "coupling benchmark at np 4" "nps 4: 1, 2 or 1,2.*bench scaling" \
    env CFDDEM_BUILD="$work/bench-build" /usr/bin/python3 "$repo/tests/benchmarks/coupling_bench.py" 5000 3 4
if [ -f "$work/bench-build/bench-coupling/kept" ]; then echo "ok   ... its work folder untouched"; passed=$((passed+1))
else echo "FAIL ... the refused benchmark removed its work folder"; fails=$((fails+1)); fi
# a misspelt setting of the whole-run study is refused before the bed is settled
expect "speed-vs-error --whole, unknown setting" "[-]-only: unknown setting\(s\) bogus; the settings: ref," \
    env CFDDEM_BUILD="$work/bench-build" /usr/bin/python3 "$repo/tests/benchmarks/speed_vs_error.py" --whole --only ref,bogus
if [ ! -e "$work/bench-build/speed-vs-error-whole" ]; then echo "ok   ... nothing made"; passed=$((passed+1))
else echo "FAIL ... the refused study made $work/bench-build/speed-vs-error-whole"; fails=$((fails+1)); fi
# a usage is printed with exit 0, before (and without) the set-up
expect_usage() { # name, expected-regex, command...
    local name=$1 rx=$2; shift 2
    local out rc
    out=$("$@" 2>&1); rc=$?
    if [ $rc -eq 0 ] && grep -qE "$rx" <<<"$out" && ! grep -q "\[setup\]" <<<"$out"; then
        echo "ok   $name"; passed=$((passed+1))
    else
        echo "FAIL $name: exit $rc, expected exit 0, /$rx/ and no set-up; got:"; echo "${out: -600}"
        fails=$((fails+1))
    fi
}
expect_usage "benchmark --help" "steps +DEM steps coupled" "$repo/cfddem" bench coupling --help
expect_usage "scaling benchmark --help" "[-]-plot +only redraw" "$repo/cfddem" bench scaling --help
expect_usage "validation case --help" "\./Allrun \[--short\] \[--help\]" "$repo/cfddem" run packed-bed --help
expect_usage "setup --help (no install, no build)" "Idempotent set-up: Debian packages" "$repo/cfddem" setup --help
expect_usage "test --help (no set-up)" "without -L, -LE, -R or -E the long checks \(label long\) are left out" "$repo/cfddem" test --help
expect "setup with an argument" "cfddem setup: takes no arguments \('--bogus'\)" "$repo/cfddem" setup --bogus
# a settling whose LIGGGHTS cannot start (no build on PATH): the Allrun says so, with its
# output, instead of stopping without a word; a relative CFDDEM_BUILD is made absolute
rm -rf "$work/qs-nobuild" "$work/qs-nobuild-settled"
cp -r "$repo/cases/quickstart" "$work/qs-nobuild"
expect "settling without liggghts-mikami" "settling failed, see .*log.settle; its last output: .*liggghts-mikami: command not found" \
    env -u CFDDEM_ROOT PATH=/usr/sbin:/usr/bin:/sbin:/bin CFDDEM_BUILD="$work/no-build" BED_SETTLED_ROOT="$work/qs-nobuild-settled" \
    bash -c ". '$repo/etc/cfddem.sh' && cd '$work/qs-nobuild' && ./Allrun --short --prepare"
rel=$(cd "$work" && bash -c "CFDDEM_BUILD=rel/build; . '$repo/etc/cfddem.sh'; echo \$CFDDEM_BUILD")
if [ "$rel" = "$work/rel/build" ]; then echo "ok   relative CFDDEM_BUILD made absolute ($rel)"; passed=$((passed+1))
else echo "FAIL relative CFDDEM_BUILD: $rel, expected $work/rel/build"; fails=$((fails+1)); fi
echo "$passed passed, $fails failed"
[ $fails -eq 0 ]
