#include "diffusionSmoothing.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "zeroGradientFvPatchFields.H"

Foam::cfdDem::diffusionSmoothing::diffusionSmoothing(const fvMesh& mesh, scalar length)
:
    mesh_(mesh),
    length_(length),
    steps_(0),
    dtau_(0)
{
    if (length_ <= 0) return;
    // the largest explicit step: sum_f |S_f| deltaCoeff_f dtau / V_c <= 1/2 in every cell
    scalarField coeff(mesh_.nCells(), 0.0);
    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    const surfaceScalarField& dc = mesh_.deltaCoeffs();
    const surfaceScalarField& magSf = mesh_.magSf();
    forAll(own, facei)
    {
        const scalar a = magSf[facei]*dc[facei];
        coeff[own[facei]] += a;
        coeff[nei[facei]] += a;
    }
    forAll(mesh_.boundary(), patchi)
    {
        const fvPatch& p = mesh_.boundary()[patchi];
        if (!p.coupled()) continue;
        const labelUList& fc = p.faceCells();
        forAll(fc, i)
        {
            coeff[fc[i]] += magSf.boundaryField()[patchi][i]*dc.boundaryField()[patchi][i];
        }
    }
    const scalar cmax = gMax(coeff/mesh_.V());
    const scalar tau = 0.5*sqr(length_);
    // a length of many cells (a value in mm read as m) would take millions of sweeps per
    // coupling (or overflow the count): refused; 1e4 sweeps is a length of about 40 cells
    // of a 3-D hexahedral mesh (about 6 (L/dx)^2 sweeps)
    const scalar sweeps = tau*cmax/0.5;
    if (!(sweeps <= 1e4))
    {
        FatalErrorInFunction
            << (mesh_.time().globalPath()/mesh_.time().constant()/"couplingProperties").c_str()
            << ": smoothingLength " << length_ << " m needs " << sweeps
            << " diffusion sweeps per coupling on this mesh (more than 1e4, a length of about"
            << " 40 cells); it is in m, and a few particle diameters are usual"
            << exit(FatalError);
    }
    steps_ = label(std::ceil(sweeps - 1e-12));
    steps_ = max(steps_, label(1));
    dtau_ = tau/steps_;
}

template<class Type>
void Foam::cfdDem::diffusionSmoothing::smoothField(Field<Type>& f) const
{
    typedef GeometricField<Type, fvPatchField, volMesh> fieldType;
    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    const surfaceScalarField& dc = mesh_.deltaCoeffs();
    const surfaceScalarField& magSf = mesh_.magSf();
    const scalarField& V = mesh_.V();

    // zero flux through every boundary; processor patches exchange the neighbour's cells
    fieldType vf
    (
        IOobject("smoothed", mesh_.time().timeName(), mesh_, IOobject::NO_READ, IOobject::NO_WRITE, false),
        mesh_,
        dimensioned<Type>("zero", dimless, Zero),
        zeroGradientFvPatchField<Type>::typeName
    );
    for (label step = 0; step < steps_; ++step)
    {
        vf.primitiveFieldRef() = f;
        vf.correctBoundaryConditions();
        Field<Type> change(f.size(), Zero);
        forAll(own, facei)
        {
            const Type flux = (dtau_*magSf[facei]*dc[facei])*(f[nei[facei]] - f[own[facei]]);
            change[own[facei]] += flux;
            change[nei[facei]] -= flux;
        }
        forAll(mesh_.boundary(), patchi)
        {
            const fvPatch& p = mesh_.boundary()[patchi];
            if (!p.coupled()) continue;
            const Field<Type> fn(vf.boundaryField()[patchi].patchNeighbourField());
            const labelUList& fc = p.faceCells();
            forAll(fc, i)
            {
                change[fc[i]] += (dtau_*magSf.boundaryField()[patchi][i]*dc.boundaryField()[patchi][i])
                                *(fn[i] - f[fc[i]]);
            }
        }
        forAll(f, c)
        {
            f[c] += change[c]/V[c];
        }
    }
}

void Foam::cfdDem::diffusionSmoothing::smooth(scalarField& f) const
{
    if (active()) smoothField(f);
}

void Foam::cfdDem::diffusionSmoothing::smooth(vectorField& f) const
{
    if (active()) smoothField(f);
}
