# Functions for the fluidized-bed cases' Allrun scripts (sourced, bash).
#
# A bed case is an OpenFOAM case (0/ constant/ system/) whose DEM side is
# cases/common/DEM: in.settle (insert, settle with no gas, tag two layers by height)
# and in.fluidize (the coupled run, read by cfdDemFoam through couplingProperties).
# Each variant (dry, wet, ...) runs in its own folder run/<label>/ made from the case.
#
# The Allrun reads the case's caseParameters with bed_params, which sets (or a script sets
# them itself before calling these functions):
#   BED_N BED_LX BED_LY BED_LZ   particles, bed size [m] (must match system/blockMeshDict)
#   BED_D BED_RHO                particle diameter [m], density [kg/m3] (default 0.001, 2500)
#   BED_TSETTLE BED_DT           settling time, DEM time step of the coupled run [s]
#   BED_SETTLE_DT                DEM time step of the settling (default BED_DT): a coupled run
#                                at a larger dt can start from the bed settled at the reference dt
#   BED_CI                       couplingInterval (optional; default: constant/couplingProperties);
#                                the CFD step is then BED_DT x BED_CI
#   BED_BLOCK="dx dy dz"         Lacey sample block [m]
#   BED_DUMP BED_VTK             dump intervals [DEM steps]
#   BED_OVERLAP BED_GAP BED_WALL BED_BYWEIGHT
#                                the wet runs' bridge conventions (contact-wet*.liggghts):
#                                hold|none, full|half, seed|bounded, 0|1 (default: as printed)
#   BED_PHI BED_PHI2 BED_CONVENTION BED_VARIANTS BED_TGAS BED_U
#                                the wet runs' liquid per atom type, their bridge reading,
#                                the runs of the case, the gas time [s] and velocity [m/s]
#   BED_SETTLE_CONTACT BED_SETTLE_PHI
#                                settle wet (e.g. contact-wet.liggghts and its phi, with the
#                                conventions above) instead of dry (default contact.liggghts)

: "${CFDDEM_ROOT:?source etc/cfddem.sh first (./cfddem run does it)}"
BED_COMMON=$CFDDEM_ROOT/cases/common
BED_PY=${CFDDEM_PYTHON:-/usr/bin/python3}
BED_D=${BED_D:-0.001} BED_RHO=${BED_RHO:-2500}
BED_DEM=${BED_DEM:-$BED_COMMON/DEM}    # the DEM scripts (bed_params: the case's own DEM/ when it has one)

bed_die() { echo "Allrun: ERROR: $*" >&2; exit 1; }

# bed_help <Allrun> <its arguments>: with --help or -h among them, print the Allrun's first
# comment (its usage) and exit 0
. "$CFDDEM_ROOT/cases/common/usage.sh"
bed_help() { case_usage "$@"; }

# bed_check_repeats <the Allrun's arguments>: an option given twice stops (the last one
# would win in silence: --only dry --only wet runs the wet one alone)
bed_check_repeats() {
    local a seen=" "
    for a in "$@"; do
        [[ "$a" == --* ]] || continue
        [[ "$seen" != *" $a "* ]] || bed_die "$a given twice: give each option once"
        seen+="$a "
    done
}

# bed_check_modes: --report only post-processes the runs there are: it runs, prepares and
# continues nothing (--prepare --continue makes the run folders ready to go on by hand)
bed_check_modes() {
    [ "${BED_REPORT:-0}" != 1 ] || [ "${BED_PREPARE:-0}${BED_CONTINUE:-0}" = 00 ] \
        || bed_die "--report with $([ "${BED_PREPARE:-0}" = 1 ] && echo --prepare || echo --continue): --report only post-processes the dumps of run/, it neither prepares nor runs: give it alone (with --only)"
}

# bed_check_time <option> <value>: stop unless <value> is a time > 0 [s]
bed_check_time() {
    "$BED_PY" -c "import math, sys; t = float(sys.argv[1]); sys.exit(0 if math.isfinite(t) and t > 0 else 1)" "$2" 2>/dev/null \
        || bed_die "$1 $2: must be a time > 0 [s]"
}

# bed_check_cfd_steps <option> <time>: stop unless <time> is a whole number of CFD steps
# (BED_DT x BED_CI, after every option is read), as caseParameters' gasTime must be
bed_check_cfd_steps() {
    "$BED_PY" -c "import sys; t, c = float(sys.argv[1]), float(sys.argv[2]); n = round(t / c); sys.exit(0 if n >= 1 and abs(n * c - t) <= 1e-9 * t else 1)" \
        "$2" "$("$BED_PY" -c "print($BED_DT * $BED_CI)")" 2>/dev/null \
        || bed_die "$1 $2: not a whole number of CFD steps of $("$BED_PY" -c "print('%g' % ($BED_DT * $BED_CI))") s (DEM dt $BED_DT s x couplingInterval $BED_CI)"
}

