/* ----------------------------------------------------------------------
    cohesion mikami: set-up (keywords, properties, neighbour range) and the
    per-pair bridge of eqs. (14)-(22).  The per-step force is inline in
    cohesion_model_mikami.h.
---------------------------------------------------------------------- */

#include "cohesion_model_mikami.h"
#include "fix_wall_gran.h"
#include "pair_gran.h"
#include "error.h"
#include "update.h"
#include "fix_template_sphere.h"

#include <cstdio>
#include <algorithm>
#include <utility>
#include <vector>
#include <stdint.h>

using namespace LAMMPS_NS;

namespace
{
    // LIGGGHTS' Settings offers on/off, yes/no and double keywords, whose errors name
    // the word but not the values a keyword takes ("unknown option ... 'quarter'"), and
    // a double read with atof ("abc" becomes 0).  cohesion mikami's keywords are
    // settings of its own, inserted into Settings' private keyword table.  The
    // standard explicit-instantiation rule (no access check on the template
    // arguments) yields a pointer to that member without touching the header.
    typedef std::map<std::string, Setting*> SettingMap;
    struct SettingsTable { typedef SettingMap Settings::*type; friend type settingsTable(SettingsTable); };
    template<typename Tag, typename Tag::type Member>
    struct Expose { friend typename Tag::type settingsTable(Tag) { return Member; } };
    template struct Expose<SettingsTable, &Settings::settings>;

    // a keyword with named values (mikami_gap full|half); a wrong value is refused
    // naming the keyword, the word and the values it takes
    template<typename T>
    class OptionSetting : public Setting
    {
    public:
        typedef T value_type;
        OptionSetting(const std::string &name) : Setting(name, 1) {}
        void addOption(const std::string &option, T value) { names_.push_back(option); values_.push_back(value); }
        void setDefault(T value) { current_.setValue(value); }
        void registerTarget(T &target) { current_.registerTarget(target); }
        int parseArguments(char **args)
        {
            if (name != args[0]) return 0;
            for (size_t k = 0; k < names_.size(); ++k)
                if (names_[k] == args[1]) { current_.setValue(values_[k]); return 2; }
            error_message = "cohesion mikami: " + name + " '" + args[1] + "': use " + list();
            return -1;
        }
        void print_value(FILE *out)
        {
            for (size_t k = 0; k < names_.size(); ++k)
                if (values_[k] == current_.getValue()) { fprintf(out, "%s", names_[k].c_str()); return; }
        }
        std::string list() const
        {
            std::string all;
            for (size_t k = 0; k < names_.size(); ++k) all += (k ? k + 1 == names_.size() ? " or " : ", " : "") + names_[k];
            return all;
        }
    private:
        std::vector<std::string> names_;
        std::vector<T> values_;
        ValuePropagator<T> current_;
    };

    // a keyword with a number (mikami_partners_every 10); a word that is not one is refused
    class NumberSetting : public Setting
    {
    public:
        typedef double value_type;
        NumberSetting(const std::string &name) : Setting(name, 1) {}
        void setDefault(double value) { current_.setValue(value); }
        void registerTarget(double &target) { current_.registerTarget(target); }
        int parseArguments(char **args)
        {
            if (name != args[0]) return 0;
            char *end = 0;
            const double v = strtod(args[1], &end);
            if (end == args[1] || *end != '\0')
            {
                error_message = "cohesion mikami: " + name + " '" + args[1] + "': not a number";
                return -1;
            }
            current_.setValue(v);
            return 2;
        }
        void print_value(FILE *out) { fprintf(out, "%g", current_.getValue()); }
    private:
        ValuePropagator<double> current_;
    };

    // the setting `name` of the table, made (an S) when the keyword is new to it
    template<typename S>
    S *keyword(Settings &settings, const std::string &name)
    {
        SettingMap &table = settings.*settingsTable(SettingsTable());
        if (table.find(name) == table.end()) table[name] = new S(name);
        return dynamic_cast<S*>(table[name]);
    }

