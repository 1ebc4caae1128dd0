// Gas properties: constant/transportProperties (rho [kg/m3], nu [m2/s])
Info<< "Reading transportProperties\n" << endl;
IOdictionary transportProperties
(
    IOobject
    (
        "transportProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ_IF_MODIFIED,
        IOobject::NO_WRITE
    )
);
const dimensionedScalar rho(cfdDem::dimensionedEntry(transportProperties, "rho", dimDensity));
const dimensionedScalar nu(cfdDem::dimensionedEntry(transportProperties, "nu", dimViscosity));
if (!(rho.value() > 0) || !(nu.value() > 0))
{
    FatalIOErrorInFunction(transportProperties)
        << "rho = " << rho.value() << " and nu = " << nu.value()
        << " must both be positive" << exit(FatalIOError);
}

#include "readGravitationalAcceleration.H"

// the units of the fields as read: OpenFOAM's own check of a sum of mismatched fields
// aborts (a stack trace, SIGABRT) deep in the first step; p is kinematic (p/rho)
auto checkUnits = [](const fileName& file, const dimensionSet& found, const dimensionSet& expected, const char* what)
{
    if (found != expected)
    {
        FatalErrorInFunction
            << file.c_str() << " has dimensions " << found << "; expected " << expected
            << " (" << what << ")" << exit(FatalError);
    }
};
checkUnits(runTime.globalPath()/runTime.constant()/"g", g.dimensions(), dimAcceleration, "m/s2");

// system/fvSolution PIMPLE: each loop must run at least once (0 would leave the gas
// unsolved while the run goes on writing)
{
    const dictionary& d = pimple.dict();
    cfdDem::checkedEntry<label>(d, "nOuterCorrectors", 1, [](label n){ return n >= 1; }, ">= 1");
    cfdDem::checkedEntry<label>(d, "nCorrectors", 1, [](label n){ return n >= 1; }, ">= 1");
    cfdDem::checkedEntry<label>(d, "nNonOrthogonalCorrectors", 0, [](label n){ return n >= 0; }, ">= 0");
}

// purgeWrite 1 deletes the last complete checkpoint when the next time folder is written,
// before its particles' restart is: a run stopped in between has nothing to continue from
cfdDem::checkedEntry<label>(runTime.controlDict(), "purgeWrite", 0, [](label n){ return n != 1; },
    "0 (keep all) or >= 2: the particles' restart is written after the gas fields, and the"
    " previous checkpoint must stay until the new one is complete");

