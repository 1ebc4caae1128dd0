/*---------------------------------------------------------------------------*\
    cfdDem: particleLocator

    The cell of this processor's mesh holding a point.  Tries the cell found
    last time (the seed) and its face neighbours, then OpenFOAM's cell octree
    (polyMesh::cellTree) - never a linear search over cells.  -1: not in this
    processor's part of the mesh.
\*---------------------------------------------------------------------------*/
#ifndef cfdDem_particleLocator_H
#define cfdDem_particleLocator_H

#include "fvMesh.H"
#include "treeBoundBox.H"

namespace Foam
{
namespace cfdDem
{

class particleLocator
{
    const fvMesh& mesh_;
    treeBoundBox bounds_;           // of this processor's cells, slightly grown

public:

    explicit particleLocator(const fvMesh& mesh);

    //- Cell holding p, trying seed (and its neighbours) first
    label find(const point& p, label seed = -1) const;

    //- False when no point within R of c can be on this processor
    bool mayHold(const point& c, scalar R) const
    {
        return bounds_.overlaps(c, R*R);
    }

    //- True when p is in celli (face planes: exact for convex cells)
    bool inCell(const point& p, label celli) const
    {
        return mesh_.pointInCell(p, celli, polyMesh::FACE_PLANES);
    }
};

} // namespace cfdDem
} // namespace Foam

#endif
