#include "particleLocator.H"
#include "indexedOctree.H"
#include "treeDataCell.H"
#include <algorithm>

Foam::cfdDem::particleLocator::particleLocator(const fvMesh& mesh)
:
    mesh_(mesh),
    bounds_(mesh.nCells() ? boundBox(mesh.points(), false) : boundBox::invertedBox)
{
    if (mesh.nCells())
    {
        bounds_.inflate(1e-9);
        if (!detectLattice())
        {
            mesh.cellTree();            // build the octree once, up front
            mesh.cellCells();
        }
    }
    Info<< "cfdDem locate: " << (structured() ? "structured lattice " : "seed + octree, ")
        << (structured()
            ? word(Foam::name(label(coord_[0].size() - 1)) + "x"
                 + Foam::name(label(coord_[1].size() - 1)) + "x"
                 + Foam::name(label(coord_[2].size() - 1)))
            : word(Foam::name(mesh.nCells()) + " cells"))
        << endl;
}

bool Foam::cfdDem::particleLocator::detectLattice()
{
    const pointField& pts = mesh_.points();
    const scalar tol = 1e-9*mag(bounds_.span());

    // the distinct point coordinates per direction
    for (direction d = 0; d < 3; ++d)
    {
        std::vector<double> c(pts.size());
        forAll(pts, i) c[i] = pts[i][d];
        std::sort(c.begin(), c.end());
        std::vector<double>& u = coord_[d];
        for (const double x : c)
        {
            if (u.empty() || x - u.back() > tol) u.push_back(x);
        }
    }
    const std::size_t nx = coord_[0].size() - 1, ny = coord_[1].size() - 1, nz = coord_[2].size() - 1;
    if (nx*ny*nz > std::size_t(8*mesh_.nCells() + 1024))
    {
        // the lattice would be mostly empty (a mesh that is not a block)
        for (auto& c : coord_) c.clear();
        return false;
    }
    cellAt_.assign(nx*ny*nz, -1);

    auto index = [&](direction d, scalar x)
    {
        const auto& c = coord_[d];
        return label(std::lower_bound(c.begin(), c.end(), x - tol) - c.begin());
    };

    // each cell: 8 points, its box spans exactly one lattice interval per direction
    bool ok = true;
    const labelListList& cellPoints = mesh_.cellPoints();
    forAll(cellPoints, celli)
    {
        const labelList& cp = cellPoints[celli];
        if (cp.size() != 8 || mesh_.cells()[celli].size() != 6) { ok = false; break; }
        label lo[3], hi[3];
        for (direction d = 0; d < 3; ++d) { lo[d] = labelMax; hi[d] = -1; }
        for (const label pi : cp)
        {
            for (direction d = 0; d < 3; ++d)
            {
                const label k = index(d, pts[pi][d]);
                lo[d] = min(lo[d], k);
                hi[d] = max(hi[d], k);
            }
        }
        // every corner of the box must be a point of the cell
        label corners = 0;
        for (const label pi : cp)
        {
            label bits = 0;
            for (direction d = 0; d < 3; ++d)
            {
                const label k = index(d, pts[pi][d]);
                if (k == hi[d]) bits |= (1 << d);
                else if (k != lo[d]) bits = -64;
            }
            if (bits >= 0) corners |= (1 << bits);
        }
        if (corners != 255 || hi[0] != lo[0] + 1 || hi[1] != lo[1] + 1 || hi[2] != lo[2] + 1)
        {
            ok = false;
            break;
        }
        label& slot = cellAt_[std::size_t(lo[0]) + nx*(std::size_t(lo[1]) + ny*std::size_t(lo[2]))];
        if (slot >= 0) { ok = false; break; }
        slot = celli;
    }
    if (!ok)
    {
        cellAt_.clear();
        for (auto& c : coord_) c.clear();
    }
    else
    {
        for (direction d = 0; d < 3; ++d)
        {
            const auto& c = coord_[d];
            invSpacing_[d] = double(c.size() - 1)/(c.back() - c.front());
        }
    }
    return ok;
}

Foam::label Foam::cfdDem::particleLocator::findInLattice(const point& p) const
{
    label ijk[3];
    for (direction d = 0; d < 3; ++d)
    {
        // the interval [c[k], c[k+1]) holding p; the top plane belongs to the last one
        ijk[d] = latticeInterval(d, p[d]);
        if (ijk[d] < 0) return -1;                                  // also NaN
    }
    return latticeCell(ijk[0], ijk[1], ijk[2]);
}

Foam::label Foam::cfdDem::particleLocator::findGeneral(const point& p, label seed) const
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

bool Foam::cfdDem::particleLocator::insideOneBox(const point& c, scalar r) const
{
    if (!structured()) return false;
    for (direction d = 0; d < 3; ++d)
    {
        const auto& x = coord_[d];
        const scalar lo = c[d] - r, hi = c[d] + r;
        if (!(lo >= x.front() && hi < x.back())) return false;      // also NaN
        // the same interval [x[k], x[k+1]) as findInLattice for both ends
        if (hi >= x[interval(x, invSpacing_[d], lo) + 1]) return false;
    }
    return true;
}
