# Shared by the validation cases' Allrun (packed-bed, single-sphere, fluidization-curve):
# their options are read before anything of an earlier run is removed.
. "$CFDDEM_ROOT/cases/common/usage.sh"

# vc_options <Allrun> <option>... -- <the Allrun's arguments>: --help or -h prints the
# Allrun's first comment (its usage) and exits 0; an argument not among the options stops
# with exit 1, naming it, before Allclean
vc_options() {
    local script=$1 a; shift
    local known=()
    while [ $# -gt 0 ] && [ "$1" != "--" ]; do known+=("$1"); shift; done
    shift
    case_usage "$script" "$@"
    local list
    list=$(printf '%s, ' "${known[@]}")
    for a in "$@"; do
        [[ " ${known[*]} " == *" $a "* ]] \
            || { echo "Allrun: ERROR: unknown argument '$a' (use ${list}or --help); nothing was removed" >&2; exit 1; }
    done
}