// Coupling: constant/couplingProperties (couplingModel, modelType)
Info<< "Reading couplingProperties\n" << endl;
IOdictionary couplingProperties
(
    IOobject
    (
        "couplingProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    )
);
const word modelType(couplingProperties.getOrDefault<word>("modelType", "B"));
if (modelType != "A" && modelType != "B")
{
    FatalIOErrorInFunction(couplingProperties)
        << "modelType " << modelType << " unknown; valid: A (-eps grad p in"
        << " eq. 8) or B (-grad p, default)" << exit(FatalIOError);
}
const bool modelA = (modelType == "A");
Info<< "modelType " << modelType << (modelA ? ": -eps grad p" : ": -grad p")
    << " in the momentum equation (8)" << nl << endl;

Info<< "Reading field p (kinematic, p/rho)\n" << endl;
volScalarField p
(
    IOobject("p", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);
checkUnits(p.objectPath(), p.dimensions(), dimPressure/dimDensity, "kinematic pressure p/rho, m2/s2: the solver writes pPa in Pa");

Info<< "Reading field U (interstitial gas velocity)\n" << endl;
volVectorField U
(
    IOobject("U", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);
checkUnits(U.objectPath(), U.dimensions(), dimVelocity, "m/s");
// an incompressible gas: far below the speed of sound (343 m/s in air at 20 C); a value
// above it is another unit or a typing error, and overflows the pressure solver
{
    // each component first: the magnitude of 1e300 would overflow (a floating-point trap)
    auto bad = [](const vector& u){ return !(cmptMax(cmptMag(u)) <= 343 && mag(u) <= 343); };
    const string first = cfdDem::firstOutside(U, bad);
    if (!first.empty())
    {
        FatalErrorInFunction
            << first.c_str() << ": a gas velocity above the speed of sound (343 m/s), outside this"
            << " incompressible solver's range (a velocity in another unit?)" << exit(FatalError);
    }
}

// p on a patch where it is not fixed (an inlet, a wall) must be fixedFluxPressure: the
// pressure equation then gives that face the flux eps_b U_b.Sf its U says (pEqn.H). With
// zeroGradient (CFDEMcoupling's usual choice) the face takes the cell's momentum balance
// instead: the gas crosses a closed wall and its weight drives a flow through the domain
forAll(p.boundaryField(), patchi)
{
    const fvPatchScalarField& pb = p.boundaryField()[patchi];
    const polyPatch& pp = mesh.boundaryMesh()[patchi];
    if (pb.coupled() || polyPatch::constraintType(pp.type()) || pb.fixesValue()) continue;
    if (!isA<fixedFluxPressureFvPatchScalarField>(pb))
    {
        FatalErrorInFunction
            << p.objectPath().c_str() << ": patch '" << pp.name() << "' has type " << pb.type()
            << " (U there: " << U.boundaryField()[patchi].type() << "); this solver needs"
            << " fixedFluxPressure wherever p is not fixed (inlets, walls), so that the gas flux"
            << " through the patch is the one U gives it" << exit(FatalError);
    }
}

Info<< "Reading fields voidfraction, Ksl, Us\n" << endl;
volScalarField voidfraction
(
    IOobject("voidfraction", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);
voidfraction.oldTime();     // keep eps at the previous step for d(eps)/dt, eq. (7)
checkUnits(voidfraction.objectPath(), voidfraction.dimensions(), dimless, "a volume fraction");
// eps in (0, 1] in every cell and on every patch: the fluxes divide by it, and a fixed
// inlet value sets the gas let in (eps_b U_b S)
{
    const string first = cfdDem::firstOutside(voidfraction, [](scalar e){ return !(e > 0 && e <= 1); });
    if (!first.empty())
    {
        FatalErrorInFunction
            << first.c_str() << " (values outside (0, 1]): the gas volume fraction must be in (0, 1]" << exit(FatalError);
    }
}

volScalarField Ksl
(
    IOobject("Ksl", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);
checkUnits(Ksl.objectPath(), Ksl.dimensions(), dimDensity/dimTime, "kg/m3/s");

volVectorField Us
(
    IOobject("Us", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);
checkUnits(Us.objectPath(), Us.dimensions(), dimVelocity, "the particles' mean velocity, m/s");

// Pressure in Pa, written with the other fields
volScalarField pPa
(
    IOobject("pPa", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    rho*p
);

// Gas volume flux through the faces, eps_f U_f.S [m3/s]: div(phi) is the
// div(eps u) of eq. (7)
Info<< "Reading/calculating face flux field phi\n" << endl;
surfaceScalarField phi
(
    IOobject("phi", runTime.timeName(), mesh, IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
    fvc::interpolate(voidfraction)*fvc::flux(U)
);
phi.oldTime();

// PIMPLE { faceVelocity yes; } (default): the corrected U is the superficial
// velocity reconstructed from the face fluxes phi over eps; no: U from the
// cell's momentum balance (OpenFOAM's usual form)
const bool faceVelocity(pimple.dict().getOrDefault<bool>("faceVelocity", true));
Info<< "faceVelocity " << faceVelocity << nl << endl;

// Face -> cell reconstruction of fvc::reconstruct, with its geometric tensor
// inv(sum(Sf Sf/|Sf|)) computed once (static mesh): the solver's hot spot
const surfaceVectorField SfHat("SfHat", mesh.Sf()/mesh.magSf());
const volTensorField reconstructInv
(
    "reconstructInv",
    inv(fvc::surfaceSum(SfHat*mesh.Sf()))
);
auto reconstruct = [&](const tmp<surfaceScalarField>& flux)
{
    return tmp<volVectorField>
    (
        new volVectorField("reconstruct", reconstructInv & fvc::surfaceSum(SfHat*flux))
    );
};

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());

Info<< "Creating couplingModel\n" << endl;
autoPtr<cfdDem::couplingModel> coupling
(
    cfdDem::couplingModel::New(couplingProperties, mesh)
);
