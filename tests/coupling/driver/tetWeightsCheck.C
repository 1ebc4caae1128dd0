/*---------------------------------------------------------------------------*\
    tetWeightsCheck: cfdDem's tetWeights against OpenFOAM's cellPointWeight (tests only)

    tetWeights (coupling/interpolation) caches each cell's tetrahedra and promises
    the weights and the interpolated values of OpenFOAM's cellPointWeight and
    interpolationCellPoint to the bit. For every cell of the case's mesh it takes
    positions inside (the centre, points between the centre and each vertex and
    each face centre), on the faces (face centres and vertices: the tolerance of
    the search) and outside (vertices pushed outwards: the nearest-tetrahedron
    fallback), and compares
        the tetrahedron's face points and the four weights   (exactly)
        the interpolated vector field U and scalar field p   (exactly)
    U and p are non-uniform functions of the cell centres. Prints one summary
    line and exits 1 on any difference.
\*---------------------------------------------------------------------------*/
#include "fvCFD.H"
#include "cellPointWeight.H"
#include "interpolationCellPoint.H"
#include "volPointInterpolation.H"
#include "tetWeights.H"

int main(int argc, char *argv[])
{
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    // non-uniform fields of the cell centres (any smooth function will do)
    const volVectorField& C = mesh.C();
    volVectorField U
    (
        IOobject("U", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
        mesh, dimensionedVector("zero", dimVelocity, Zero), "zeroGradient"
    );
    volScalarField p
    (
        IOobject("p", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
        mesh, dimensionedScalar("zero", dimPressure, 0), "zeroGradient"
    );
    forAll(C, c)
    {
        const vector& x = C[c];
        U[c] = vector(Foam::sin(70*x.y()) + 0.3, -Foam::cos(40*x.z()), 1 + 0.5*Foam::sin(90*x.x()));
        p[c] = 1e5 + 37*Foam::sin(50*x.x() + 20*x.y()) - 11*x.z();
    }
    U.correctBoundaryConditions();
    p.correctBoundaryConditions();

    const cfdDem::tetWeights tets(mesh);
    interpolationCellPoint<vector> Ui(U);
    interpolationCellPoint<scalar> pi(p);
    // the point values the coupling passes to tetWeights (interpolationCellPoint's own)
    const pointVectorField Up(volPointInterpolation::New(mesh).interpolate(U));
    const pointScalarField pp(volPointInterpolation::New(mesh).interpolate(p));
    const pointField& pts = mesh.points();
    const vectorField& Cf = mesh.faceCentres();

    label nChecked = 0, nOutside = 0, nWeightDiff = 0, nValueDiff = 0;
    auto check = [&](const point& x, label celli, bool outside)
    {
        const cellPointWeight cpw(mesh, x, celli);
        const cfdDem::tetWeights::weights tw = tets.find(x, celli);
        bool same = tw.cell == cpw.cell();
        for (int k = 0; k < 3; ++k) same = same && tw.face[k] == cpw.faceVertices()[k];
        for (int k = 0; k < 4; ++k) same = same && tw.w[k] == cpw.weights()[k];
        if (!same)
        {
            if (nWeightDiff < 5)
            {
                Info<< "tetWeightsCheck: cell " << celli << " position " << x
                    << ": tetWeights " << tw.face << ' ' << tw.w << ", cellPointWeight "
                    << cpw.faceVertices() << ' ' << cpw.weights() << endl;
            }
            ++nWeightDiff;
        }
        const vector Ut = cfdDem::tetWeights::interpolate(U.primitiveField(), Up.primitiveField(), tw);
        const scalar pt = cfdDem::tetWeights::interpolate(p.primitiveField(), pp.primitiveField(), tw);
        const vector Uo = Ui.interpolate(cpw);
        const scalar po = pi.interpolate(cpw);
        if (Ut.x() != Uo.x() || Ut.y() != Uo.y() || Ut.z() != Uo.z() || pt != po) ++nValueDiff;
        ++nChecked;
        if (outside) ++nOutside;
    };

    forAll(mesh.cells(), celli)
    {
        const point& cc = C[celli];
        check(cc, celli, false);
        for (const label pointi : mesh.cellPoints()[celli])
        {
            const point& v = pts[pointi];
            for (const scalar s : {0.25, 0.5, 0.9, 0.999999})
            {
                check(cc + s*(v - cc), celli, false);
            }
            check(v, celli, false);                         // on the cell's corner
            check(cc + 1.02*(v - cc), celli, true);         // just outside: the fallback
        }
        for (const label facei : mesh.cells()[celli])
        {
            check(cc + 0.7*(Cf[facei] - cc), celli, false);
            check(Cf[facei], celli, false);                 // on the face
            check(cc + 1.3*(Cf[facei] - cc), celli, true);
        }
    }

    Info<< "tetWeightsCheck: " << nChecked << " positions in " << mesh.nCells() << " cells ("
        << nOutside << " outside their cell): " << nWeightDiff << " with different weights, "
        << nValueDiff << " with different interpolated U or p" << endl;
    return (nWeightDiff || nValueDiff || nChecked == 0) ? 1 : 0;
}
