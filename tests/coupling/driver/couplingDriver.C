/*---------------------------------------------------------------------------*\
    couplingDriver: the coupling library without a gas solver (tests only)

    Reads a case (mesh, 0/U, 0/p, constant/couplingProperties), holds U and p
    fixed and calls couplingModel::evolve() once per time step, as cfdDemFoam
    does.  After each step it writes to coupling.dat, from the fields alone:
        time  sum((1-eps) V)  int Ksl (U - Us) dV (3)  min(eps)
    and from the model (couplingModel liggghts):
        sum of particle volumes in the mesh, sum of drag over the particles (3),
        particles outside the mesh
\*---------------------------------------------------------------------------*/
#include "fvCFD.H"
#include "uniformDimensionedFields.H"
#include "couplingModel.H"
#include "liggghtsCoupling.H"
#include "OFstream.H"
#include "IOmanip.H"

int main(int argc, char *argv[])
{
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"
    // g where the solver registers it (on the Time), for model A's face pressures: zero,
    // because the driver's fixed p has no hydrostatic part (the gas column's weight)
    uniformDimensionedVectorField gDriver
    (
        IOobject("g", runTime.constant(), runTime, IOobject::NO_READ, IOobject::NO_WRITE),
        dimensionedVector("g", dimAcceleration, Zero)
    );

    IOdictionary couplingProperties
    (
        IOobject("couplingProperties", runTime.constant(), mesh,
                 IOobject::MUST_READ, IOobject::NO_WRITE)
    );
    volVectorField U
    (
        IOobject("U", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
        mesh
    );
    volScalarField p
    (
        IOobject("p", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
        mesh
    );
    volScalarField voidfraction
    (
        IOobject("voidfraction", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
        mesh, dimensionedScalar("one", dimless, 1.0), "zeroGradient"
    );
    volScalarField Ksl
    (
        IOobject("Ksl", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
        mesh, dimensionedScalar("zero", dimDensity/dimTime, 0.0), "zeroGradient"
    );
    volVectorField Us
    (
        IOobject("Us", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
        mesh, dimensionedVector("zero", dimVelocity, Zero), "zeroGradient"
    );

    autoPtr<cfdDem::couplingModel> coupling(cfdDem::couplingModel::New(couplingProperties, mesh));
    const auto* lc = dynamic_cast<const cfdDem::liggghtsCoupling*>(coupling.get());

    autoPtr<OFstream> out;
    if (Pstream::master())
    {
        out.reset(new OFstream(runTime.globalPath()/"coupling.dat"));
        out() << "# time solidVolumeFromEps sourceX sourceY sourceZ minEps"
              << " particleVolume forceX forceY forceZ lost" << nl;
        out().precision(17);
    }

    while (runTime.loop())
    {
        coupling->evolve(U, p, voidfraction, Ksl, Us);

        const scalar solid = gSum((1 - voidfraction.primitiveField())*mesh.V());
        const vector source = gSum(Ksl.primitiveField()*(U.primitiveField() - Us.primitiveField())*mesh.V());
        const scalar epsMin = gMin(voidfraction.primitiveField());
        const scalar Vp = lc ? lc->particleVolume() : 0;
        const vector f = lc ? lc->particleForce() : vector::zero;
        const label lost = lc ? lc->nParticlesLost() : 0;
        if (out.valid())
        {
            out() << runTime.value() << ' ' << solid << ' ' << source.x() << ' ' << source.y()
                  << ' ' << source.z() << ' ' << epsMin << ' ' << Vp << ' ' << f.x() << ' '
                  << f.y() << ' ' << f.z() << ' ' << lost << nl;
        }
        if (runTime.writeTime())
        {
            runTime.write();
            coupling->write();
        }
    }
    coupling.clear();       // LIGGGHTS (and MPI, in a serial run) end here
    Info<< "End" << nl;
    return 0;
}
