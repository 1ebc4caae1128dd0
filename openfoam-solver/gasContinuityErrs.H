// Continuity error of eq. (7) after the pressure solve, as a fraction of the
// gas volume (dt-weighted, like OpenFOAM's continuityErrs.H)
{
    volScalarField contErr(fvc::ddt(voidfraction) + fvc::div(phi));

    const scalar sumLocalContErr = runTime.deltaTValue()
       *mag(contErr)().weightedAverage(mesh.V()).value();

    const scalar globalContErr = runTime.deltaTValue()
       *contErr.weightedAverage(mesh.V()).value();

    cumulativeContErr += globalContErr;

    Info<< "time step continuity errors (7) : sum local = " << sumLocalContErr
        << ", global = " << globalContErr
        << ", cumulative = " << cumulativeContErr << endl;
}