# bed_check_liquid <option> <value>...: stop unless each value is a liquid content in [0, 1)
# (liquid volume per particle volume)
bed_check_liquid() {
    local opt=$1 v; shift
    [ $# -gt 0 ] || bed_die "$opt needs a liquid content"
    for v in "$@"; do
        "$BED_PY" -c "import sys; p = float(sys.argv[1]); sys.exit(0 if 0 <= p < 1 else 1)" "$v" 2>/dev/null \
            || bed_die "$opt $v: must be a liquid content in [0, 1) (liquid volume per particle volume)"
    done
}

# An Allrun that stops (an error, Ctrl-C, kill) takes the solvers and monitors it started in
# the background with it, instead of leaving them running
bed_kill_tree() {
    local p
    for p in $(ps -o pid= --ppid "$1" 2>/dev/null); do
        bed_kill_tree "$p"
        kill -TERM "$p" 2>/dev/null || true
    done
}
bed_cleanup() {
    local rc=$?
    trap - EXIT INT TERM
    bed_kill_tree $$
    exit $rc
}
trap bed_cleanup EXIT
# Ctrl-C: the runs in the background (bed_run ... &) stop their solvers and say where each
# can go on (bed_run); the Allrun waits for them before it exits (and bed_cleanup kills what
# is left), so nothing runs on after and no run is killed before it has said where it stopped
trap 'wait; exit 130' INT
trap 'exit 143' TERM

# bed_params <case>: read and check <case>/caseParameters (tools/cfddem/case/parameters.py),
# set the BED_* variables from it and write (or check) the case files that repeat a value:
# system/blockMeshDict, 0/U, endTime/deltaT/writeInterval of system/controlDict, the
# couplingInterval of constant/couplingProperties. An error names the file and the entry.
bed_params() {
    local out
    # the DEM scripts: the case's own DEM/ (a copy of cases/common/DEM to edit), else the shared ones
    if [ -f "$1/DEM/in.fluidize" ]; then BED_DEM=$1/DEM; else BED_DEM=$BED_COMMON/DEM; fi
    echo "[case] DEM scripts: $BED_DEM"
    # settled beds: shared by the repository's own cases (cases/common/settled), else kept
    # in the case (a copied case, or one with its own DEM scripts)
    case "$(cd "$1" && pwd)/" in
        "$(cd "$CFDDEM_ROOT/cases" && pwd)"/*) [ "$BED_DEM" = "$BED_COMMON/DEM" ] || BED_SETTLED_ROOT=${BED_SETTLED_ROOT:-$1/settled} ;;
        *) BED_SETTLED_ROOT=${BED_SETTLED_ROOT:-$1/settled} ;;
    esac
    out=$("$BED_PY" "$CFDDEM_ROOT/tools/cfddem/case/parameters.py" shell "$1") || exit 2
    eval "$out"
    "$BED_PY" "$CFDDEM_ROOT/tools/cfddem/case/parameters.py" generate "$1" || exit 2
    bed_gas_density "$1" > /dev/null    # the gas of the report, checked before any settling
}

# bed_gas_density <case>: rho of <case>/constant/transportProperties [kg/m3], given as
# 'rho 1.205;' or dimensioned, 'rho [1 -3 0 0 0 0 0] 1.205;' (the number before the ';')
bed_gas_density() {
    local f=$1/constant/transportProperties rho
    [ -f "$f" ] || bed_die "$f: no such file (the gas: rho [kg/m3] and nu [m2/s]; copy it from cases/quickstart/constant)"
    rho=$(sed -n 's/^ *rho[ \t]\([^;]*[ \t]\)\{0,1\}\([-+0-9.][0-9.eE+-]*\) *;.*/\2/p' "$f" | head -n 1)
    [ -n "$rho" ] || bed_die "$f: no 'rho <value>;' entry (the gas density [kg/m3])"
    awk -v r="$rho" 'BEGIN { exit !(r + 0 > 0) }' || bed_die "$f: entry 'rho': $rho is not allowed: must be a density > 0 [kg/m3]"
    echo "$rho"
}

# bed_weight_per_area <case>: the bed's buoyant weight per base area W/A [Pa], with the gas
# density of <case>/constant/transportProperties
bed_weight_per_area() {
    local rho
    rho=$(bed_gas_density "$1") || exit 1
    "$BED_PY" -c "import math; print($BED_N*$BED_RHO*math.pi*$BED_D**3/6*9.81*(1-$rho/$BED_RHO)/($BED_LX*$BED_LY))"
}

# the DEM time step of the settling: BED_SETTLE_DT, else the run's BED_DT
bed_settle_dt() { echo "${BED_SETTLE_DT:-$BED_DT}"; }

# bed_convention <name>: the liquid-bridge reading of a wet run (and its contact file in
# BED_CONTACT); the names of the regime map (tests/benchmarks/wet_regime.py, README):
#   printed       eqs. (14)-(22) as printed: f(h = 0) while overlapping, h^ = h/R, eq. (21)
#   no-overlap    no capillary force while the surfaces overlap (acts for 0 < h < h_c)
#   bounded-wall  eq. (21) with -0.012 ln V^ (the wall bridge below 4 pi R gamma)
#   dry-walls     bridges between particles only
#   group-code    no force at overlap, half gap h/(2R), liquid as mass fraction (water)
bed_convention() {
    BED_OVERLAP=hold BED_GAP=full BED_WALL=seed BED_BYWEIGHT=0 BED_CONTACT=contact-wet.liggghts
    case $1 in
        printed) ;;
        no-overlap) BED_OVERLAP=none ;;
        bounded-wall) BED_WALL=bounded ;;
        dry-walls) BED_CONTACT=contact-wet-drywalls.liggghts ;;
        group-code) BED_OVERLAP=none BED_GAP=half BED_BYWEIGHT=1 ;;
        *) bed_die "unknown bridge convention '$1' (printed, no-overlap, bounded-wall, dry-walls, group-code)" ;;
    esac
    export BED_OVERLAP BED_GAP BED_WALL BED_BYWEIGHT BED_CONTACT
}

