// Pressure from continuity, eq. (7):  d(eps)/dt + div(eps U) = 0.
// With U = HbyA + rAU (eps g - [eps] grad p) on the faces, the gas volume
// flux is phi = eps_f (phiHbyA - rAU_f [eps_f] snGrad p |Sf|), so
//   div(eps_f rAU_f [eps_f] grad p) = d(eps)/dt + div(eps_f phiHbyA)
// ([eps_f] only for modelType A).

// HbyA keeps the cell values on fixed-velocity boundaries (no constrainHbyA):
// there the boundary face gets the cell's drag/pressure balance, so the first
// cell of a bed on the distributor is not left with half its pressure gradient
volVectorField HbyA("HbyA", rAU*UEqn.H());

// superficial (gas volume) flux without the pressure gradient
surfaceScalarField phiHbyA
(
    "phiHbyA",
    voidfractionf*(fvc::flux(HbyA) + phig)
  + voidfractionf*rAUf*fvc::ddtCorr(voidfraction, U, phi)
);

surfaceScalarField Dp("Dp", voidfractionf*gradpWeight*rAUf);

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
            // U from the face velocities phi/eps_f, the ones continuity (7)
            // holds for: no spike where Ksl and eps change from cell to cell
            // (a bed surface); see README
            U = reconstruct(phi/voidfractionf);
        }
        else
        {
            // U from the cell's momentum balance with the face pressure
            // gradient (OpenFOAM's usual form)
            U = HbyA
              + rAU*reconstruct((phig - pEqn.flux()/voidfractionf)/rAUf);
        }
        U.correctBoundaryConditions();
    }
}

#include "gasContinuityErrs.H"
