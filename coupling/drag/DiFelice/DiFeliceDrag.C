#include "DiFeliceDrag.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace cfdDem
{
    defineTypeNameAndDebug(DiFeliceDrag, 0);
    addToRunTimeSelectionTable(dragModel, DiFeliceDrag, dictionary);
}
}

Foam::scalar Foam::cfdDem::DiFeliceDrag::chi(scalar Re)
{
    const scalar l = 1.5 - Foam::log10(Foam::max(Re, VSMALL));
    return 3.7 - 0.65*Foam::exp(-0.5*l*l);                       // (11)
}

Foam::scalar Foam::cfdDem::DiFeliceDrag::beta(scalar eps, scalar magUr, scalar R) const
{
    const scalar Re = 2*rhoF_*R*eps*magUr/muF_;                   // (13)
    const scalar a = 0.63*Foam::sqrt(magUr) + 4.8*Foam::sqrt(muF_/(2*rhoF_*R*eps));
    const scalar cd0MagUr = a*a;                                  // (12) x |u - v|
    const scalar f0PerUr = 0.5*cd0MagUr*rhoF_*constant::mathematical::pi*R*R*eps*eps; // (10)
    return f0PerUr*Foam::pow(eps, -(chi(Re) + 1));               // (9)
}
