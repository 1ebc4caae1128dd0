// liggghts-mikami: Debian's LIGGGHTS 3.8 with the Mikami liquid-bridge plugin
// linked in.  Same command line as `liggghts` (e.g. liggghts-mikami -in in.script,
// also under mpirun).  The plugin registers itself when the library loads; the
// call below references it so the linker keeps the library.
#include <mpi.h>
#include "lammps.h"
#include "input.h"

extern "C" int cfddem_mikami_plugin_version();

int main(int argc, char **argv)
{
    MPI_Init(&argc, &argv);
    if (cfddem_mikami_plugin_version() < 1) {
        MPI_Finalize();
        return 1;
    }
    LAMMPS_NS::LAMMPS *lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
    lmp->input->file();
    delete lmp;
    MPI_Finalize();
    return 0;
}