    // a keyword and the values it takes, each with its value of the model's variable
    template<typename T>
    void registerOption(Settings &settings, const std::string &name, T &variable,
                        const std::vector<std::pair<const char*, T> > &options, T defaultValue)
    {
        OptionSetting<T> *setting = keyword<OptionSetting<T> >(settings, name);
        if (!setting) return;
        if (setting->list().empty())
            for (size_t k = 0; k < options.size(); ++k) setting->addOption(options[k].first, options[k].second);
        setting->setDefault(defaultValue);
        setting->registerTarget(variable);
    }

    void registerNumber(Settings &settings, const std::string &name, double &variable, double defaultValue)
    {
        NumberSetting *setting = keyword<NumberSetting>(settings, name);
        if (!setting) return;
        setting->setDefault(defaultValue);
        setting->registerTarget(variable);
    }

    const char *CALLER = "cohesion_model mikami";

    // liquidContent peratomtype: liquid volume per particle volume
    VectorProperty *createLiquidContent(PropertyRegistry &registry, const char *caller, bool sanity_checks)
    {
        LAMMPS *lmp = registry.getLAMMPS();
        const int max_type = registry.max_type();
        VectorProperty *vec = new VectorProperty(max_type + 1);
        FixPropertyGlobal *phi = registry.getGlobalProperty("liquidContent", "property/global", "peratomtype", max_type, 0, caller);
        for (int i = 1; i <= max_type; ++i)
        {
            const double v = phi->compute_vector(i - 1);
            if (sanity_checks && !(v >= 0.0 && v < 1.0))
            {
                char msg[256];
                snprintf(msg, sizeof(msg), "%s: fix property/global liquidContent, atom type %d: value %g, "
                         "need 0 <= liquidContent < 1 (liquid volume per particle volume)", caller, i, v);
                lmp->error->all(FLERR, msg);
            }
            vec->data[i] = v;
        }
        return vec;
    }

    // liquidWeightFraction peratomtype: liquid mass per particle mass
    VectorProperty *createWeightFraction(PropertyRegistry &registry, const char *caller, bool sanity_checks)
    {
        LAMMPS *lmp = registry.getLAMMPS();
        const int max_type = registry.max_type();
        VectorProperty *vec = new VectorProperty(max_type + 1);
        FixPropertyGlobal *w = registry.getGlobalProperty("liquidWeightFraction", "property/global", "peratomtype", max_type, 0, caller);
        for (int i = 1; i <= max_type; ++i)
        {
            const double v = w->compute_vector(i - 1);
            if (sanity_checks && !(v >= 0.0 && v < 1.0))
            {
                char msg[256];
                snprintf(msg, sizeof(msg), "%s: fix property/global liquidWeightFraction, atom type %d: value %g, "
                         "need 0 <= liquidWeightFraction < 1 (liquid mass per particle mass)", caller, i, v);
                lmp->error->all(FLERR, msg);
            }
            vec->data[i] = v;
        }
        return vec;
    }

    // liquidDensity scalar [kg/m3]
    ScalarProperty *createLiquidDensity(PropertyRegistry &registry, const char *caller, bool sanity_checks)
    {
        LAMMPS *lmp = registry.getLAMMPS();
        ScalarProperty *rho = MODEL_PARAMS::createScalarProperty(registry, "liquidDensity", caller);
        if (sanity_checks && !(rho->data > 0.0))
        {
            char msg[200];
            snprintf(msg, sizeof(msg), "%s: fix property/global liquidDensity is %g, need > 0 [kg/m3]", caller, rho->data);
            lmp->error->all(FLERR, msg);
        }
        return rho;
    }
}

