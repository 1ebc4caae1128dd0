// Momentum, eq. (8) divided by rho_f, with U the interstitial velocity and
// p = P/rho_f:
//   d(eps U)/dt + div(eps U U) = -[eps] grad p + div(nu eps grad U) + eps g
//                                - (Ksl/rho)(U - Us)
// [eps] only for modelType A.  Ksl U is implicit (fvm::Sp); Ksl Us explicit.
// The pressure gradient and gravity are applied on the faces (pEqn.H), so that
// a bed at rest keeps a hydrostatic/drag balance across a step in eps.

// eps on the faces.  On boundaries the cell's eps: the momentum balance of a
// boundary face is the cell's (a bed sitting on the distributor feels its drag
// pressure gradient down to the inlet face); voidfraction's own boundary value
// only sets the gas flux there, phi = eps_b U_b.Sf (constrainPressure, pEqn.H).
surfaceScalarField voidfractionf("voidfractionf", fvc::interpolate(voidfraction));
forAll(voidfractionf.boundaryField(), patchi)
{
    if (!voidfractionf.boundaryField()[patchi].coupled())
    {
        voidfractionf.boundaryFieldRef()[patchi] =
            voidfraction.boundaryField()[patchi].patchInternalField();
    }
}

// weight of grad p in eq. (8): 1 (model B) or eps (model A)
surfaceScalarField gradpWeight("gradpWeight", voidfractionf);
if (!modelA)
{
    gradpWeight = dimensionedScalar("one", dimless, 1.0);
}

fvVectorMatrix UEqn
(
    fvm::ddt(voidfraction, U) + fvm::div(phi, U)
  - fvm::Sp(fvc::ddt(voidfraction) + fvc::div(phi), U)     // zero by (7)
  - fvm::laplacian(voidfractionf*nu, U)
  + fvm::Sp(Ksl/rho, U)                                    // F, implicit part
 ==
    (Ksl/rho)*Us                                           // F, explicit part
);

UEqn.relax();

volScalarField rAU(1.0/UEqn.A());
surfaceScalarField rAUf("rAUf", fvc::interpolate(rAU));

// eps g of eq. (8) as a face flux (interstitial units, scaled by 1/A)
surfaceScalarField phig("phig", rAUf*voidfractionf*(g & mesh.Sf()));

if (pimple.momentumPredictor())
{
    solve
    (
        UEqn
     ==
        reconstruct
        (
            phig/rAUf - gradpWeight*fvc::snGrad(p)*mesh.magSf()
        )
    );
}
