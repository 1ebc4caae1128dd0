/*---------------------------------------------------------------------------*\
    cfdDem: checkedEntry

    A dictionary entry read with its rule, as OpenFOAM's getCheck does, but a
    value that breaks the rule is refused naming the file, the entry, the value
    and the rule (getCheck names only the entry):

        alphaMin_ = checkedEntry<scalar>(d, "alphaMin", 0.3,
            [](scalar a){ return a > 0 && a < 1; }, "in (0, 1)");
\*---------------------------------------------------------------------------*/

#ifndef cfdDem_checkedEntry_H
#define cfdDem_checkedEntry_H

#include "dictionary.H"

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

} // namespace cfdDem
} // namespace Foam

#endif
