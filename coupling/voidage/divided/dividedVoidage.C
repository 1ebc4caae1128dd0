#include "dividedVoidage.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace cfdDem
{
    defineTypeNameAndDebug(dividedVoidage, 0);
    addToRunTimeSelectionTable(voidageModel, dividedVoidage, dictionary);
}
}

Foam::cfdDem::dividedVoidage::dividedVoidage(const dictionary& dict, const fvMesh& mesh)
:
    voidageModel(dict, mesh),
    offsets_(),
    weight_(1.0/29.0),
    reach_(0)
{
    List<vector> dirs;
    for (direction d = 0; d < 3; ++d)
    {
        vector e(Zero);
        e[d] = 1;
        dirs.append(e);
        dirs.append(-e);
    }
    for (const scalar a : {-1.0, 1.0})
        for (const scalar b : {-1.0, 1.0})
            for (const scalar c : {-1.0, 1.0})
                dirs.append(vector(a, b, c)/Foam::sqrt(3.0));

    // volume fractions inside radius r: (r/R)^3
    const scalar core = 1.0/29.0, inner = 15.0/29.0;
    const scalar r1 = Foam::cbrt(0.5*(core + inner));     // halves shell 1
    const scalar r2 = Foam::cbrt(0.5*(inner + 1.0));      // halves shell 2

    offsets_.append(Zero);
    for (const vector& e : dirs) offsets_.append(r1*e);
    for (const vector& e : dirs) offsets_.append(r2*e);

    // the farthest a sub-point lies from the centre along an axis, in radii
    for (const vector& o : offsets_) reach_ = max(reach_, cmptMax(cmptMag(o)));

    // the distinct coordinates of the sub-points per direction (exact equality: the same
    // bits give the same c[d] + R o[d])
    axisIndex_.setSize(offsets_.size());
    forAll(offsets_, k)
    {
        for (direction d = 0; d < 3; ++d)
        {
            const scalar x = offsets_[k][d];
            label u = axisValues_[d].find(x);
            if (u < 0)
            {
                u = axisValues_[d].size();
                axisValues_[d].append(x);
            }
            axisIndex_[k][d] = u;
        }
    }
    for (direction d = 0; d < 3; ++d)
    {
        if (axisValues_[d].size() > maxAxisValues)
        {
            FatalErrorInFunction << "dividedVoidage: " << axisValues_[d].size()
                << " distinct sub-point coordinates, at most " << maxAxisValues << exit(FatalError);
        }
    }
}

void Foam::cfdDem::dividedVoidage::distribute
(
    const particleCloud& P,
    const particleLocator& locate,
    scalarField& Vs,
    scalarField& found
) const
{
    for (label i = 0; i < P.n; ++i)
    {
        const scalar R = P.radius(i);
        if (R <= 0) continue;
        const point c = P.position(i);
        if (P.cell[i] < 0 && !locate.mayHold(c, R)) continue;

        // wholly inside its cell's lattice box (the usual case where cells are
        // a few diameters): all 29 parts land there, no look-ups
        if (P.cell[i] >= 0 && locate.insideOneBox(c, reach_*R))
        {
            Vs[P.cell[i]] += P.volume(i);
            found[i] = 1;
            continue;
        }

        const scalar dV = weight_*P.volume(i);
        scalar placed = 0;
        auto place = [&](label celli)
        {
            if (celli < 0) return;                  // not on this processor
            Vs[celli] += dV;
            placed += weight_;
        };
        if (locate.structured())
        {
            // each distinct coordinate's lattice interval once (-1: outside)
            label interval[3][maxAxisValues];
            for (direction d = 0; d < 3; ++d)
            {
                forAll(axisValues_[d], u)
                {
                    interval[d][u] = locate.latticeInterval(d, c[d] + R*axisValues_[d][u]);
                }
            }
            for (const FixedList<label, 3>& a : axisIndex_)
            {
                const label ix = interval[0][a[0]], iy = interval[1][a[1]], iz = interval[2][a[2]];
                place((ix < 0 || iy < 0 || iz < 0) ? -1 : locate.latticeCell(ix, iy, iz));
            }
        }
        else
        {
            for (const vector& o : offsets_) place(locate.find(c + R*o, P.cell[i]));
        }
        found[i] = placed;
    }
}
