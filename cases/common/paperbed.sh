# The seed paper's bed (Table I), shared by fluidized-bed-dry and fluidized-bed-wet.
#   25,000 spheres, d = 1.0 mm, 2500 kg/m3, in a 64 x 8 x 800 mm bed; 16 x 2 x 200 cells of
#   4 mm (the paper gives no cell size: 4 mm = 4 d is the usual CFD-DEM choice, cell/particle
#   volume 122, and 2 x 2 x 2 cells = 8 mm Lacey blocks as the paper's group used);
#   settled 0.5 s with no gas, then gas at 1.6 m/s; DEM dt 1e-6 s, couplingInterval 100.
BED_N=25000 BED_LX=0.064 BED_LY=0.008 BED_LZ=0.8
BED_DT=1e-6 BED_TSETTLE=0.5
BED_BLOCK="0.008 0.008 0.008"
BED_DUMP=20000 BED_VTK=100000      # particle dumps every 0.02 s, VTK every 0.1 s

# paper_report <out> <label case>...: plots, snapshots like Figs. 1-2, mixing times
paper_report() {
    local out=$1; shift
    local runs=()
    while [ $# -gt 1 ]; do runs+=(--run "$1" "$2"); shift 2; done
    local tend W_A
    tend=$(sed -n 's/^endTime *\([0-9.eE+-]*\);.*/\1/p' "${runs[2]}/system/controlDict")
    W_A=$("$BED_PY" -c "print($BED_N*2500*3.14159265358979*1e-9/6*9.81*(1-1.205/2500)/($BED_LX*$BED_LY))")
    "$BED_PY" "$CFDDEM_ROOT/tools/cfddem_post/report.py" "${runs[@]}" --out "$out" \
        --dt "$BED_DT" --t-fluidize "$BED_TSETTLE" --weight-per-area "$W_A" --zmax 0.2 \
        --snapshots $("$BED_PY" -c "t0=$BED_TSETTLE;T=$tend;print(*[round(t0+f*T,3) for f in (0,0.05,0.1,0.25,0.5,1.0)])")
}