# bed_settle_dir: the folder of the settled bed for the current BED_* parameters, shared
# by every case with the same bed (cases/common/settled/<parameters>/, or under
# $BED_SETTLED_ROOT when set)
bed_settle_dir() {
    echo "${BED_SETTLED_ROOT:-$BED_COMMON/settled}/N${BED_N}_d${BED_D}_rho${BED_RHO}_${BED_LX}x${BED_LY}x${BED_LZ}_t${BED_TSETTLE}_dt$(bed_settle_dt)$(bed_settle_wet)"
}

# bed_settle_wet: "" for a dry settling, else a tag of its contact file, liquid and conventions
bed_settle_wet() {
    local c=${BED_SETTLE_CONTACT:-contact.liggghts}
    [ "$c" = contact.liggghts ] && return 0
    local p2=${BED_SETTLE_PHI2:-${BED_SETTLE_PHI:-}}
    echo "_${c%.liggghts}_phi${BED_SETTLE_PHI:?BED_SETTLE_PHI: the liquid of the wet settling}$([ "$p2" = "$BED_SETTLE_PHI" ] || echo "-$p2")_$(bed_conventions | tr ' ' '-')"
}

# bed_conventions: "overlap gap wall byweight" of the wet runs
bed_conventions() { echo "${BED_OVERLAP:-hold} ${BED_GAP:-full} ${BED_WALL:-seed} ${BED_BYWEIGHT:-0}"; }

# bed_settle_key: every input of the settling of the current BED_* parameters, and the
# scripts it reads (without their comments: an edited command settles again, an edited
# comment does not), as one line; bed_settle reuses a settled bed of the same key, and a
# run keeps the key of its bed (DEM/settled.key) for bed_continue_check
bed_settle_key() {
    local scripts f files=("$BED_DEM/in.settle" "$BED_DEM/materials.liggghts" "$BED_DEM/${BED_SETTLE_CONTACT:-contact.liggghts}")
    for f in "${files[@]}"; do [ -r "$f" ] || bed_die "cannot read the DEM script $f"; done
    scripts=$(sed -e 's/#.*//' -e 's/[[:space:]]*$//' "${files[@]}" | grep -v '^$' | md5sum | cut -c1-12)
    echo "N=$BED_N d=$BED_D rho=$BED_RHO Lx=$BED_LX Ly=$BED_LY Lz=$BED_LZ tsettle=$BED_TSETTLE dt=$(bed_settle_dt) seed=${BED_SETTLE_SEED:-15485863}$(bed_settle_wet)${BED_KN:+ kn=$BED_KN gn=$BED_GN mu=$BED_MU} scripts=$scripts"
}

