// What one rank found in its part of a decomposed case, told by all: the finding of the
// lowest rank that has one (its file names its processor folder), empty if none has.
// A message built on every rank from its own part would name processor0 when another
// rank's part is wrong.
#ifndef cfdDem_firstOverRanks_H
#define cfdDem_firstOverRanks_H

#include "Pstream.H"
#include "string.H"
#include "OStringStream.H"

namespace Foam
{
namespace cfdDem
{

inline string firstOverRanks(const string& mine)
{
    if (!Pstream::parRun()) return mine;
    List<string> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = mine;
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    for (const string& s : all)
    {
        if (!s.empty()) return s;
    }
    return string::null;
}

// The first cell or patch face of a field read from a file whose value is outside what the
// solver takes (bad(value) true), "<file>: cell 12 has (0 0 1e300)", told by all ranks;
// empty if none has one
template<class FieldType, class Bad>
inline string firstOutside(const FieldType& f, Bad bad)
{
    OStringStream where;
    forAll(f, i)
    {
        if (bad(f[i]))
        {
            where << f.objectPath().c_str() << ": cell " << i << " has " << f[i];
            break;
        }
    }
    forAll(f.boundaryField(), patchi)
    {
        const auto& pf = f.boundaryField()[patchi];
        forAll(pf, i)
        {
            if (where.str().empty() && bad(pf[i]))
            {
                where << f.objectPath().c_str() << ": patch " << pf.patch().name().c_str()
                    << ", face " << i << " has " << pf[i];
            }
        }
    }
    return firstOverRanks(where.str());
}

} // namespace cfdDem
} // namespace Foam

#endif