namespace LIGGGHTS {
namespace ContactModels {

CohesionModel<COHESION_MIKAMI>::CohesionModel(LAMMPS *lmp, IContactHistorySetup *hsetup, ContactModelBase *cmb) :
    CohesionModelBase(lmp, hsetup, cmb),
    is_wall_(cmb->is_wall()),
    history_offset_(0),
    scaling_(Mikami::SEED),
    hysteresis_(true),
    overlap_(OVERLAP_HOLD),
    overlapDepth_(0.0),
    gap_(Mikami::FULL_GAP),
    wallForm_(WALL_SEED),
    wantPartners_(false),
    partnersEvery_(1.0),
    hsetup_(hsetup),
    surfaceTension_(0.0),
    piGamma_(0.0),
    contactAngle_(0),
    liquidContent_(0),
    weightFraction_(false),
    weight_(0),
    liquidDensity_(0.0),
    maxDensity_(0.0),
    reach_(0.0),
    lastVhat_(-1.0),
    lastTheta_(-1.0),
    ntypes1_(0),
    bridges_(0),
    count_(0),
    nlocal_(0),
    partnerFix_(0),
    partners_(0),
    wallFlags_(0),
    wallColumn_(0)
{
    // the bridge state, symmetric in i and j: newtonflag "0"
    history_offset_ = hsetup->add_history_value("mikami_bridge", "0");
}

void CohesionModel<COHESION_MIKAMI>::registerSettings(Settings &settings)
{
    typedef std::vector<std::pair<const char*, int> > Named;
    typedef std::vector<std::pair<const char*, bool> > OnOff;
    const OnOff onOff{{"on", true}, {"off", false}};
    registerOption(settings, "mikami_volume_scaling", scaling_,
                   Named{{"seed", Mikami::SEED}, {"original", Mikami::ORIGINAL}}, int(Mikami::SEED));
    registerOption(settings, "mikami_hysteresis", hysteresis_, onOff, true);
    registerOption(settings, "mikami_overlap", overlap_,
                   Named{{"hold", OVERLAP_HOLD}, {"none", OVERLAP_NONE}, {"ramp", OVERLAP_RAMP}}, int(OVERLAP_HOLD));
    registerNumber(settings, "mikami_overlap_depth", overlapDepth_, 0.0);
    registerOption(settings, "mikami_gap", gap_, Named{{"full", Mikami::FULL_GAP}, {"half", Mikami::HALF_GAP}},
                   int(Mikami::FULL_GAP));
    registerOption(settings, "mikami_wall", wallForm_, Named{{"seed", WALL_SEED}, {"bounded", WALL_BOUNDED}},
                   int(WALL_SEED));
    // the pair style records the partners (and resets the walls' flags); a wall given
    // them is refused in postSettings
    registerOption(settings, "mikami_partners", wantPartners_, onOff, false);
    registerNumber(settings, "mikami_partners_every", partnersEvery_, 1.0);
}

// liquidContent, or liquidWeightFraction with liquidDensity: one or the other
void CohesionModel<COHESION_MIKAMI>::connectLiquid(PropertyRegistry &registry)
{
    const int ntypes = registry.max_type();
    const bool content = modify->find_fix_property("liquidContent", "property/global", "peratomtype", ntypes, 0, CALLER, false) != 0;
    const bool weight = modify->find_fix_property("liquidWeightFraction", "property/global", "peratomtype", ntypes, 0, CALLER, false) != 0;
    if (content && weight)
    {
        char msg[300];
        snprintf(msg, sizeof(msg), "%s: both fix property/global liquidContent (liquid volume per particle volume) "
                 "and liquidWeightFraction (liquid mass per particle mass) are defined: give one or the other", CALLER);
        error->all(FLERR, msg);
    }
    weightFraction_ = weight;
    if (!weightFraction_)
    {
        // without either, the registry stops naming liquidContent
        registry.registerProperty("liquidContent", &createLiquidContent);
        registry.connect("liquidContent", liquidContent_, CALLER);
        return;
    }
    registry.registerProperty("liquidWeightFraction", &createWeightFraction);
    registry.registerProperty("liquidDensity", &createLiquidDensity);
    registry.connect("liquidWeightFraction", weight_, CALLER);
    registry.connect("liquidDensity", liquidDensity_, CALLER);

    // the largest particle density (atoms present and insertion templates) bounds
    // the bridge volume, hence the neighbour range: phi <= w rho_max/rho_l
    double rhoMax = 0.0;
    const double *m = atom->rmass, *r = atom->radius;
    for (int i = 0; m && r && i < atom->nlocal; ++i)
        if (r[i] > 0.0) rhoMax = std::max(rhoMax, m[i]/(4.0/3.0*M_PI*r[i]*r[i]*r[i]));
    for (int k = 0; k < modify->nfix; ++k)
        if (strncmp(modify->fix[k]->style, "particletemplate/", 17) == 0)
        {
            FixTemplateSphere *t = static_cast<FixTemplateSphere*>(modify->fix[k]);
            if (t->volexpect() > 0.0) rhoMax = std::max(rhoMax, t->massexpect()/t->volexpect());
        }
    MPI_Allreduce(&rhoMax, &maxDensity_, 1, MPI_DOUBLE, MPI_MAX, world);
    phiBound_.assign(ntypes + 1, 0.0);
    for (int t = 1; t <= ntypes; ++t) phiBound_[t] = weight_[t]*maxDensity_/liquidDensity_;
    liquidContent_ = &phiBound_[0];
}

void CohesionModel<COHESION_MIKAMI>::connectToProperties(PropertyRegistry &registry)
{
    registry.registerProperty("surfaceTension", &MODEL_PARAMS::createSurfaceTension);
    registry.registerProperty("contactAngle", &MODEL_PARAMS::createContactAngle);
    registry.connect("surfaceTension", surfaceTension_, CALLER);
    registry.connect("contactAngle", contactAngle_, CALLER);
    connectLiquid(registry);

    if (!(surfaceTension_ >= 0.0))
    {
        char msg[200];
        snprintf(msg, sizeof(msg), "%s: fix property/global surfaceTension is %g, need >= 0 [N/m]", CALLER, surfaceTension_);
        error->all(FLERR, msg);
    }
    if (force->cg_active())
        error->cg(FLERR, CALLER);
    // the properties are in SI units (N/m, kg/m3, degrees): a value far from any liquid's
    // is most likely another unit
    if (comm->me == 0)
    {
        char msg[300];
        if (strcmp(update->unit_style, "si") != 0)
        {
            snprintf(msg, sizeof(msg), "%s: units %s: surfaceTension is read in N/m, liquidDensity in kg/m3 and "
                     "the particles' sizes in m (units si)", CALLER, update->unit_style);
            error->warning(FLERR, msg);
        }
        if (surfaceTension_ == 0.0)
        {
            snprintf(msg, sizeof(msg), "%s: surfaceTension 0: the bridges form and rupture but carry no force", CALLER);
            error->warning(FLERR, msg);
        }
        else if (surfaceTension_ > 1.0)
        {
            snprintf(msg, sizeof(msg), "%s: surfaceTension %g N/m is above that of any liquid at room temperature "
                     "(water 0.072 N/m, mercury 0.49 N/m): a value in mN/m?", CALLER, surfaceTension_);
            error->warning(FLERR, msg);
        }
    }

    const int ntypes = registry.max_type();
    double thetaMax = 0.0;
    for (int t = 1; t <= ntypes; ++t)
    {
        // the regression (15)-(22) is fitted for wetting liquids: 0 <= theta <= 90 degrees
        if (!(contactAngle_[t] >= 0.0 && contactAngle_[t] <= 0.5*M_PI + 1e-12))
        {
            char msg[256];
            snprintf(msg, sizeof(msg), "%s: fix property/global contactAngle, atom type %d: value %g degrees, "
                     "need 0 <= contactAngle <= 90", CALLER, t, contactAngle_[t]*180.0/M_PI);
            error->all(FLERR, msg);
        }
        thetaMax = std::max(thetaMax, contactAngle_[t]);
        // 0 < theta < 1.6 degrees: the angle in radians by mistake (pi/2 = 1.57)?
        if (contactAngle_[t] > 0.0 && contactAngle_[t] < 1.6*M_PI/180.0 && comm->me == 0)
        {
            char msg[256];
            snprintf(msg, sizeof(msg), "%s: contactAngle, atom type %d: %g degrees; the angle is read in degrees "
                     "(a value in radians?)", CALLER, t, contactAngle_[t]*180.0/M_PI);
            error->warning(FLERR, msg);
        }
    }
    // V^ of equal wet spheres of each type: outside 1e-5 ... 0.05 the regression is extrapolated
    for (int t = 1; t <= ntypes && comm->me == 0; ++t)
    {
        if (!(liquidContent_[t] > 0.0)) continue;
        const double Vhat = Mikami::scaledVolume(Mikami::pairVolume(liquidContent_[t], 1.0, liquidContent_[t], 1.0),
                                                 1.0, Mikami::VolumeScaling(scaling_));
        if (Vhat < 1e-5*(1.0 - 1e-9) || Vhat > 0.05*(1.0 + 1e-9))   // V^ = 0.05 itself is inside
        {
            char msg[300];
            if (weightFraction_)
                snprintf(msg, sizeof(msg), "%s: atom type %d: liquidWeightFraction %g gives bridge volume V^ = %g "
                         "(particle density %g), outside 1e-5 ... 0.05 where the Mikami regression is sensible "
                         "(extrapolated)", CALLER, t, weight_[t], Vhat, maxDensity_);
            else
                snprintf(msg, sizeof(msg), "%s: atom type %d: liquidContent %g gives bridge volume V^ = %g, outside "
                         "1e-5 ... 0.05 where the Mikami regression is sensible (extrapolated)", CALLER, t,
                         liquidContent_[t], Vhat);
            error->warning(FLERR, msg);
        }
    }
    if (thetaMax > 0.0 && comm->me == 0)
    {
        char msg[400];
        snprintf(msg, sizeof(msg), "%s: contactAngle > 0 (up to %g deg). As printed, the theta^2 term of eq. (17) "
                 "makes the bridge force grow with contact angle for V^ < 0.06; the paper uses theta = 0 "
                 "(see liggghts-plugins/README.md)", CALLER, thetaMax*180.0/M_PI);
        error->warning(FLERR, msg);
    }

    // bridges of equal spheres and of walls per type pair: V^ depends on the types only
    piGamma_ = M_PI*surfaceTension_;
    ntypes1_ = ntypes + 1;
    pairTable_.assign(ntypes1_*ntypes1_, Bridge());
    wallTable_.assign(ntypes1_*ntypes1_, Bridge());
    for (int it = 1; it <= ntypes; ++it)
        for (int jt = 1; jt <= ntypes; ++jt)
        {
            pairTable_[it*ntypes1_ + jt] = pairBridge(it, 1.0, jt, 1.0);
            wallTable_[it*ntypes1_ + jt] = wallBridge(it, jt);
            const Bridge &p = pairTable_[it*ntypes1_ + jt], &w = wallTable_[it*ntypes1_ + jt];
            if (!(std::isfinite(p.A*p.expB*p.C*p.hc) && std::isfinite(w.A*w.expB*w.C*w.hc)))
            {
                char msg[200];
                snprintf(msg, sizeof(msg), "%s: bridge coefficients not finite for atom types %d-%d", CALLER, it, jt);
                error->all(FLERR, msg);
            }
        }

    // neighbour range: surfacesClose() must see every pair up to its rupture distance
    const double factor = contactDistanceFactor(registry, is_wall_);
    neighbor->register_contact_dist_factor(factor);
    reach_ = factor - 1.0;
    lastVhat_ = lastTheta_ = -1.0;          // properties may have changed since the last run

    // primitive walls only see particles within the neighbour skin of their surface
    if (is_wall_)
    {
        bool primitive = false;
        for (int i = 0; i < modify->nfix; ++i)
            if (strcmp(modify->fix[i]->style, "wall/gran") == 0)
            {
                FixWallGran *w = static_cast<FixWallGran*>(modify->fix[i]);
                if (!w->is_mesh_wall() && w->contact_match("cohesion", "mikami")) primitive = true;
            }
        const double hcWall = (factor - 1.0)*registry.max_radius();
        if (primitive && neighbor->skin < hcWall)
        {
            char msg[300];
            snprintf(msg, sizeof(msg), "%s: a primitive fix wall/gran finds particles only within the neighbor "
                     "skin (%g) of its surface, less than the largest rupture distance (%g): "
                     "use neighbor %g bin or larger", CALLER, neighbor->skin, hcWall, hcWall);
            error->all(FLERR, msg);
        }
    }

    // live-bridge counts: fix property/atom liquidBridges, [1] pp, [2] pw (the pair
    // style made it; a wall only looks it up)
    bridges_ = is_wall_ ? perAtomFix("liquidBridges", 2, false) : liquidBridges();
    if (is_wall_)
    {
        // the pair style resets the counts each step; without it wall counts would pile up
        PairGran *pg = static_cast<PairGran*>(force->pair_match("gran", 0));
        if (!pg || !pg->contact_match("cohesion", "mikami"))
        {
            bridges_ = 0;
            if (comm->me == 0)
                error->warning(FLERR, "cohesion_model mikami: walls count live bridges (f_liquidBridges[2]) "
                               "only together with pair_style gran ... cohesion mikami");
        }
    }

    // bridge partners (pair style, mikami_partners on) and the walls' flags: the
    // pair style made both fixes; each wet wall writes its column
    partnerFix_ = wantPartners_ && !is_wall_ ? perAtomFix("bridgePartners", PARTNER_SLOTS, false) : 0;
    wallFlags_ = bridges_ ? perAtomFix("wallBridges", WALL_COLUMNS, false) : 0;
    if (is_wall_ && wallFlags_)
    {
        wallColumn_ = wallIndex();
        if (wallColumn_ >= WALL_COLUMNS)
        {
            char msg[200];
            snprintf(msg, sizeof(msg), "%s: fix property/atom wallBridges has %d columns, one per wall with cohesion "
                     "mikami: this is wall %d", CALLER, WALL_COLUMNS, wallColumn_ + 1);
            error->all(FLERR, msg);
        }
    }
}

// fix property/atom <name> with the given number of columns (0 if absent and not created)
FixPropertyAtom *CohesionModel<COHESION_MIKAMI>::perAtomFix(const char *name, int columns, bool create)
{
    FixPropertyAtom *fix = static_cast<FixPropertyAtom*>(
        modify->find_fix_property(name, "property/atom", "vector", columns, 0, CALLER, false));
    if (!fix && create)
    {
        std::vector<std::string> words;
        words.push_back(name); words.push_back("all"); words.push_back("property/atom");
        words.push_back(name); words.push_back("vector");
        words.push_back("no"); words.push_back("no"); words.push_back("no");
        for (int k = 0; k < columns; ++k) words.push_back("0.");
        std::vector<char*> arg;
        for (size_t k = 0; k < words.size(); ++k) arg.push_back(const_cast<char*>(words[k].c_str()));
        fix = modify->add_fix_property_atom(int(arg.size()), &arg[0], CALLER);
        fix->just_created = 0;              // see liquidBridges()
        fix->set_all(0.0, false);
    }
    return fix;
}

// this wall's place among the fix wall/gran with cohesion mikami, in the order of definition
int CohesionModel<COHESION_MIKAMI>::wallIndex() const
{
    int k = 0;
    for (int i = 0; i < modify->nfix; ++i)
    {
        if (strcmp(modify->fix[i]->style, "wall/gran") != 0) continue;
        FixWallGran *w = static_cast<FixWallGran*>(modify->fix[i]);
        if (static_cast<IContactHistorySetup*>(w) == hsetup_) return k;
        if (w->contact_match("cohesion", "mikami")) ++k;
    }
    return k;
}

// fix property/atom liquidBridges: made when the pair style or wall is defined,
// so that computes and dumps in the script can refer to it
FixPropertyAtom *CohesionModel<COHESION_MIKAMI>::liquidBridges()
{
    FixPropertyAtom *fix = static_cast<FixPropertyAtom*>(
        modify->find_fix_property("liquidBridges", "property/atom", "vector", 2, 0, CALLER, false));
    if (!fix)
    {
        const char *arg[] = { "liquidBridges", "all", "property/atom", "liquidBridges", "vector",
                              "no", "no", "no", "0.", "0." };
        fix = modify->add_fix_property_atom(10, const_cast<char**>(arg), CALLER);
        // Modify::setup() would reset a just-created fix to its default values after
        // the first force evaluation, i.e. after the counting; the pair pass resets it
        fix->just_created = 0;
        fix->set_all(0.0, false);
    }
    return fix;
}

void CohesionModel<COHESION_MIKAMI>::postSettings(IContactHistorySetup *, ContactModelBase *)
{
    // the ramp needs its depth, and a depth without the ramp would be silently ignored
    if (overlap_ == OVERLAP_RAMP && !(overlapDepth_ > 0.0))
    {
        char msg[200];
        snprintf(msg, sizeof(msg), "%s: mikami_overlap ramp needs mikami_overlap_depth D > 0 [m] (the overlap at "
                 "which the capillary force reaches zero), got %g", CALLER, overlapDepth_);
        error->all(FLERR, msg);
    }
    if (overlap_ != OVERLAP_RAMP && overlapDepth_ != 0.0)
    {
        char msg[200];
        snprintf(msg, sizeof(msg), "%s: mikami_overlap_depth belongs to mikami_overlap ramp; "
                 "with hold or none it would be ignored", CALLER);
        error->all(FLERR, msg);
    }
    if (is_wall_)
    {
        if (wantPartners_ || partnersEvery_ != 1.0)
            error->all(FLERR, "cohesion mikami: mikami_partners and mikami_partners_every belong to the "
                       "pair style (pair_style gran ... cohesion mikami mikami_partners on), not to a wall: "
                       "the pair style records the walls' bridges too");
        // a wall cannot add a fix while it is being made (LIGGGHTS crashes in
        // FixWallGran::post_create): the pair style makes liquidBridges
        return;
    }
    liquidBridges();                        // at pair_style, before the walls and dumps
    const double every = partnersEvery_;
    if (!(every >= 1.0) || every != double(int(every)))
    {
        char msg[200];
        snprintf(msg, sizeof(msg), "%s: mikami_partners_every %g: need a whole number of steps >= 1", CALLER, every);
        error->all(FLERR, msg);
    }
    if (!wantPartners_ && every != 1.0)
    {
        char msg[200];
        snprintf(msg, sizeof(msg), "%s: mikami_partners_every %g without mikami_partners on: there are no partners "
                 "to record", CALLER, every);
        error->all(FLERR, msg);
    }
    if (wantPartners_)
    {
        // the steps the partners hold values on: LIGGGHTS refuses a dump, variable or
        // compute that reads them on any other
        perAtomFix("bridgePartners", PARTNER_SLOTS, true)->peratom_freq = int(every);
        perAtomFix("wallBridges", WALL_COLUMNS, true)->peratom_freq = int(every);
    }
}

// the pair style's pass over all contacts: reset the live-bridge counts (the
// walls, computed after the pair style in a time step, add theirs)
void CohesionModel<COHESION_MIKAMI>::beginPass(SurfacesIntersectData &sidata, ForceData &, ForceData &)
{
    count_ = 0;
    partners_ = 0;
    if (!bridges_ || !sidata.computeflag || !bridges_->array_atom) return;
    count_ = bridges_->array_atom[0];      // LAMMPS' 2-d arrays are one contiguous block
    nlocal_ = atom->nlocal;
    for (int i = 0; i < 2*nlocal_; ++i) count_[i] = 0.0;
    // the partners and the walls' flags only on the steps they are recorded (mikami_partners_every)
    if (partnerFix_ && partnerFix_->array_atom && update->ntimestep % partnerFix_->peratom_freq == 0)
    {
        partners_ = partnerFix_->array_atom[0];
        for (int i = 0; i < PARTNER_SLOTS*nlocal_; ++i) partners_[i] = 0.0;
    }
    if (wallFlags_ && wallFlags_->array_atom && update->ntimestep % wallFlags_->peratom_freq == 0)
    {
        double *flags = wallFlags_->array_atom[0];
        for (int i = 0; i < WALL_COLUMNS*nlocal_; ++i) flags[i] = 0.0;
    }
}

CohesionModel<COHESION_MIKAMI>::Bridge
CohesionModel<COHESION_MIKAMI>::pairBridge(int itype, double Ri, int jtype, double Rj) const
{
    Bridge b;
    b.A = b.B = b.C = b.hc = b.expB = 0.0;
    b.wet = false;
    const double V = Mikami::pairVolume(liquidContent_[itype], Ri, liquidContent_[jtype], Rj);
    if (!(V > 0.0)) return b;
    const double R = Mikami::effectiveRadius(Ri, Rj);
    const double Vhat = Mikami::scaledVolume(V, R, Mikami::VolumeScaling(scaling_));
    const double theta = 0.5*(contactAngle_[itype] + contactAngle_[jtype]);
    static_cast<Mikami::Bridge&>(b) = Mikami::bridge(Mikami::particleParticle, Vhat, theta);
    b.expB = std::exp(b.B);
    b.wet = true;
    return b;
}

// the bridge of this model's geometry (pp, or pw with mikami_wall) at V^, theta
CohesionModel<COHESION_MIKAMI>::Bridge
CohesionModel<COHESION_MIKAMI>::makeBridge(double Vhat, double theta) const
{
    Bridge b;
    const Mikami::Coefficients &k = !is_wall_ ? Mikami::particleParticle
        : (wallForm_ == WALL_BOUNDED ? Mikami::particleWallBounded : Mikami::particleWall);
    static_cast<Mikami::Bridge&>(b) = Mikami::bridge(k, Vhat, theta);
    b.expB = std::exp(b.B);
    b.wet = true;
    return b;
}

// liquidWeightFraction: a contact whose V^ or theta differs from the last one
void CohesionModel<COHESION_MIKAMI>::newWeightBridge(const SurfacesCloseData &d, double R, double Vhat, double theta)
{
    last_ = makeBridge(Vhat, theta);
    lastVhat_ = Vhat;
    lastTheta_ = theta;
    // the neighbour range was sized with the largest particle density seen at the start
    const double need = Mikami::ruptureGap(last_.hc, R, Mikami::GapConvention(gap_))/(d.is_wall ? d.radi : d.radsum);
    if (need > reach_)
    {
        char msg[400];
        snprintf(msg, sizeof(msg), "%s: liquidWeightFraction: a bridge of V^ = %g (atom types %d-%d) reaches %g x the "
                 "particles' size, beyond the neighbour range %g sized for particle density %g at the start of the "
                 "run: define the particles (or their template) before the run", CALLER, Vhat, d.itype, d.jtype,
                 need, reach_, maxDensity_);
        error->one(FLERR, msg);
    }
}

// particle-wall bridge: R = R_i, V^ = phi_i V_i/(pi R_i^3) (or /R_i^3) does not depend on R_i
CohesionModel<COHESION_MIKAMI>::Bridge
CohesionModel<COHESION_MIKAMI>::wallBridge(int itype, int wtype) const
{
    Bridge b;
    b.A = b.B = b.C = b.hc = b.expB = 0.0;
    b.wet = false;
    const double V = Mikami::wallVolume(liquidContent_[itype], 1.0);
    if (!(V > 0.0)) return b;
    const double Vhat = Mikami::scaledVolume(V, 1.0, Mikami::VolumeScaling(scaling_));
    const double theta = 0.5*(contactAngle_[itype] + contactAngle_[wtype]);
    const Mikami::Coefficients &k = wallForm_ == WALL_BOUNDED ? Mikami::particleWallBounded : Mikami::particleWall;
    static_cast<Mikami::Bridge&>(b) = Mikami::bridge(k, Vhat, theta);
    b.expB = std::exp(b.B);
    b.wet = true;
    return b;
}

// Pairs: 1 + the largest h_c/(R_i + R_j) over all types and radius ratios in
// [r_min/r_max, r_max/r_min]; walls: 1 + the largest h_c/R_i.  Both are
// scale-free.  LIGGGHTS keeps one factor for pairs and walls (the largest
// registered), so wet walls widen the pair neighbour range too.
double CohesionModel<COHESION_MIKAMI>::contactDistanceFactor(PropertyRegistry &registry, bool walls) const
{
    const int ntypes = registry.max_type();
    const double rmin = registry.min_radius(), rmax = registry.max_radius();
    const double spread = (rmin > 0.0 && rmax > rmin) ? rmax/rmin : 1.0;
    const int nratio = spread > 1.0 ? 33 : 1;
    double reach = 0.0;
    for (int it = 1; it <= ntypes; ++it)
        for (int jt = 1; jt <= ntypes; ++jt)
        {
            const Bridge w = wallBridge(it, jt);
            if (walls && w.wet) reach = std::max(reach, Mikami::ruptureGap(w.hc, 1.0, Mikami::GapConvention(gap_)));
            for (int k = 0; !walls && k < nratio; ++k)
            {
                const double rho = nratio > 1 ? std::pow(spread, 2.0*k/(nratio - 1) - 1.0) : 1.0;
                const Bridge p = pairBridge(it, 1.0, jt, rho);
                if (p.wet) reach = std::max(reach, Mikami::ruptureGap(p.hc, Mikami::effectiveRadius(1.0, rho),
                                                                      Mikami::GapConvention(gap_))/(1.0 + rho));
            }
        }
    return 1.0 + 1.01*reach;       // 1 % margin against round-off
}

} // namespace ContactModels
} // namespace LIGGGHTS
