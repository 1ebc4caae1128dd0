#include "tetWeights.H"
#include "polyMeshTetDecomposition.H"
#include "cellPointWeight.H"

Foam::cfdDem::tetWeights::tetWeights(const fvMesh& mesh)
:
    mesh_(mesh),
    cellTets_(mesh.nCells())
{
    // the faces' base points are found collectively (a parallel face swap) the first time
    // they are asked for: here, on every rank, as interpolationCellPoint does, not in the
    // first find() of a rank that holds a particle
    (void)mesh_.tetBasePtIs();
    forAll(cellTets_, celli)
    {
        cellTets_[celli] = polyMeshTetDecomposition::cellTetIndices(mesh_, celli);
    }
}


Foam::cfdDem::tetWeights::weights Foam::cfdDem::tetWeights::find
(
    const point& position,
    label celli
) const
{
    // cellPointWeight::findTetrahedron with the cell's tetrahedra of the constructor
    const scalar tol = cellPointWeight::tol;
    const List<tetIndices>& cellTets = cellTets_[celli];
    const scalar cellVolume = mesh_.cellVolumes()[celli];
    weights out;
    out.cell = celli;
    forAll(cellTets, tetI)
    {
        const tetIndices& tetIs = cellTets[tetI];
        const scalar det = tetIs.tet(mesh_).pointToBarycentric(position, out.w);
        if (mag(det/cellVolume) > tol)
        {
            const scalar& u = out.w[0];
            const scalar& v = out.w[1];
            const scalar& w = out.w[2];
            if ((u + tol > 0) && (v + tol > 0) && (w + tol > 0) && (u + v + w < 1 + tol))
            {
                out.face = tetIs.faceTriIs(mesh_);
                return out;
            }
        }
    }
    // no tetrahedron holds it (a position on or just outside the cell): the nearest
    scalar minNearDist = VGREAT;
    label nearestTetI = -1;
    forAll(cellTets, tetI)
    {
        const scalar nearDist = cellTets[tetI].tet(mesh_).nearestPoint(position).distance();
        if (nearDist < minNearDist)
        {
            minNearDist = nearDist;
            nearestTetI = tetI;
        }
    }
    const tetIndices& tetIs = cellTets[nearestTetI];
    out.w = tetIs.tet(mesh_).pointToBarycentric(position);
    out.face = tetIs.faceTriIs(mesh_);
    return out;
}
