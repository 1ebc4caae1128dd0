/*---------------------------------------------------------------------------*\
  tetWeights: OpenFOAM's cellPoint interpolation at a particle, with each cell's
  tetrahedra decomposed once.

  interpolationCellPoint finds the tetrahedron (cell centre, face base point, two face
  points) holding the particle and weighs the cell value and the three point values by
  the particle's barycentric coordinates in it. OpenFOAM's cellPointWeight rebuilds the
  cell's list of tetrahedra for every particle (an allocation and the face
  decomposition, every coupling); the mesh does not move, so here the lists are built
  once, and with them the part of each tetrahedron's barycentric coordinates that
  depends on the tetrahedron alone (the inverse of its edge matrix, its determinant
  and its face's three points): a particle then costs a matrix-vector product per
  tetrahedron tried. The search, the tolerance and the fallback to the nearest
  tetrahedron are cellPointWeight::findTetrahedron's, in its order, and the
  coordinates are tetrahedron::pointToBarycentric's operations in its order: the
  weights and the interpolated values are the same to the bit (tetWeightsCheck).
  Memory: about 120 bytes per tetrahedron, 12 tetrahedra per hexahedral cell.
\*---------------------------------------------------------------------------*/
#ifndef cfdDem_tetWeights_H
#define cfdDem_tetWeights_H

#include "fvMesh.H"
#include "tetIndices.H"
#include "barycentric.H"
#include "triFace.H"

namespace Foam
{
namespace cfdDem
{

class tetWeights
{
public:
    //- the tetrahedron of one position and its weights
    struct weights
    {
        label cell;
        barycentric w;
        triFace face;
    };

    explicit tetWeights(const fvMesh& mesh);

    //- the weights of `position` in cell `celli` (cellPointWeight(mesh, position, celli))
    weights find(const point& position, label celli) const;

    //- interpolationCellPoint<Type>::interpolate(cellPointWeight): the cell value and
    //  the three point values, in its order of summation
    template<class Type>
    static Type interpolate(const UList<Type>& cellValues, const UList<Type>& pointValues, const weights& tw)
    {
        Type t = cellValues[tw.cell]*tw.w[0];
        t += pointValues[tw.face[0]]*tw.w[1];
        t += pointValues[tw.face[1]]*tw.w[2];
        t += pointValues[tw.face[2]]*tw.w[3];
        return t;
    }

private:
    //- a tetrahedron's position -> barycentric coordinates (pointToBarycentric's
    //  inv(t, det t) and fourth point d) and the face points its weights go to
    struct barycentricMap
    {
        tensor inverse;
        point origin;
        scalar det;         // |det| < SMALL: degenerate, pointToBarycentric's (1/4, 1/4, 1/4, 1/4)
        triFace face;
    };

    const fvMesh& mesh_;
    List<List<tetIndices>> cellTets_;     // per cell, built once
    labelList cellStart_;                 // cell c's tetrahedra: maps_[cellStart_[c] .. cellStart_[c + 1])
    List<barycentricMap> maps_;
};

} // namespace cfdDem
} // namespace Foam

#endif
