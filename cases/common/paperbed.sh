# The seed paper's bed (Table I), shared by fluidized-bed-dry and fluidized-bed-wet.
#   25,000 spheres, d = 1.0 mm, 2500 kg/m3, in a 64 x 8 x 800 mm bed; 16 x 2 x 200 cells of
#   4 mm (the paper gives no cell size: 4 mm = 4 d is the usual CFD-DEM choice, cell/particle
#   volume 122, and 2 x 2 x 2 cells = 8 mm Lacey blocks as the paper's group used);
#   settled 0.5 s with no gas, then gas at 1.6 m/s; DEM dt 1e-6 s, couplingInterval 100.
# The settling (LIGGGHTS alone, mostly a packed bed: 4.2e6 particle-steps/s on one core) runs
# at dt 5e-6 s, 18 steps per collision: at 1e-6 s it would take about 50 min of one core (measured: 601 s for 1e5 steps at 5e-6 s) for an
# initial condition. Every coupled run, at whatever dt, starts from this one settled bed.
BED_N=25000 BED_LX=0.064 BED_LY=0.008 BED_LZ=0.8
BED_TSETTLE=0.5 BED_SETTLE_DT=5e-6  # the settling runs at dt 5e-6 s whatever the coupled dt (see below)
BED_BLOCK="0.008 0.008 0.008"

# paper_set_dt <dt> [ci]: DEM dt of the coupled run; couplingInterval (default: the CFD step
# stays 1e-4 s); particle dumps every 0.02 s and VTK every 0.1 s of simulated time whatever dt.
# The README's speed-versus-error study chose dt 5e-6 s (couplingInterval 20).
paper_set_dt() {
    BED_DT=$1
    BED_CI=${2:-$("$BED_PY" -c "print(max(1, round(1e-4/$1)))")}
    BED_DUMP=$("$BED_PY" -c "print(round(0.02/$1))")
    BED_VTK=$("$BED_PY" -c "print(round(0.1/$1))")
}
paper_set_dt 1e-6 100

# paper_options "$@": the options every paper Allrun takes; sets PAPER_END (fluidization
# time, empty: the case's endTime) and PAPER_REST (the arguments it did not know);
# --continue: continue the runs in run/ from their latest checkpoints (BED_CONTINUE=1)
paper_options() {
    PAPER_END="" PAPER_REST=()
    local dt="" ci=""
    while [ $# -gt 0 ]; do
        case $1 in
            --end) [ $# -ge 2 ] || bed_die "--end needs a time [s]"; PAPER_END=$2; shift 2 ;;
            --dt)  [ $# -ge 2 ] || bed_die "--dt needs a DEM time step [s]"; dt=$2; shift 2 ;;
            --ci)  [ $# -ge 2 ] || bed_die "--ci needs a couplingInterval"; ci=$2; shift 2 ;;
            --continue) BED_CONTINUE=1; shift ;;
            *) PAPER_REST+=("$1"); shift ;;
        esac
    done
    if [ -n "$dt" ]; then
        "$BED_PY" -c "import sys; d=float('$dt'); sys.exit(0 if 0 < d <= 2e-5 else 1)" 2>/dev/null \
            || bed_die "--dt $dt: the DEM time step must be a number in (0, 2e-5] s (collision time 9e-5 s)"
        paper_set_dt "$dt" "$ci"
    elif [ -n "$ci" ]; then
        paper_set_dt "$BED_DT" "$ci"
    fi
    [[ "$BED_CI" =~ ^[1-9][0-9]*$ ]] || bed_die "--ci $BED_CI: the couplingInterval must be a positive integer"
}

# paper_report <out> <label case>...: plots, snapshots like Figs. 1-2, mixing times
paper_report() {
    local out=$1; shift
    local runs=()
    while [ $# -gt 1 ]; do runs+=(--run "$1" "$2"); shift 2; done
    local tend W_A
    tend=$(sed -n 's/^endTime *\([0-9.eE+-]*\);.*/\1/p' "${runs[2]}/system/controlDict")
    W_A=$("$BED_PY" -c "print($BED_N*2500*3.14159265358979*1e-9/6*9.81*(1-1.205/2500)/($BED_LX*$BED_LY))")
    "$BED_PY" "$CFDDEM_ROOT/tools/cfddem_post/report.py" "${runs[@]}" --out "$out" \
        --dt "$BED_DT" --t-start "$BED_TSETTLE" --step0 "$(bed_settle_steps)" --t-fluidize "$BED_TSETTLE" --weight-per-area "$W_A" --zmax 0.25 \
        --snapshots $("$BED_PY" -c "t0=$BED_TSETTLE;T=$tend;print(*[round(t0+f*T,3) for f in (0,0.05,0.1,0.25,0.5,1.0)])")
}
