/*---------------------------------------------------------------------------*\
    cfdDem: prescribedBedSurface   (couplingModel)

    A bed of particles at rest (Us = 0) whose free surface moves
    analytically, for testing the gas solver with a moving eps field:

        z_s(t) = z0 + amplitude sin(2 pi frequency t)
        eps(z, t) = epsBed + (1 - epsBed) s(z - z_s(t))
        s(x) = 0 for x < -w/2,  (1 + sin(pi x/w))/2 for |x| <= w/2,  1 above

    with z the cell centre's coordinate along `axis` and w = `width`.

    Ksl:  KslModel constant:  Ksl = KslBed (1 - eps)/(1 - epsBed)
          KslModel DiFelice:  eqs. (9)-(13) summed over the (1 - eps)/V_p
            particles per unit volume, with the cell's |U - Us|: the coupled
            runs' own drag (DiFeliceDrag::beta, coupling/drag/DiFelice) times
            (1 - eps)/V_p, i.e.
              Ksl_B = 3/4 cd0 rho (1 - eps) eps^(1 - chi) |U - Us| / d
            (model B: F = Ksl_B (U - Us) is the total force, eq. (9));
              Ksl_A = eps Ksl_B
            (model A: drag = eps x eq. (9), the rest is -V_p grad p).

    constant/couplingProperties:
        couplingModel   prescribedBedSurface;
        modelType       B;
        prescribedBedSurfaceProps
        {
            epsBed      0.4;
            z0          0.05;      // [m]
            amplitude   0.01;      // [m]
            frequency   2;         // [1/s]
            width       0.004;     // [m] smoothing width of the surface
            axis        (0 0 1);   // optional, default (0 0 1)
            KslModel    DiFelice;  // or constant (then KslBed [kg/m3/s])
            particleDiameter 1e-3; // [m], DiFelice only
        }
    The gas rho and nu come from constant/transportProperties.
\*---------------------------------------------------------------------------*/

#ifndef cfdDem_prescribedBedSurface_H
#define cfdDem_prescribedBedSurface_H

#include "couplingModel.H"
#include "DiFeliceDrag.H"
#include "autoPtr.H"

namespace Foam
{
namespace cfdDem
{

class prescribedBedSurface
:
    public couplingModel
{
    const dictionary& props_;
    scalar epsBed_;
    scalar z0_;
    scalar amplitude_;
    scalar frequency_;
    scalar width_;
    vector axis_;
    word KslModel_;
    scalar KslBed_;
    scalar d_;
    bool modelA_;
    autoPtr<DiFeliceDrag> drag_;    // KslModel DiFelice: the particles' drag law

public:

    TypeName("prescribedBedSurface");

    prescribedBedSurface(const dictionary& dict, const fvMesh& mesh);

    virtual ~prescribedBedSurface() = default;

    //- Surface height z_s(t)
    scalar surfaceHeight(const scalar t) const;

    //- eps at height z and time t
    scalar bedVoidfraction(const scalar z, const scalar t) const;

    virtual void evolve
    (
        const volVectorField& U,
        const volScalarField& p,
        volScalarField& voidfraction,
        volScalarField& Ksl,
        volVectorField& Us
    );
};

} // End namespace cfdDem
} // End namespace Foam

#endif
