/*---------------------------------------------------------------------------*\
    cfdDem: particleLocator

    The cell of this processor's mesh holding a point.

    Structured meshes (every cell an axis-aligned box of one rectilinear
    lattice, as blockMesh writes them, also after a decomposition): the cell
    comes from the point's lattice index, three binary searches in the
    lattice coordinates and one table look-up - no face tests, no octree.
    Detected once at construction (each cell's points must be the 8 corners of
    its lattice box); otherwise:

    General meshes: the cell found last time (the seed), its face neighbours,
    then OpenFOAM's cell octree (polyMesh::cellTree) - never a linear search.

    -1: not in this processor's part of the mesh.
\*---------------------------------------------------------------------------*/
#ifndef cfdDem_particleLocator_H
#define cfdDem_particleLocator_H

#include "fvMesh.H"
#include "treeBoundBox.H"
#include <vector>

namespace Foam
{
namespace cfdDem
{

class particleLocator
{
    const fvMesh& mesh_;
    treeBoundBox bounds_;           // of this processor's cells, slightly grown

    // structured lattice (empty when the mesh is not one)
    std::vector<double> coord_[3];  // lattice planes per direction, ascending
    std::vector<label> cellAt_;     // cell of lattice box (i, j, k), -1: none here
    double invSpacing_[3] = {0, 0, 0};  // intervals / extent: the first guess of an interval

    //- The interval [c[k], c[k+1]) of the lattice planes c holding x (the top plane: the
    //  last interval), for x in [c.front(), c.back()]: guessed from the mean spacing and
    //  corrected against the planes, the same k as a binary search, without one
    static std::size_t interval(const std::vector<double>& c, double inv, double x)
    {
        const long last = long(c.size()) - 2;
        long k = long((x - c.front())*inv);
        k = k < 0 ? 0 : (k > last ? last : k);
        if (x < c[k])
        {
            do { --k; } while (k > 0 && x < c[k]);
        }
        else
        {
            while (k < last && x >= c[k + 1]) ++k;
        }
        return std::size_t(k);
    }

    //- Detect a rectilinear lattice of box cells, fill coord_ and cellAt_
    bool detectLattice();

    label findInLattice(const point& p) const;

public:

    explicit particleLocator(const fvMesh& mesh);

    //- Cell holding p, trying seed (and its neighbours) first
    label find(const point& p, label seed = -1) const
    {
        return structured() ? findInLattice(p) : findGeneral(p, seed);
    }

    label findGeneral(const point& p, label seed) const;

    //- True when the mesh is a lattice of box cells (the fast path)
    bool structured() const { return !cellAt_.empty(); }

    //- Structured meshes: the lattice interval along direction d holding the
    //  coordinate x (the top plane: the last interval); -1 outside the lattice (also NaN)
    label latticeInterval(direction d, scalar x) const
    {
        const auto& c = coord_[d];
        if (!(x >= c.front() && x <= c.back())) return -1;
        return label(interval(c, invSpacing_[d], x));
    }

    //- Structured meshes: the cell of lattice box (i, j, k); -1: none on this processor
    label latticeCell(label i, label j, label k) const
    {
        return cellAt_[i + (coord_[0].size() - 1)*(j + (coord_[1].size() - 1)*k)];
    }

    // structured meshes: true when every point within r of c (each coordinate
    // c_d - r ... c_d + r) lies in the lattice box holding c; false otherwise
    // and always on general meshes
    bool insideOneBox(const point& c, scalar r) const;

    //- This processor's cells' bounding box, slightly grown (inverted: no cells)
    const treeBoundBox& bounds() const { return bounds_; }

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
