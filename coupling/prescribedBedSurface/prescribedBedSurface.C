#include "prescribedBedSurface.H"
#include "checkedEntry.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace cfdDem
{
    defineTypeNameAndDebug(prescribedBedSurface, 0);
    addToRunTimeSelectionTable(couplingModel, prescribedBedSurface, dictionary);
}
}

namespace
{
    Foam::scalar positiveEntry(const Foam::dictionary& d, const char* key, bool allowZero)
    {
        const Foam::scalar v = d.get<Foam::scalar>(key);
        if (!(v > 0 || (allowZero && v == 0)))
        {
            FatalIOErrorInFunction(d)
                << key << " = " << v << " must be "
                << (allowZero ? "non-negative" : "positive")
                << Foam::exit(Foam::FatalIOError);
        }
        return v;
    }

    // prescribedBedSurfaceProps { ... }: a dictionary (a single value would make
    // OpenFOAM abort) with no entry the model does not read (a typo would fall back
    // to a default in silence)
    const Foam::dictionary& propsDict(const Foam::dictionary& d)
    {
        const Foam::word key("prescribedBedSurfaceProps");
        if (!d.isDict(key))
        {
            FatalIOErrorInFunction(d)
                << "Entry '" << key << "' is missing or not a dictionary: "
                << key << " { epsBed ...; z0 ...; KslModel ...; }" << Foam::exit(Foam::FatalIOError);
        }
        const Foam::dictionary& props = d.subDict(key);
        static const Foam::wordList known
        {
            "epsBed", "z0", "amplitude", "frequency", "width", "axis", "KslModel", "KslBed", "particleDiameter"
        };
        for (const Foam::entry& e : props)
        {
            if (!known.found(e.keyword()))
            {
                FatalIOErrorInFunction(props)
                    << "Unknown entry '" << key << "." << e.keyword() << "'; known: " << known
                    << Foam::exit(Foam::FatalIOError);
            }
        }
        return props;
    }
}

Foam::cfdDem::prescribedBedSurface::prescribedBedSurface
(
    const dictionary& dict,
    const fvMesh& mesh
)
:
    couplingModel(dict, mesh),
    props_(propsDict(dict)),
    epsBed_(props_.get<scalar>("epsBed")),
    z0_(props_.get<scalar>("z0")),
    amplitude_(positiveEntry(props_, "amplitude", true)),
    frequency_(positiveEntry(props_, "frequency", true)),
    width_(positiveEntry(props_, "width", false)),
    axis_(props_.getOrDefault<vector>("axis", vector(0, 0, 1))),
    KslModel_(props_.get<word>("KslModel")),
    KslBed_(0),
    d_(0),
    modelA_(dict.getOrDefault<word>("modelType", "B") == "A")
{
    if (!(epsBed_ > 0 && epsBed_ < 1))
    {
        FatalIOErrorInFunction(props_)
            << "epsBed = " << epsBed_ << " must lie in (0, 1)" << exit(FatalIOError);
    }
    if (mag(axis_) < SMALL)
    {
        FatalIOErrorInFunction(props_) << "axis must be non-zero" << exit(FatalIOError);
    }
    axis_ /= mag(axis_);

    if (KslModel_ == "constant")
    {
        KslBed_ = positiveEntry(props_, "KslBed", true);
    }
    else if (KslModel_ == "DiFelice")
    {
        d_ = positiveEntry(props_, "particleDiameter", false);
        const dictionary& transport =
            mesh.lookupObject<IOdictionary>("transportProperties");
        const scalar rho = cfdDem::dimensionedEntry(transport, "rho", dimDensity).value();
        const scalar mu = rho*cfdDem::dimensionedEntry(transport, "nu", dimViscosity).value();
        drag_.reset(new DiFeliceDrag(props_, rho, mu));
    }
    else
    {
        FatalIOErrorInFunction(props_)
            << "KslModel " << KslModel_ << " unknown; valid: constant, DiFelice"
            << exit(FatalIOError);
    }

    Info<< "prescribedBedSurface: epsBed " << epsBed_ << ", z_s = " << z0_
        << " + " << amplitude_ << " sin(2 pi " << frequency_ << " t), width "
        << width_ << ", Ksl " << KslModel_
        << (modelA_ ? " (model A: eps x Di Felice total force)" : "") << nl << endl;
}


Foam::scalar Foam::cfdDem::prescribedBedSurface::surfaceHeight(const scalar t) const
{
    return z0_ + amplitude_*Foam::sin(constant::mathematical::twoPi*frequency_*t);
}


Foam::scalar Foam::cfdDem::prescribedBedSurface::bedVoidfraction
(
    const scalar z,
    const scalar t
) const
{
    const scalar x = z - surfaceHeight(t);
    scalar s = 1;
    if (x < -0.5*width_)
    {
        s = 0;
    }
    else if (x <= 0.5*width_)
    {
        s = 0.5*(1 + Foam::sin(constant::mathematical::pi*x/width_));
    }
    return epsBed_ + (1 - epsBed_)*s;
}


void Foam::cfdDem::prescribedBedSurface::evolve
(
    const volVectorField& U,
    const volScalarField&,
    volScalarField& voidfraction,
    volScalarField& Ksl,
    volVectorField& Us
)
{
    const scalar t = mesh_.time().value();
    const volVectorField& C = mesh_.C();

    scalarField& eps = voidfraction.primitiveFieldRef();
    scalarField& K = Ksl.primitiveFieldRef();
    Us.primitiveFieldRef() = Zero;

    forAll(eps, celli)
    {
        eps[celli] = bedVoidfraction(C[celli] & axis_, t);

        if (KslModel_ == "constant")
        {
            K[celli] = KslBed_*(1 - eps[celli])/(1 - epsBed_);
        }
        else
        {
            // n beta, n = (1 - eps)/V_p particles per volume: eq. (9) as Ksl_B
            // (model A: eps x eq. (9), the rest is -V_p grad p)
            const scalar n = (1 - eps[celli])/(constant::mathematical::pi*pow3(d_)/6);
            K[celli] =
                n*drag_->beta(eps[celli], mag(U[celli]), 0.5*d_)
               *(modelA_ ? eps[celli] : 1.0);
        }
    }

    voidfraction.correctBoundaryConditions();
    Ksl.correctBoundaryConditions();
    Us.correctBoundaryConditions();
}
