/*---------------------------------------------------------------------------*\
    cfdDem: checkedEntry

    A dictionary entry read with its rule, as OpenFOAM's getCheck does, but a
    value that breaks the rule is refused naming the file, the entry, the value
    and the rule (getCheck names only the entry):

        alphaMin_ = checkedEntry<scalar>(d, "alphaMin", 0.3,
            [](scalar a){ return a > 0 && a < 1; }, "in (0, 1)");

    and a dimensioned entry in other units than the expected ones is refused with
    an exit (OpenFOAM's own check aborts, with a stack trace and SIGABRT):

        rho = dimensionedEntry(transportProperties, "rho", dimDensity);
\*---------------------------------------------------------------------------*/

#ifndef cfdDem_checkedEntry_H
#define cfdDem_checkedEntry_H

#include "dictionary.H"
#include "dimensionedScalar.H"

namespace Foam
{
namespace cfdDem
{

// the entry, or deflt when there is none; stops unless ok(value)
template<class T, class Predicate>
T checkedEntry(const dictionary& d, const word& key, const T& deflt, Predicate ok, const char* rule)
{
    const T value(d.getOrDefault<T>(key, deflt));
    if (!ok(value))
    {
        FatalIOErrorInFunction(d)
            << "Entry '" << key << "' is " << value << ": it must be " << rule
            << exit(FatalIOError);
    }
    return value;
}

// a required entry; stops unless ok(value)
template<class T, class Predicate>
T checkedEntry(const dictionary& d, const word& key, Predicate ok, const char* rule)
{
    const T value(d.get<T>(key));
    if (!ok(value))
    {
        FatalIOErrorInFunction(d)
            << "Entry '" << key << "' is " << value << ": it must be " << rule
            << exit(FatalIOError);
    }
    return value;
}

// a required scalar in the units dims: "key value;" or "key [dims] value;"; stops when
// the entry gives other units
inline dimensionedScalar dimensionedEntry(const dictionary& d, const word& key, const dimensionSet& dims)
{
    const entry* e = d.findEntry(key, keyType::LITERAL);
    if (!e)
    {
        FatalIOErrorInFunction(d)
            << "Entry '" << key << "' not found in dictionary " << d.name()
            << exit(FatalIOError);
    }
    bool unitsGiven = false;
    for (const token& t : e->stream())
    {
        unitsGiven = unitsGiven || t == token::BEGIN_SQR;
    }
    if (!unitsGiven)
    {
        return dimensionedScalar(key, dims, d);
    }
    const dimensionedScalar value(key, d);    // the units as given, compared here
    if (value.dimensions() != dims)
    {
        FatalIOErrorInFunction(d)
            << "Entry '" << key << "' has the dimensions " << value.dimensions()
            << ": it must be " << dims << " (or no dimensions, meaning these)"
            << exit(FatalIOError);
    }
    return value;
}

} // namespace cfdDem
} // namespace Foam

#endif
