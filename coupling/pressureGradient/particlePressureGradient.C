#include "particlePressureGradient.H"
#include "fvcSurfaceIntegrate.H"
#include "surfaceInterpolate.H"

Foam::tmp<Foam::volVectorField> Foam::cfdDem::particlePressureGradient
(
    const volScalarField& p,
    const volScalarField& Ksl,
    const volScalarField& voidfraction,
    const vector& g
)
{
    const fvMesh& mesh = p.mesh();

    // the half cell's drag resistance R = Ksl/eps^2 (model A, UEqn.H), as a
    // conductance 1/R; a floor keeps the particle-free cells (R = 0) finite:
    // between two such cells the face pressure is the linear mean
    const volScalarField R("R", Ksl/sqr(voidfraction));
    const dimensionedScalar R0("R0", R.dimensions(), max(1e-12*gMax(R.primitiveField()), VSMALL));
    volScalarField conductance("conductance", 1/(R + R0));

    // the dynamic part p - g.x: the gas column's weight is not a drag
    const dimensionedVector gDim("g", p.dimensions()/dimLength, g);
    volScalarField pDynG("pDynG", (p - (gDim & mesh.C()))*conductance);

    // processor faces: the neighbour's cell values (not face values)
    conductance.correctBoundaryConditions();
    pDynG.correctBoundaryConditions();

    surfaceScalarField pf
    (
        "pf",
        fvc::interpolate(pDynG)/fvc::interpolate(conductance) + (gDim & mesh.Cf())
    );
    // on walls, inlet and outlet the boundary pressure itself
    forAll(pf.boundaryField(), patchi)
    {
        if (!pf.boundaryField()[patchi].coupled())
        {
            pf.boundaryFieldRef()[patchi] = p.boundaryField()[patchi];
        }
    }

    // Gauss: (1/V) sum_f p_f S_f
    return tmp<volVectorField>::New("gradpParticles", fvc::surfaceIntegrate(mesh.Sf()*pf));
}
