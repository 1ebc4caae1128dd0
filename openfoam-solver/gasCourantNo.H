// Courant number of the interstitial gas velocity, |phi|/eps_f over the cell
scalar CoNum = 0.0;
scalar meanCoNum = 0.0;
{
    const scalarField sumPhi
    (
        fvc::surfaceSum(mag(phi)/fvc::interpolate(voidfraction))().primitiveField()
    );

    CoNum = 0.5*gMax(sumPhi/mesh.V().field())*runTime.deltaTValue();
    meanCoNum = 0.5*(gSum(sumPhi)/gSum(mesh.V().field()))*runTime.deltaTValue();
}
Info<< "Courant Number mean: " << meanCoNum << " max: " << CoNum << endl;