# bed_settle <dir>: insert and settle the bed with LIGGGHTS alone -> <dir>/settled.restart
# (reused when it was made with the same parameters)
# (LIGGGHTS 3.8 crashes in Region::reset_random with -screen none: screen goes to a file)
bed_settle() {
    local dir=$1 key seed=${BED_SETTLE_SEED:-15485863}    # insertion seed (a prime > 10000)
    key=$(bed_settle_key) || exit 1
    # the contact of the case's own particles (caseParameters: normalStiffness, restitution,
    # friction -> kn, gn, mu), else materials.liggghts' (the paper's)
    local mat=()
    [ -n "${BED_KN:-}" ] && mat=(-var kn "$BED_KN" -var gn "$BED_GN" -var mu "$BED_MU")
    local contact=${BED_SETTLE_CONTACT:-contact.liggghts} ov gp wl bw
    read -r ov gp wl bw <<<"$(bed_conventions)"
    mkdir -p "$dir"
    # one settling at a time per folder: two cases sharing a settled bed (the paper's dry
    # and wet cases) started together wait for each other instead of writing the same files
    local lockfd
    exec {lockfd}>"$dir/settle.lock"
    if ! flock -n "$lockfd"; then
        echo "[settle] waiting for another Allrun settling the same bed in $dir"
        flock "$lockfd"
    fi
    if [ -f "$dir/settled.restart" ] && [ "$(cat "$dir/settled.key" 2>/dev/null)" = "$key" ]; then
        echo "[settle] reusing $dir/settled.restart ($key)"
        exec {lockfd}>&-
        return 0
    fi
    echo "[settle] $BED_N spheres, $BED_TSETTLE s with no gas (LIGGGHTS alone), log $dir/log.settle"
    rm -f "$dir/settled.restart" "$dir/settled.key"
    (cd "$BED_DEM" && liggghts-mikami -in in.settle -log "$dir/log.settle" -echo none \
        -var N "$BED_N" -var diameter "$BED_D" -var density "$BED_RHO" \
        -var particleVolume "$("$BED_PY" -c "import math; print('%.7g' % (math.pi/6*$BED_D**3))")" -var Lx "$BED_LX" -var Ly "$BED_LY" -var Lz "$BED_LZ" \
        -var tsettle "$BED_TSETTLE" -var dt "$(bed_settle_dt)" -var seed "$seed" -var restart "$dir/settled.restart" \
        -var contact "$contact" -var phi "${BED_SETTLE_PHI:-0}" -var phi2 "${BED_SETTLE_PHI2:-${BED_SETTLE_PHI:-0}}" -var mikamiOverlap "$ov" -var mikamiGap "$gp" "${mat[@]}" \
        -var mikamiWall "$wl" -var liquidByWeight "$bw" > "$dir/screen.settle" 2>&1) &
    local pid=$! nsteps last="" step
    nsteps=$("$BED_PY" -c "print(round($BED_TSETTLE/$(bed_settle_dt)))")
    # progress from the log's thermo lines (step atoms ke zmean zmax cpu), every 15 s
    while kill -0 "$pid" 2>/dev/null; do
        sleep 15 & wait $! 2>/dev/null || true
        # (no log yet, when LIGGGHTS did not start: no step, and the failure is reported below)
        step=$(awk '$1 ~ /^[0-9]+$/ && NF >= 6 {s = $1} END {print s}' "$dir/log.settle" 2>/dev/null || true)
        if [ -n "$step" ] && [ "$step" != "$last" ]; then
            echo "[settle] DEM step $step of $nsteps ($("$BED_PY" -c "print(round(100*$step/$nsteps))") %)"
            last=$step
        fi
    done
    wait "$pid" || bed_die "settling failed, see $dir/log.settle; its last output:
$(tail -n 5 "$dir/screen.settle" 2>/dev/null)"
    grep -q "^settled:" "$dir/log.settle" || bed_die "settling did not finish, see $dir/log.settle"
    grep "^settled:" "$dir/log.settle" | sed 's/^/[settle] /'
    echo "$key" > "$dir/settled.key"
    exec {lockfd}>&-
}

# bed_record <rundir> <variant> <phi> <phi2> <convention> <gas time>: every input of one
# run as <rundir>/inputs.json (the report copies it into summary.json)
bed_record() {
    "$BED_PY" "$CFDDEM_ROOT/tools/cfddem/case/parameters.py" record "$1" variant="$2" \
        nParticles="$BED_N" particleDiameter="$BED_D" particleDensity="$BED_RHO" \
        bedSize="$BED_LX $BED_LY $BED_LZ" cells="${BED_CELLS:-}" gasVelocity="${BED_U:-}" \
        liquidContent="$3 $4" bridgeConvention="$5" bridgeKeywords="$( [ -n "$5" ] && bed_conventions)" \
        settleTime="$BED_TSETTLE" settleTimeStep="$(bed_settle_dt)" gasTime="$6" demTimeStep="$BED_DT" \
        couplingInterval="$(sed -n 's/^ *couplingInterval *\([0-9][0-9]*\);.*/\1/p' "$1/constant/couplingProperties")" \
        smoothingLength="$(sed -n 's/^ *smoothingLength *\([^;]*\);.*/\1/p' "$1/constant/couplingProperties")" \
        normalStiffness="${BED_KN:-}" dampingNormal="${BED_GN:-}" friction="${BED_MU:-}" \
        dumpSteps="$BED_DUMP" vtkSteps="$BED_VTK" laceyBlock="$BED_BLOCK" \
        caseParameters="${BED_PARAMETERS:-}" settledBed="$(bed_settle_dir)" \
        || bed_die "could not write $1/inputs.json"
}

# bed_run_inputs <rundir>: the bed, settling, DEM step, gas time (BED_TGAS_RUN) and Lacey
# block a run was made with (its inputs.json), for a report of a run made earlier or by hand
# in a --prepare folder: the case's caseParameters may have changed since, or the run was
# --short.  A run folder without inputs.json keeps the case's values
bed_run_inputs() {
    local f=$1/inputs.json vars
    [ -f "$f" ] || return 0
    vars=$("$BED_PY" - "$f" <<'PY'
import json, shlex, sys
d = json.load(open(sys.argv[1]))
names = {"nParticles": "BED_N", "particleDiameter": "BED_D", "particleDensity": "BED_RHO",
         "settleTime": "BED_TSETTLE", "settleTimeStep": "BED_SETTLE_DT", "demTimeStep": "BED_DT",
         "gasTime": "BED_TGAS_RUN", "laceyBlock": "BED_BLOCK"}
for key, var in names.items():
    if d.get(key) not in (None, ""):
        print("%s=%s" % (var, shlex.quote(str(d[key]))))
if d.get("bedSize"):
    print("read -r BED_LX BED_LY BED_LZ <<< %s" % shlex.quote(str(d["bedSize"])))
PY
) || bed_die "cannot read $f"
    eval "$vars"
}

# bed_settle_steps: the DEM step at which the coupled run starts (the end of the settling)
bed_settle_steps() { "$BED_PY" -c "print(round($BED_TSETTLE/$(bed_settle_dt)))"; }

