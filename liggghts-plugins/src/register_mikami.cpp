/* ----------------------------------------------------------------------
    Registration of cohesion mikami into Debian's binary LIGGGHTS 3.8 at
    library load (static initializer; no MPI, no LAMMPS instance touched):
      - the model name "mikami" with its id in the contact-model factory,
      - the compiled pair/wall styles (mikami_styles.h),
      - for every other combination of the library's models with mikami a
        style that stops with a message listing the supported ones.
    cfddem_mikami_plugin_version() is the exported symbol a program calls (or
    references) so that the linker keeps this library.
---------------------------------------------------------------------- */

#include "mikami_styles.h"
#include "error.h"

#include <cstring>
#include <string>
#include <vector>

extern "C" __attribute__((visibility("default"))) int cfddem_mikami_plugin_version()
{
    return 1;
}

namespace
{
using namespace LIGGGHTS::ContactModels;

std::string normalName(int id)
{
    if (id == NORMAL_OFF) return "off";
#define NORMAL_MODEL(I, NAME, C) if (id == C) return #NAME;
#include "style_normal_model.h"
#undef NORMAL_MODEL
    return "?";
}
std::string tangentialName(int id)
{
    if (id == TANGENTIAL_OFF) return "off";
#define TANGENTIAL_MODEL(I, NAME, C) if (id == C) return #NAME;
#include "style_tangential_model.h"
#undef TANGENTIAL_MODEL
    return "?";
}
std::string rollingName(int id)
{
    if (id == ROLLING_OFF) return "off";
#define ROLLING_MODEL(I, NAME, C) if (id == C) return #NAME;
#include "style_rolling_model.h"
#undef ROLLING_MODEL
    return "?";
}
std::string surfaceName(int id)
{
#define SURFACE_MODEL(I, NAME, C) if (id == C) return #NAME;
#include "style_surface_model.h"
#undef SURFACE_MODEL
    return "?";
}

void stopUnsupported(LAMMPS_NS::LAMMPS *lmp, int64_t hash)
{
    const int mask = (1 << 6) - 1;
    const std::string msg = "cohesion mikami is not compiled for model " + normalName(hash & mask)
        + " tangential " + tangentialName((hash >> 6) & mask)
        + " rolling_friction " + rollingName((hash >> 18) & mask)
        + " surface " + surfaceName((hash >> 24) & mask)
        + ". Supported: " + CfdDem::SUPPORTED;
    lmp->error->all(FLERR, msg.c_str());
}

LIGGGHTS::PairStyles::IGranularPairStyle *unsupportedPair(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::PairGran *, int64_t hash)
{ stopUnsupported(lmp, hash); return 0; }

LIGGGHTS::Walls::IGranularWall *unsupportedWall(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::FixWallGran *, int64_t hash)
{ stopUnsupported(lmp, hash); return 0; }

bool supported(int normal, int tangential, int rolling, int surface)
{
    return (normal == HOOKE || normal == HOOKE_STIFFNESS)
        && (tangential == TANGENTIAL_HISTORY || tangential == TANGENTIAL_NO_HISTORY)
        && (rolling == ROLLING_OFF || rolling == ROLLING_CDT || rolling == ROLLING_EPSD2)
        && surface == SURFACE_DEFAULT;
}

struct RegisterMikami
{
    RegisterMikami()
    {
        Factory::instance().addCohesionModel("mikami", COHESION_MIKAMI);
        CfdDem::registerHooke();
        CfdDem::registerHookeStiffness();

        std::vector<int> normals(1, NORMAL_OFF), tangentials(1, TANGENTIAL_OFF),
                         rollings(1, ROLLING_OFF), surfaces;
#define NORMAL_MODEL(I, NAME, C) normals.push_back(C);
#include "style_normal_model.h"
#undef NORMAL_MODEL
#define TANGENTIAL_MODEL(I, NAME, C) tangentials.push_back(C);
#include "style_tangential_model.h"
#undef TANGENTIAL_MODEL
#define ROLLING_MODEL(I, NAME, C) rollings.push_back(C);
#include "style_rolling_model.h"
#undef ROLLING_MODEL
#define SURFACE_MODEL(I, NAME, C) surfaces.push_back(C);
#include "style_surface_model.h"
#undef SURFACE_MODEL

        for (size_t n = 0; n < normals.size(); ++n)
        for (size_t t = 0; t < tangentials.size(); ++t)
        for (size_t r = 0; r < rollings.size(); ++r)
        for (size_t s = 0; s < surfaces.size(); ++s)
        {
            if (supported(normals[n], tangentials[t], rollings[r], surfaces[s])) continue;
            const int64_t hash = int64_t(normals[n]) | (int64_t(tangentials[t]) << 6)
                | (int64_t(COHESION_MIKAMI) << 12) | (int64_t(rollings[r]) << 18) | (int64_t(surfaces[s]) << 24);
            LIGGGHTS::PairStyles::Factory::instance().addStyle("gran", hash, &unsupportedPair);
            LIGGGHTS::Walls::Factory::instance().addStyle("gran", hash, &unsupportedWall);
        }
    }
};

RegisterMikami registerMikami;
}

void CfdDem::refuseKeywordWithoutValue(LAMMPS_NS::LAMMPS *lmp, int nargs, char **args, const char *command)
{
    if (nargs < 1 || strncmp(args[nargs - 1], "mikami_", 7) != 0) return;
    const std::string msg = std::string(command) + ": cohesion mikami keyword " + args[nargs - 1]
        + " needs a value (the keywords and their values: liggghts-plugins/README.md)";
    lmp->error->all(FLERR, msg.c_str());
}
