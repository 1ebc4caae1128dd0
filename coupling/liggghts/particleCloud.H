/*---------------------------------------------------------------------------*\
    cfdDem: particleCloud

    The particles of one coupling step as plain arrays, with the cell each centre
    lies in on this processor (-1: elsewhere or outside the mesh; radius 0: unused id).
    exchange allreduce: every particle on every rank, index = LIGGGHTS id - 1.
    exchange manyToMany (distributed): only the particles this rank received, with
    their ids (tag), the one rank counting each (primary) and the ids LIGGGHTS
    removed since the last exchange (gone, the same on every rank).
\*---------------------------------------------------------------------------*/
#ifndef cfdDem_particleCloud_H
#define cfdDem_particleCloud_H

#include "labelList.H"
#include "vector.H"
#include "mathematicalConstants.H"
#include <vector>

namespace Foam
{
namespace cfdDem
{

struct particleCloud
{
    std::vector<double> x, v, r;    // [3n], [3n], [n]
    labelList cell;                 // [n]
    label n = 0;

    bool distributed = false;
    std::vector<label> tag;         // [n], distributed only
    std::vector<char> primary;      // [n], distributed only: counted by this rank
    labelList gone;                 // distributed only

    label id(label i) const { return distributed ? tag[i] : i + 1; }
    //- Counted here (every particle is counted on exactly one rank)
    bool counted(label i) const { return !distributed || primary[i]; }

    point position(label i) const { return point(x[3*i], x[3*i+1], x[3*i+2]); }
    vector velocity(label i) const { return vector(v[3*i], v[3*i+1], v[3*i+2]); }
    scalar radius(label i) const { return r[i]; }
    scalar volume(label i) const
    {
        return 4.0/3.0*constant::mathematical::pi*r[i]*r[i]*r[i];
    }
};

} // namespace cfdDem
} // namespace Foam

#endif
