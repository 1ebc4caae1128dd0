# case_usage <Allrun> <its arguments>: with --help or -h among them, print the Allrun's
# first comment (its usage) and exit 0, before anything is read or written. Shared by the
# bed cases (bedcase.sh) and the validation cases (validationcase.sh)
case_usage() {
    local script=$1 a; shift
    for a in "$@"; do
        case $a in
            --help|-h) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$script"; exit 0 ;;
        esac
    done
}
