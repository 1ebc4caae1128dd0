#include "tetWeights.H"
#include "polyMeshTetDecomposition.H"
#include "cellPointWeight.H"

Foam::cfdDem::tetWeights::tetWeights(const fvMesh& mesh)
:
    mesh_(mesh),
    cellTets_(mesh.nCells()),
    cellStart_(mesh.nCells() + 1, 0)
{
    // the faces' base points are found collectively (a parallel face swap) the first time
    // they are asked for: here, on every rank, as interpolationCellPoint does, not in the
    // first find() of a rank that holds a particle
    (void)mesh_.tetBasePtIs();
    forAll(cellTets_, celli)
    {
        cellTets_[celli] = polyMeshTetDecomposition::cellTetIndices(mesh_, celli);
        cellStart_[celli + 1] = cellStart_[celli] + cellTets_[celli].size();
    }

    // each tetrahedron's map from a position to its barycentric coordinates: the part of
    // tetrahedron::pointToBarycentric that depends on the tetrahedron alone, with the
    // same operations in the same order
    maps_.setSize(cellStart_[mesh.nCells()]);
    forAll(cellTets_, celli)
    {
        forAll(cellTets_[celli], tetI)
        {
            const tetIndices& tetIs = cellTets_[celli][tetI];
            const tetPointRef tet = tetIs.tet(mesh_);
            barycentricMap& m = maps_[cellStart_[celli] + tetI];
            const vector e0(tet.a() - tet.d());
            const vector e1(tet.b() - tet.d());
            const vector e2(tet.c() - tet.d());
            const tensor t
            (
                e0.x(), e1.x(), e2.x(),
                e0.y(), e1.y(), e2.y(),
                e0.z(), e1.z(), e2.z()
            );
            m.det = det(t);
            m.inverse = Foam::mag(m.det) < SMALL ? tensor::zero : inv(t, m.det);
            m.origin = tet.d();
            m.face = tetIs.faceTriIs(mesh_);
        }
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
    const scalar cellVolume = mesh_.cellVolumes()[celli];
    weights out;
    out.cell = celli;
    for (label k = cellStart_[celli]; k < cellStart_[celli + 1]; ++k)
    {
        const barycentricMap& m = maps_[k];
        if (Foam::mag(m.det) < SMALL)
        {
            out.w = barycentric(0.25, 0.25, 0.25, 0.25);    // as pointToBarycentric
        }
        else
        {
            const vector res = m.inverse & (position - m.origin);
            out.w[0] = res.x();
            out.w[1] = res.y();
            out.w[2] = res.z();
            out.w[3] = 1 - cmptSum(res);
        }
        if (mag(m.det/cellVolume) > tol)
        {
            const scalar& u = out.w[0];
            const scalar& v = out.w[1];
            const scalar& w = out.w[2];
            if ((u + tol > 0) && (v + tol > 0) && (w + tol > 0) && (u + v + w < 1 + tol))
            {
                out.face = m.face;
                return out;
            }
        }
    }

    // no tetrahedron holds it (a position on or just outside the cell): the nearest
    const List<tetIndices>& cellTets = cellTets_[celli];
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
    out.face = maps_[cellStart_[celli] + nearestTetI].face;
    return out;
}
