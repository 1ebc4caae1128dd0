/*---------------------------------------------------------------------------*\
    cfdDem: dragModel

    The fluid force on one particle as a coefficient beta [kg/s],
        f = beta (u - v),
    in the "model B" form (total fluid-particle force).  Selected by `drag` in
    constant/couplingProperties.
\*---------------------------------------------------------------------------*/
#ifndef cfdDem_dragModel_H
#define cfdDem_dragModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"

namespace Foam
{
namespace cfdDem
{

class dragModel
{
protected:
    const scalar rhoF_;     // gas density [kg/m3]
    const scalar muF_;      // gas dynamic viscosity [Pa s]

public:

    TypeName("dragModel");

    declareRunTimeSelectionTable
    (
        autoPtr, dragModel, dictionary,
        (const dictionary& dict, scalar rhoF, scalar muF), (dict, rhoF, muF)
    );

    dragModel(const dictionary&, scalar rhoF, scalar muF) : rhoF_(rhoF), muF_(muF) {}
    virtual ~dragModel() = default;

    static autoPtr<dragModel> New(const dictionary& dict, scalar rhoF, scalar muF);

    //- beta [kg/s] for a sphere of radius R at voidage eps and slip |u - v|
    virtual scalar beta(scalar eps, scalar magUr, scalar R) const = 0;
};

} // namespace cfdDem
} // namespace Foam

#endif