# bed_prepare <case> <rundir> <contact file> <phi> <restart> [endTime] [phi2]
# Make the run folder from the OpenFOAM case, with the coupled DEM script and its parameters
# (phi, phi2: the liquid of atom types 1 and 2; phi2 defaults to phi).
bed_prepare() {
    local case=$1 run=$2 contact=$3 phi=$4 restart=$5 endTime=${6:-} phi2=${7:-$4}
    rm -rf "$run"; mkdir -p "$run/DEM/post"
    cp -r "$case/0" "$case/constant" "$case/system" "$run/"
    [ -f "$case/caseParameters" ] && cp "$case/caseParameters" "$run/"
    cp "$BED_DEM"/*.liggghts "$BED_DEM/in.fluidize" "$run/DEM/"
    local ci
    if [ -n "${BED_CI:-}" ]; then
        # another DEM dt / couplingInterval than the case's: the CFD step follows (dt x ci)
        ci=$BED_CI
        sed -i "s|^\( *couplingInterval *\)[0-9][0-9]*;.*|\1$ci;    // set by Allrun: BED_CI|" "$run/constant/couplingProperties"
        sed -i "s|^deltaT .*|deltaT          $("$BED_PY" -c "print('%g' % ($BED_DT*$ci))");    // set by Allrun: BED_DT x BED_CI|" "$run/system/controlDict"
    fi
    ci=$(sed -n 's/^ *couplingInterval *\([0-9][0-9]*\);.*/\1/p' "$run/constant/couplingProperties")
    [ -n "$ci" ] || bed_die "$case/constant/couplingProperties: no couplingInterval entry"
    bed_run_parameters "$restart" "$contact" "$phi" "$phi2" "$ci" > "$run/DEM/run-parameters.liggghts"
    # what settled the bed the run starts from (bed_continue_check compares it)
    [ ! -f "$(dirname "$restart")/settled.key" ] || cp "$(dirname "$restart")/settled.key" "$run/DEM/settled.key"
    [ -z "$endTime" ] || sed -i "s/^endTime .*/endTime         $endTime;/" "$run/system/controlDict"
    (cd "$run" && blockMesh > log.blockMesh 2>&1) || bed_die "blockMesh failed, see $run/log.blockMesh"
    # ParaView: open <run>/<name>.foam (gas) and DEM/post/particles.vtk.series (particles, written
    # by the monitor), both on the gas time
    : > "$run/$(basename "$run").foam"
}

# bed_run_parameters <restart> <contact file> <phi> <phi2> <couplingInterval>: the run's
# DEM/run-parameters.liggghts (what in.fluidize reads of the case and the options)
bed_run_parameters() {
    local restart=$1 contact=$2 phi=$3 phi2=$4 ci=$5
    cat <<PAR
# written by Allrun (cases/common/bedcase.sh)
variable restart          string $restart
variable Lx               equal $BED_LX
variable Ly               equal $BED_LY
variable contact          string $contact
variable phi              equal $phi
variable phi2             equal $phi2
variable particleRadius   equal $("$BED_PY" -c "print('%.12g' % ($BED_D/2))")
variable particleDensity  equal $BED_RHO
variable dt               equal $BED_DT
variable couplingInterval equal $ci
variable dumpEvery        equal $BED_DUMP
variable vtkEvery         equal $BED_VTK
variable mikamiOverlap    string $(bed_conventions | cut -d' ' -f1)
variable mikamiGap        string $(bed_conventions | cut -d' ' -f2)
variable mikamiWall       string $(bed_conventions | cut -d' ' -f3)
variable liquidByWeight   equal $(bed_conventions | cut -d' ' -f4)
PAR
    if [ -n "${BED_KN:-}" ]; then
        # the case's own contact (materials.liggghts keeps an index variable given before)
        printf 'variable kn               index %s\nvariable gn               index %s\nvariable mu               index %s\n' \
            "$BED_KN" "$BED_GN" "$BED_MU"
    fi
}

# bed_prepared <folder> <variant>...: after --prepare, how to run the prepared folders by hand
bed_prepared() {
    local dir=$1; shift
    echo "[prepare] run folders ready, each a complete case (mesh, DEM/in.fluidize and its parameters, the settled bed):"
    for v in "$@"; do echo "    $dir/$v"; done
    echo "[prepare] by hand, in one of them:  cfdDemFoam > log.cfdDemFoam 2>&1"
    echo "[prepare]   or in parallel:         decomposePar && mpirun -np 2 cfdDemFoam -parallel > log.cfdDemFoam 2>&1"
    echo "[prepare]   the particles: DEM/post/dump*.liggghts (LIGGGHTS dumps), DEM/post/particles_*.vtk (ParaView)"
}

