/*---------------------------------------------------------------------------*\
    cfdDem: DiFeliceDrag  (drag DiFelice;)

    Di Felice (1994), the seed paper's eqs. (9)-(13):
        f   = f0 eps^-(chi+1)                                          (9)
        f0  = 0.5 cd0 rho_f pi R^2 eps^2 |u - v| (u - v)               (10)
        chi = 3.7 - 0.65 exp(-(1.5 - log10 Re_p)^2/2)                  (11)
        cd0 = (0.63 + 4.8/sqrt(Re_p))^2                                (12)
        Re_p = 2 rho_f R eps |u - v|/mu_f                              (13)
    so beta = 0.5 rho_f pi R^2 (cd0 |u - v|) eps^(1 - chi), with
    cd0 |u - v| = (0.63 sqrt|u - v| + 4.8 sqrt(mu_f/(2 rho_f R eps)))^2,
    finite at zero slip (the Stokes-like limit).
\*---------------------------------------------------------------------------*/
#ifndef cfdDem_DiFeliceDrag_H
#define cfdDem_DiFeliceDrag_H

#include "dragModel.H"

namespace Foam
{
namespace cfdDem
{

class DiFeliceDrag : public dragModel
{
public:
    TypeName("DiFelice");

    DiFeliceDrag(const dictionary& dict, scalar rhoF, scalar muF) : dragModel(dict, rhoF, muF) {}

    scalar beta(scalar eps, scalar magUr, scalar R) const override;

    //- chi of eq. (11)
    static scalar chi(scalar Re);
};

} // namespace cfdDem
} // namespace Foam

#endif
