# Source this file:  . etc/cfddem.sh
# OpenFOAM (Debian's v1912) finds its etc files through WM_PROJECT_DIR; the project's
# binaries (cfdDemFoam, liggghts-mikami) and the cfddem command are put on PATH.
_cfddem_repo=$(cd "$(dirname "${BASH_SOURCE[0]:-$0}")/.." && pwd)
export WM_PROJECT=OpenFOAM
export WM_PROJECT_VERSION=v1912
export WM_PROJECT_DIR=/usr/share/openfoam
export FOAM_SIGFPE=1            # floating-point exceptions abort: no NaN travels silently
export CFDDEM_ROOT=$_cfddem_repo
export CFDDEM_BUILD=${CFDDEM_BUILD:-$_cfddem_repo/build}
# a relative build folder is meant from here: made absolute (cases run in other folders)
case $CFDDEM_BUILD in /*) ;; *) CFDDEM_BUILD=$(pwd)/$CFDDEM_BUILD ;; esac
case ":$PATH:" in *":$CFDDEM_BUILD/bin:"*) ;; *) export PATH=$CFDDEM_BUILD/bin:$PATH ;; esac
# the package's own command (cfddem sample, cfddem run, ...) after the binaries
case ":$PATH:" in *":$CFDDEM_ROOT:"*) ;; *) export PATH=$PATH:$CFDDEM_ROOT ;; esac
export CFDDEM_PLUGIN=$CFDDEM_BUILD/lib/libliggghts_mikami.so
# Open MPI's shared-memory transport without single-copy (CMA is often not permitted in
# containers; harmless elsewhere). Run-as-root and oversubscription are not set here: the
# test suite and the benchmarks set them for themselves (./cfddem test, ./cfddem bench).
export OMPI_MCA_btl_vader_single_copy_mechanism=none
export CFDDEM_PYTHON=/usr/bin/python3   # Debian's python with numpy/matplotlib
unset _cfddem_repo
