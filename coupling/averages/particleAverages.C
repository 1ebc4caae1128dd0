#include "particleAverages.H"

Foam::IOobject Foam::cfdDem::particleAverages::io(const fvMesh& mesh, const word& name)
{
    return IOobject(name, mesh.time().timeName(), mesh, IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE);
}

Foam::cfdDem::particleAverages::particleAverages(const fvMesh& mesh, scalar from, scalar T0)
:
    mesh_(mesh),
    from_(from),
    T_(T0),
    solidFraction_(io(mesh, "solidFractionMean"), mesh, dimensionedScalar(dimless, Zero), "zeroGradient"),
    particleVelocity_(io(mesh, "particleVelocityMean"), mesh, dimensionedVector(dimVelocity, Zero), "zeroGradient"),
    particleFraction_(io(mesh, "particleFractionMean"), mesh, dimensionedScalar(dimless, Zero), "zeroGradient"),
    alphaT_(mesh.nCells(), 0.0),
    volumeT_(mesh.nCells(), 0.0),
    momentumT_(mesh.nCells(), Zero)
{
    if (T_ > 0)
    {
        // a continued run: the sums from the checkpoint's means
        const word t(mesh.time().timeName());
        for (const word f : {"solidFractionMean", "particleVelocityMean", "particleFractionMean"})
        {
            if (!isFile(mesh.time().path()/t/f) && !isFile(mesh.time().path()/t/(f + ".gz")))
            {
                FatalErrorInFunction
                    << "checkpoint " << t << "/ has averagingTime " << T_ << " s in cfdDemState but no "
                    << f << " field: the averages cannot be continued" << exit(FatalError);
            }
        }
        const scalarField& V = mesh.V();
        alphaT_ = solidFraction_.primitiveField()*T_;
        volumeT_ = particleFraction_.primitiveField()*V*T_;
        momentumT_ = particleVelocity_.primitiveField()*volumeT_;
    }
}

void Foam::cfdDem::particleAverages::add(const scalarField& Vs, const particleCloud& P, scalar dt)
{
    if (mesh_.time().value() <= from_ + 1e-9*dt) return;
    const scalarField& V = mesh_.V();
    alphaT_ += Vs/V*dt;
    for (label i = 0; i < P.n; ++i)
    {
        const label c = P.cell[i];
        if (c < 0) continue;
        const scalar w = P.volume(i)*dt;
        volumeT_[c] += w;
        momentumT_[c] += w*P.velocity(i);
    }
    T_ += dt;
    // the means are only read when the time is written: a write time (known before the
    // step's exchange) or the last step (the solver always writes it)
    const Time& t = mesh_.time();
    if (t.writeTime() || t.value() + 0.5*t.deltaTValue() >= t.endTime().value()) update();
}

void Foam::cfdDem::particleAverages::update()
{
    if (T_ <= 0) return;
    const scalarField& V = mesh_.V();
    solidFraction_.primitiveFieldRef() = alphaT_/T_;
    particleFraction_.primitiveFieldRef() = volumeT_/(V*T_);
    vectorField& u = particleVelocity_.primitiveFieldRef();
    forAll(u, c)
    {
        u[c] = volumeT_[c] > 0 ? momentumT_[c]/volumeT_[c] : Zero;   // no particle yet: 0
    }
    solidFraction_.correctBoundaryConditions();
    particleFraction_.correctBoundaryConditions();
    particleVelocity_.correctBoundaryConditions();
}
