// What one rank found in its part of a decomposed case, told by all: the finding of the
// lowest rank that has one (its file names its processor folder), empty if none has.
// A message built on every rank from its own part would name processor0 when another
// rank's part is wrong.
#ifndef cfdDem_firstOverRanks_H
#define cfdDem_firstOverRanks_H

#include "Pstream.H"
#include "string.H"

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

} // namespace cfdDem
} // namespace Foam

#endif
