# The seed paper's bed cases, fluidized-bed-dry and fluidized-bed-wet: their parameters are
# in each case's caseParameters (Table I plus the documented choices the paper does not
# state: 4 mm cells = 4 d, cell/particle volume 122; 2 x 2 x 2 cells = 8 mm Lacey blocks;
# k_n 640 N/m; settled 0.5 s with no gas, then gas at 1.6 m/s; DEM dt 1e-5 s,
# couplingInterval 20, a CFD step of 2e-4 s, where the paper's DEM step is 1e-6 s). The
# settling (LIGGGHTS alone, mostly a packed bed) runs at settleTimeStep, 10 steps per
# collision: an initial condition. Every coupled run, at whatever dt, starts from this one
# settled bed.
#
# paper_set_dt <dt> [ci]: another DEM dt of the coupled run than caseParameters'; the
# couplingInterval (default: the CFD step of caseParameters stays); the particle dumps and
# VTK files keep their intervals in simulated time (dumpInterval, vtkInterval).
# The whole-run speed-versus-error study (docs/performance.md) chose dt 1e-5 s, CFD step 2e-4 s.
paper_set_dt() {
    local cfd
    cfd=$("$BED_PY" -c "print($BED_DT*$BED_CI)")
    BED_DT=$1
    BED_CI=${2:-$("$BED_PY" -c "print(max(1, round($cfd/$1)))")}
    BED_DUMP=$("$BED_PY" -c "print(max(1, round($BED_DUMP_S/$1)))")
    BED_VTK=$("$BED_PY" -c "print(max(1, round($BED_VTK_S/$1)))")
}

# paper_options "$@": the options every paper Allrun takes; sets PAPER_END (fluidization
# time, empty: the case's endTime) and PAPER_REST (the arguments it did not know);
# --continue: continue the runs in run/ from their latest checkpoints (BED_CONTINUE=1)
paper_options() {
    PAPER_END="" PAPER_REST=()
    local dt="" ci=""
    bed_check_repeats "$@"
    while [ $# -gt 0 ]; do
        case $1 in
            --end) [ $# -ge 2 ] || bed_die "--end needs a time [s]"; bed_check_time --end "$2"; PAPER_END=$2; shift 2 ;;
            --dt)  [ $# -ge 2 ] || bed_die "--dt needs a DEM time step [s]"; dt=$2; shift 2 ;;
            --ci)  [ $# -ge 2 ] || bed_die "--ci needs a couplingInterval"; ci=$2; shift 2 ;;
            --continue) BED_CONTINUE=1; shift ;;
            --prepare) BED_PREPARE=1; shift ;;
            *) PAPER_REST+=("$1"); shift ;;
        esac
    done
    if [ -n "$dt" ]; then
        "$BED_PY" -c "import sys; d=float('$dt'); sys.exit(0 if 0 < d <= 2e-5 else 1)" 2>/dev/null \
            || bed_die "--dt $dt: the DEM time step must be a number in (0, 2e-5] s (a collision lasts 1.0e-4 s at the cases' k_n of 640 N/m)"
        paper_set_dt "$dt" "$ci"
    elif [ -n "$ci" ]; then
        paper_set_dt "$BED_DT" "$ci"
    fi
    [[ "$BED_CI" =~ ^[1-9][0-9]*$ ]] || bed_die "--ci $BED_CI: the couplingInterval must be a positive integer"
    [ -z "$PAPER_END" ] || bed_check_cfd_steps --end "$PAPER_END"
}

# paper_report <out> <label case>...: plots, snapshots like Figs. 1-2, mixing times
paper_report() {
    local out=$1; shift
    local runs=()
    while [ $# -gt 1 ]; do runs+=(--run "$1" "$2"); shift 2; done
    local tend W_A
    tend=$(sed -n 's/^endTime *\([0-9.eE+-]*\);.*/\1/p' "${runs[2]}/system/controlDict")
    W_A=$(bed_weight_per_area "${runs[2]}")
    "$BED_PY" "$CFDDEM_ROOT/tools/cfddem/post/report.py" "${runs[@]}" --out "$out" \
        --dt "$BED_DT" --t-start "$BED_TSETTLE" --step0 "$(bed_settle_steps)" --t-fluidize "$BED_TSETTLE" --weight-per-area "$W_A" --zmax "$("$BED_PY" -c "print(0.25*$BED_LZ/0.8)")" \
        --snapshots $("$BED_PY" -c "t0=$BED_TSETTLE;T=$tend;print(*[round(t0+f*T,3) for f in (0,0.05,0.1,0.25,0.5,1.0)])")
}
