/* ----------------------------------------------------------------------
    The granular pair and wall styles that carry cohesion mikami.  LIGGGHTS
    compiles one class per combination of contact models; Debian's binary
    knows none with mikami, so each supported combination is compiled here
    and added to LIGGGHTS' style factories (see register_mikami.cpp).
---------------------------------------------------------------------- */

#ifndef CFDDEM_MIKAMI_STYLES_H
#define CFDDEM_MIKAMI_STYLES_H

// fix_insert_stream_predefined.h (pulled in by pair_gran_base.h) needs this first
#include "fix_insert_stream.h"
#include "contact_models.h"
#include "pair_gran_base.h"
#include "fix_wall_gran_base.h"
#include "cohesion_model_mikami.h"

namespace CfdDem
{
using namespace LIGGGHTS;
using namespace LIGGGHTS::ContactModels;

// Every cohesion mikami keyword takes a value.  LIGGGHTS' settings parser reads the word
// after a keyword without checking the end of the command (it gets a stale word of an
// earlier command, or crashes), so a mikami_ keyword given last is refused before it runs
// (register_mikami.cpp)
void refuseKeywordWithoutValue(LAMMPS_NS::LAMMPS *lmp, int nargs, char **args, const char *command);

// LIGGGHTS' granular pair style (Base = PairStyles::Granular<Model>, Parent = PairGran) or
// wall (Walls::Granular<Model>, FixWallGran) with that check first
template<typename Base, typename Parent, const char *(*Command)()>
class KeywordValuesChecked : public Base
{
    LAMMPS_NS::LAMMPS *lmp_;
public:
    KeywordValuesChecked(LAMMPS_NS::LAMMPS *lmp, Parent *parent, int64_t hash)
        : Base(lmp, parent, hash), lmp_(lmp) {}
    virtual void settings(int nargs, char **args, IContactHistorySetup *hsetup)
    {
        refuseKeywordWithoutValue(lmp_, nargs, args, Command());
        Base::settings(nargs, args, hsetup);
    }
};

inline const char *pairCommand() { return "pair_style gran"; }
inline const char *wallCommand() { return "fix wall/gran"; }

template<typename Model>
using MikamiPair = KeywordValuesChecked<PairStyles::Granular<Model>, LAMMPS_NS::PairGran, pairCommand>;
template<typename Model>
using MikamiWall = KeywordValuesChecked<Walls::Granular<Model>, LAMMPS_NS::FixWallGran, wallCommand>;

template<typename T>
PairStyles::IGranularPairStyle *createPair(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::PairGran *parent, int64_t hash)
{ return new T(lmp, parent, hash); }

template<typename T>
Walls::IGranularWall *createWall(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::FixWallGran *parent, int64_t hash)
{ return new T(lmp, parent, hash); }

// one normal/tangential/rolling combination with cohesion mikami, pair and wall
template<int NORMAL, int TANGENTIAL, int ROLLING>
void registerCombination()
{
    typedef GranStyle<NORMAL, TANGENTIAL, COHESION_MIKAMI, ROLLING, SURFACE_DEFAULT> Style;
    typedef ContactModel<Style> Model;
    PairStyles::Factory::instance().addStyle("gran", Style::HASHCODE, &createPair<MikamiPair<Model> >);
    Walls::Factory::instance().addStyle("gran", Style::HASHCODE, &createWall<MikamiWall<Model> >);
}

// all tangential and rolling models supported with one normal model
template<int NORMAL>
void registerNormalModel()
{
    registerCombination<NORMAL, TANGENTIAL_HISTORY,    ROLLING_OFF>();
    registerCombination<NORMAL, TANGENTIAL_HISTORY,    ROLLING_CDT>();
    registerCombination<NORMAL, TANGENTIAL_HISTORY,    ROLLING_EPSD2>();
    registerCombination<NORMAL, TANGENTIAL_NO_HISTORY, ROLLING_OFF>();
    registerCombination<NORMAL, TANGENTIAL_NO_HISTORY, ROLLING_CDT>();
    registerCombination<NORMAL, TANGENTIAL_NO_HISTORY, ROLLING_EPSD2>();
}

// compiled in their own translation units (styles_hooke*.cpp)
void registerHooke();
void registerHookeStiffness();

// what the error message of an unsupported combination lists
static const char *const SUPPORTED =
    "model hooke|hooke/stiffness, tangential history|no_history, "
    "rolling_friction off|cdt|epsd2, surface default";

} // namespace CfdDem

#endif
