// Pressure from continuity, eq. (7):  d(eps)/dt + div(eps U) = 0.
// With U = HbyA + rAU (eps g - [eps] grad p) on the faces, the gas volume
// flux is phi = eps_f (phiHbyA - rAU_f [eps_f] snGrad p |Sf|), so
//   div(eps_f rAU_f [eps_f] grad p) = d(eps)/dt + div(eps_f phiHbyA)
// ([eps_f] only for modelType A).

volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));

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

        // U consistent with the new face pressure gradient
        U = HbyA
          + rAU*fvc::reconstruct((phig - pEqn.flux()/voidfractionf)/rAUf);
        U.correctBoundaryConditions();
    }
}

#include "gasContinuityErrs.H"