# bed_checkpoint <rundir>: the latest complete checkpoint of a run folder, as "time step"
# (time folder with liggghts.restart and cfdDemState, or with cfdDemState of an emptied bed);
# "0 <settled step>" when there is none
bed_checkpoint() {
    local run=$1 t best="" step
    for t in $(cd "$run" && ls -d [0-9]* 2>/dev/null | sort -g); do
        [ "$t" = 0 ] && continue
        [ -f "$run/$t/cfdDemState" ] || continue
        if [ -f "$run/$t/liggghts.restart" ] || grep -q "^particles *0;" "$run/$t/cfdDemState"; then best=$t; fi
    done
    if [ -z "$best" ]; then echo "0 $(bed_settle_steps)"; return; fi
    step=$(sed -n 's/^demStep *\([0-9]*\);.*/\1/p' "$run/$best/cfdDemState")
    echo "$best $step"
}

# bed_continue <rundir>: make a killed (or finished) run folder continue from its latest
# complete checkpoint: what the killed run wrote after it (a half-written time folder,
# particle dumps and VTK files of later steps) is moved to <rundir>/incomplete/, the DEM log
# is kept as log.liggghts.<n>.  Prints the checkpoint's "time step".
bed_continue() {
    local run=$1 t step f s n
    [ -f "$run/system/controlDict" ] || bed_die "no run to continue in $run (run ./Allrun first)"
    read -r t step <<<"$(bed_checkpoint "$run")"
    mkdir -p "$run/incomplete"
    # time folders, and the function objects' folders of runs started after the checkpoint
    for f in $(cd "$run" && ls -d [0-9]* processor*/[0-9]* postProcessing/*/[0-9]* 2>/dev/null); do
        s=${f##*/}
        if "$BED_PY" -c "import sys; sys.exit(0 if float('$s') > float('$t') else 1)"; then
            mkdir -p "$run/incomplete/$(dirname "$f")"
            mv "$run/$f" "$run/incomplete/$f"
            echo "[continue] $run/$f: written after the checkpoint $t (incomplete), moved to incomplete/" >&2
        fi
    done
    for f in "$run"/DEM/post/dump*.liggghts "$run"/DEM/post/particles_*.vtk; do
        [ -e "$f" ] || continue
        s=$(basename "$f" | sed 's/[^0-9]*\([0-9]*\).*/\1/')
        if [ -n "$s" ] && [ "$((10#$s))" -gt "$step" ]; then mv "$f" "$run/incomplete/"; fi
    done
    n=1; while [ -e "$run/log.liggghts.$n" ]; do n=$((n + 1)); done
    [ -f "$run/log.liggghts" ] && mv "$run/log.liggghts" "$run/log.liggghts.$n"
    sed -i "s/^startFrom .*/startFrom       latestTime;/" "$run/system/controlDict"
    echo "$t $step"
}

# bed_start <case> <rundir> <contact file> <phi> <restart> [endTime] [phi2]: the run folder
# for bed_run: a new one (bed_prepare), or with BED_CONTINUE=1 the killed run continued
# (bed_continue; a given endTime replaces the run's), which the Allrun has checked with
# bed_continue_check, every run before any is continued.  A new run over an earlier one keeps that earlier one in
# <run folder's parent>/previous/ until it completes (bed_run), so a run that fails at its
# start loses nothing.  Sets BED_RESUME to the checkpoint's DEM step (empty for a new run):
# bed_run ... "$BED_RESUME"
bed_start() {
    local case=$1 run=$2 t step
    BED_RESUME=""
    if [ "${BED_CONTINUE:-0}" = 1 ]; then
        read -r t step <<<"$(bed_continue "$run")"
        echo "[continue] $run: from its checkpoint at t = $t s of gas (DEM step $step)"
        [ -z "${6:-}" ] || sed -i "s/^endTime .*/endTime         $6;/" "$run/system/controlDict"
        BED_RESUME=$step
    else
        [ ! -d "$run" ] || bed_keep_previous "$run"
        bed_prepare "$@"
    fi
}

# bed_previous <rundir>: where a new run keeps the earlier run of <rundir>
bed_previous() { echo "$(dirname "$1")/previous/$(basename "$1")"; }

# bed_keep_previous <rundir>: move the run in <rundir> to bed_previous.  A complete run
# kept there already stays when this one is unfinished (no checkpoint, or killed before its
# end: a new run was asked for instead of --continue), and this one is removed
bed_keep_previous() {
    local run=$1 prev t step end
    prev=$(bed_previous "$run")
    read -r t step <<<"$(bed_checkpoint "$run")"
    end=$(sed -n 's/^endTime *\([0-9.eE+-]*\);.*/\1/p' "$run/system/controlDict" 2>/dev/null)
    if [ -d "$prev" ] && ! "$BED_PY" -c "import sys; sys.exit(0 if float('$t') >= float('${end:-inf}') * (1 - 1e-9) else 1)"; then
        rm -rf "$run"
        echo "[case] $run was unfinished (checkpoint t = $t s of ${end:-?} s): removed; the earlier run stays in $prev until this one completes"
        return 0
    fi
    rm -rf "$prev"; mkdir -p "$(dirname "$prev")"
    mv "$run" "$prev"
    echo "[case] the earlier run of $run is kept in $prev until this one completes"
}

