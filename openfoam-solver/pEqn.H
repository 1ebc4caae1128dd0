// Pressure from continuity, eq. (7):  d(eps)/dt + div(eps U) = 0.
// The gas volume flux through a face follows from the face momentum balance
// (UEqn.H, w = 1 for model B, eps for model A)
//   phi = ((H/w)_f + (eps/w)_f g.Sf - snGrad(p) |Sf|)/(A/(eps w))_f
// so that with phiHbyA = ((H/w)_f + (eps/w)_f g.Sf)/(A/(eps w))_f
//   div(1/(A/(eps w))_f grad p) = d(eps)/dt + div(phiHbyA)

// H/w keeps the cell values on all non-coupled boundaries (no constrainHbyA):
// there the boundary face gets the cell's drag/pressure balance
volVectorField H("H", UEqn.H());
volVectorField HbyW("HbyW", H/gradpWeightc);
forAll(HbyW.boundaryField(), patchi)
{
    if (!HbyW.boundaryField()[patchi].coupled())
    {
        HbyW.boundaryFieldRef()[patchi] =
            HbyW.boundaryField()[patchi].patchInternalField();
    }
}

surfaceScalarField phiHbyA
(
    "phiHbyA",
    (
        fvc::flux(HbyW)
      + (phig + fvc::ddtCorr(voidfraction, U, phi))/gradpWeight
    )/AbyEpsf
);

surfaceScalarField Dp("Dp", 1.0/AbyEpsf);

// fixedFluxPressure boundaries: snGrad p such that phi = eps_b U_b.Sf
constrainPressure(p, voidfraction, U, phiHbyA, Dp);

while (pimple.correctNonOrthogonal())
{
    fvScalarMatrix pEqn
    (
        fvm::laplacian(Dp, p)
     ==
        fvc::ddt(voidfraction) + fvc::div(phiHbyA)
    );

    pEqn.setReference(pRefCell, pRefValue);

    pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

    if (pimple.finalNonOrthogonalIter())
    {
        phi = phiHbyA - pEqn.flux();

        p.relax();

        if (faceVelocity)
        {
            // U from the gas volume fluxes phi, the ones continuity (7) holds
            // for: the cell's superficial velocity over the cell's eps.  No
            // spike where Ksl and eps change from cell to cell (a bed
            // surface), exact for a step in eps at constant flux; see README
            U = reconstruct(phi)/voidfraction;
        }
        else
        {
            // U from the cell's momentum balance with the face forces
            // (OpenFOAM's usual form)
            U = (H + reconstruct(phig - gradpWeight*AbyEpsf*pEqn.flux()))/A;
        }
        U.correctBoundaryConditions();
    }
}

#include "gasContinuityErrs.H"
