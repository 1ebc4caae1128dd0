// Momentum, eq. (8) divided by rho_f, with U the interstitial velocity and
// p = P/rho_f:
//   d(eps U)/dt + div(eps U U) = -[eps] grad p + div(nu eps grad U) + eps g
//                                - (Ksl/rho)(U - Us)
// [eps] only for modelType A.  Ksl U is implicit (fvm::Sp); Ksl Us explicit.
// The pressure gradient and gravity act on the faces (pEqn.H), so that a bed
// keeps its drag/pressure balance across a step in eps.

// eps on the faces.  On boundaries the cell's eps: the momentum balance of a
// boundary face is the cell's (a bed sitting on the distributor feels its drag
// pressure gradient down to the inlet face); voidfraction's own boundary value
// only sets the gas flux there, phi = eps_b U_b.Sf (constrainPressure, pEqn.H).
surfaceScalarField voidfractionf("voidfractionf", fvc::interpolate(voidfraction));

// weight of grad p in eq. (8): 1 (model B) or eps (model A), cells and faces
volScalarField gradpWeightc("gradpWeightc", voidfraction);
if (!modelA)
{
    gradpWeightc = dimensionedScalar("one", dimless, 1.0);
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

// Resistance to the gas volume flux on the faces.  With U = q/eps the cell
// balance reads  (A/(eps w)) q = H/w - grad p + (eps/w) g,  w the weight of
// grad p.  Interpolating A/(eps w) (not 1/A) adds the resistances of the two
// half cells in series, so the pressure drop across the face at a bed
// surface is the bed's half-cell drag.  On boundaries: the cell's values.
const volScalarField A("A", UEqn.A());
const volScalarField AbyEps("AbyEps", A/(voidfraction*gradpWeightc));
surfaceScalarField AbyEpsf("AbyEpsf", fvc::interpolate(AbyEps));
surfaceScalarField gradpWeight("gradpWeight", fvc::interpolate(gradpWeightc));

forAll(voidfractionf.boundaryField(), patchi)
{
    if (!voidfractionf.boundaryField()[patchi].coupled())
    {
        voidfractionf.boundaryFieldRef()[patchi] =
            voidfraction.boundaryField()[patchi].patchInternalField();
        gradpWeight.boundaryFieldRef()[patchi] =
            gradpWeightc.boundaryField()[patchi].patchInternalField();
        AbyEpsf.boundaryFieldRef()[patchi] =
            A.boundaryField()[patchi].patchInternalField()
           /(voidfractionf.boundaryField()[patchi]*gradpWeight.boundaryField()[patchi]);
    }
}

// eps g of eq. (8) as a force through the faces
surfaceScalarField phig("phig", voidfractionf*(g & mesh.Sf()));

if (pimple.momentumPredictor())
{
    solve
    (
        UEqn
     ==
        reconstruct(phig - gradpWeight*fvc::snGrad(p)*mesh.magSf())
    );
}