# bed_continue_check <case> <rundir> <contact file> <phi> <restart> [endTime] [phi2]: stop
# unless <rundir> holds a run made from what the case and the options give now: its DEM
# parameters (dt, couplingInterval, liquid, contact, the settled bed), its caseParameters
# (all but gasTime, which a continued run may extend) and the case's files it uses (0/,
# constant/, system/ less the run's end and decomposition; in.fluidize less its processors
# grid, materials and the contact file) and the settling of its bed (bed_settle_key). A
# continued run keeps the inputs it started with; anything else would run one set of inputs
# and report another.  An Allrun of several runs checks them all before it continues any
# (and before settling).
bed_continue_check() {
    local case=$1 run=$2 contact=$3 phi=$4 restart=$5 phi2=${7:-$4} ci diffs rc=0 skip='^$'
    [ -d "$run" ] || bed_die "--continue: there is no run to continue in $run (start it without --continue; options that name the run folder, such as --phi or --convention, must be those of the first run)"
    [ -f "$run/DEM/run-parameters.liggghts" ] || bed_die "--continue: $run has no DEM/run-parameters.liggghts: not a run folder made by Allrun"
    # a new run that failed before its first checkpoint, with the earlier run kept aside:
    # that earlier run is what a user means to go on with
    local prev_run prev_cp=0
    prev_run=$(bed_previous "$run")
    [ ! -d "$prev_run" ] || prev_cp=$(bed_checkpoint "$prev_run" | cut -d' ' -f1)
    if [ "$prev_cp" != 0 ] && [ "$(bed_checkpoint "$run" | cut -d' ' -f1)" = 0 ]; then
        bed_die "--continue: $run is a new run that stopped before its first checkpoint (see its log.cfdDemFoam); the earlier run is kept in $prev_run (checkpoint $prev_cp s). To go on with the earlier run: rm -rf '$run' && mv '$prev_run' '$run', then --continue again; to start afresh, leave out --continue"
    fi
    # a new end must not lie before the checkpoint: the run would do nothing and record the
    # new end as its gas time (at the checkpoint itself: a finished run's options given again)
    if [ -n "${6:-}" ]; then
        local tcp
        read -r tcp _ <<<"$(bed_checkpoint "$run")"
        "$BED_PY" -c "import sys; sys.exit(0 if float(sys.argv[1]) >= float(sys.argv[2]) * (1 - 1e-9) else 1)" "$6" "${tcp:-0}" \
            || bed_die "--continue to $6 s of gas: $run is at its checkpoint of $tcp s already; a continued run cannot end before it (a longer time, or none: it ends where it was to end)"
    fi
    ci=${BED_CI:-$(sed -n 's/^ *couplingInterval *\([0-9][0-9]*\);.*/\1/p' "$case/constant/couplingProperties")}
    # a dry contact reads no bridge keywords: those lines do not make the run
    [ "$contact" != contact.liggghts ] || skip='^variable *(mikami|liquidByWeight)'
    # the settled bed's path changes when the case folder is moved or copied: with the
    # run's settled.key, compared below, the bed is compared by what settled it, not where
    # it lies (the run's path is brought up to date at the end)
    [ ! -f "$run/DEM/settled.key" ] || skip="$skip|^variable +restart "
    local params
    params=$(bed_run_parameters "$restart" "$contact" "$phi" "$phi2" "$ci")
    diffs=$( { diff <(grep -Ev "$skip" <<<"$params") \
                    <(grep -Ev "$skip" "$run/DEM/run-parameters.liggghts") || true; } \
            | sed -n 's/^< \(.*\)/        now:         \1/p; s/^> \(.*\)/        the run has: \1/p')
    [ -z "$diffs" ] || diffs="    $run/DEM/run-parameters.liggghts (the options and caseParameters of the DEM):
$diffs
"
    # the settling of the bed the run started from (a run made before runs kept it has none)
    local key
    key=$(bed_settle_key) || exit 1
    if [ -f "$run/DEM/settled.key" ] && [ "$(cat "$run/DEM/settled.key")" != "$key" ]; then
        diffs+="    $run/DEM/settled.key (the settling: its parameters and the scripts in.settle, materials.liggghts, ${BED_SETTLE_CONTACT:-contact.liggghts} without comments):
        now:         $key
        the run has: $(cat "$run/DEM/settled.key")
"
    fi
    local more
    more=$("$BED_PY" "$CFDDEM_ROOT/tools/cfddem/case/parameters.py" continuable "$case" "$run" "$BED_DEM" "$contact") || rc=$?
    [ "$rc" -le 1 ] || bed_die "--continue: cannot compare $run with the case (see above)"
    diffs+=$more
    [ -z "$diffs" ] || bed_die "--continue: $run was started from other inputs than the case and the options give now:
$diffs
    a continued run keeps the inputs it started with: undo the change (or give the first run's options), or start afresh without --continue (the earlier run is then kept in $(bed_previous "$run") until the new one completes)"
    # the same settled bed (by its key) at another path: the case folder was moved
    local now
    now=$(grep -E '^variable +restart ' <<<"$params")
    if ! grep -qxF "$now" "$run/DEM/run-parameters.liggghts"; then
        local tmp="$run/DEM/run-parameters.liggghts.tmp"
        LINE=$now awk '/^variable +restart /{print ENVIRON["LINE"]; next} {print}' "$run/DEM/run-parameters.liggghts" > "$tmp" \
            && mv "$tmp" "$run/DEM/run-parameters.liggghts"
        echo "[case] $run: its settled bed (the same, by its key) is now $restart: the case folder (or BED_SETTLED_ROOT) was moved; DEM/run-parameters.liggghts updated"
    fi
}

# bed_monitor <rundir> <label> <t_end> [pid] [resume step]: the particle dumps of a run as
# rows of <rundir>/postProcessing/particles.csv, with progress lines; following the solver
# process <pid> while it runs, or (no pid) the dumps there are, once: a run made by hand
bed_monitor() {
    local run=$1 label=$2 tend=$3 pid=${4:-} resume=${5:-} col rho
    rho=$(bed_gas_density "$run") || return 1
    # gas column whose weight is subtracted from the pressure drop: height less solid volume / base
    col=$("$BED_PY" -c "print($BED_LZ - $BED_N*3.14159265358979*$BED_D**3/6/($BED_LX*$BED_LY))")
    # shellcheck disable=SC2086
    "$BED_PY" "$CFDDEM_ROOT/tools/cfddem/post/monitor.py" "$run" --label "$label" \
        --t-start "$BED_TSETTLE" --step0 "$(bed_settle_steps)" --dt "$BED_DT" --t-gas "$BED_TSETTLE" --t-end "$tend" --block $BED_BLOCK \
        --box 0 "$BED_LX" 0 "$BED_LY" 0 "$BED_LZ" --gas-column "$col" --density "$BED_RHO" --rho-gas "$rho" \
        ${pid:+--pid "$pid" --poll 5} ${resume:+--resume-step "$resume"}
}

# bed_run <rundir> <label> <t_end> [resume step]: cfdDemFoam in <rundir> with the monitor
# printing progress (t_end: simulated end time including settling, for the ETA); with a
# resume step (bed_continue) the run continues its checkpoint and the monitor its
# particles.csv (rows up to that step kept, later ones made anew); returns the solver's status
bed_run() {
    local run=$1 label=$2 tend=$3 resume=${4:-}
    # BED_NP > 1: in parallel (the run folder decomposed: processor*/); a decomposed run
    # folder (decomposePar and mpirun by hand) continues on as many ranks as it has
    local solver=(cfdDemFoam) np=${BED_NP:-}
    if [ -z "$np" ] && [ -n "$resume" ] && [ -d "$run/processor0" ]; then
        np=$(cd "$run" && ls -d processor[0-9]* | wc -l)
        echo "[$label] $run is decomposed: continued on $np ranks (mpirun -np $np cfdDemFoam -parallel)"
    fi
    [ "${np:-1}" -gt 1 ] && solver=(mpirun -np "$np" cfdDemFoam -parallel)
    if [ -n "$resume" ]; then
        { echo; echo "// ---- continued from its latest checkpoint (DEM step $resume), $(date)"; } >> "$run/log.cfdDemFoam"
        (cd "$run" && exec "${solver[@]}" >> log.cfdDemFoam 2>&1) &
    else
        (cd "$run" && exec "${solver[@]}" > log.cfdDemFoam 2>&1) &
    fi
    local pid=$! mon=0
    bed_monitor "$run" "$label" "$tend" "$pid" "$resume" || mon=$?
    if [ "$mon" = 130 ]; then
        # Ctrl-C ended the monitor: the solver is stopped too, if it runs on
        kill -TERM "$pid" 2>/dev/null || true
        wait "$pid" 2>/dev/null || true
        local cp
        cp=$(bed_checkpoint "$run" | cut -d' ' -f1)
        if [ "$cp" = 0 ]; then
            echo "[$label] interrupted: the solver is stopped, before the run's first checkpoint: run ./Allrun again (without --continue)" >&2
        else
            echo "[$label] interrupted: the solver is stopped; its last complete checkpoint is at $cp s of gas: ./Allrun --continue with the same options goes on from it" >&2
        fi
        return 130
    fi
    local rc=0
    wait "$pid" || rc=$?
    local prev
    prev=$(bed_previous "$run")
    if [ $rc -ne 0 ]; then
        echo "[$label] cfdDemFoam failed (exit $rc); last lines of $run/log.cfdDemFoam:" >&2
        tail -n 15 "$run/log.cfdDemFoam" >&2
        echo "[$label] (the files named there are the run's copies of the case's: change them in the case)" >&2
        [ ! -d "$prev" ] || echo "[$label] the earlier run is kept in $prev" >&2
    elif [ -d "$prev" ] && [ "$(bed_checkpoint "$run" | cut -d' ' -f1)" != 0 ]; then
        # completed with a checkpoint of its own: the earlier run is no longer needed
        rm -rf "$prev"; rmdir "$(dirname "$prev")" 2>/dev/null || true
        echo "[$label] completed: the earlier run kept in $prev is removed"
    fi
    if [ $rc -eq 0 ] && [ $mon -ne 0 ]; then
        # the run is whole, its time series is not: not a success
        echo "[$label] the run completed, but its monitor stopped with exit $mon (see above): $run/postProcessing/particles.csv may lack rows; the dumps in $run/DEM/post/ are whole (./Allrun --report of the quickstart and of cases copied from it, or tools/cfddem/post/monitor.py, makes the file again from them)" >&2
        rc=1
    fi
    return $rc
}
