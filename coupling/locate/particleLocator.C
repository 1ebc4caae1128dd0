#include "particleLocator.H"
#include "indexedOctree.H"
#include "treeDataCell.H"

Foam::cfdDem::particleLocator::particleLocator(const fvMesh& mesh)
:
    mesh_(mesh),
    bounds_(mesh.nCells() ? boundBox(mesh.points(), false) : boundBox::invertedBox)
{
    if (mesh.nCells())
    {
        bounds_.inflate(1e-9);
        mesh.cellTree();            // build the octree once, up front
        mesh.cellCells();
    }
}

Foam::label Foam::cfdDem::particleLocator::find(const point& p, label seed) const
{
    if (seed >= 0)
    {
        if (inCell(p, seed)) return seed;
        for (const label nbr : mesh_.cellCells()[seed])
        {
            if (inCell(p, nbr)) return nbr;
        }
    }
    if (!mesh_.nCells() || !bounds_.contains(p)) return -1;
    return mesh_.cellTree().findInside(p);
}
