/*---------------------------------------------------------------------------*\
    A conservative diffusion filter for the particle fields on the mesh: the
    solid volume fraction and the momentum exchange, spread over a physical
    length instead of the cell holding each particle's centre.

        d f / d tau = laplacian(f),   tau from 0 to smoothingLength^2 / 2,

    with no flux through any boundary (walls, inlet, outlet): a point source
    becomes a Gaussian of standard deviation `smoothingLength` in each direction
    (clipped by the walls), whatever the cell size - the field at a face no
    longer jumps when a particle crosses it.  The steps are explicit, each face
    flux added to one cell and taken from the other (processor faces alike), so
    sum_c f_c V_c is kept to round-off: the solid volume on the mesh and the gas
    source sum_c Ksl (U - Us) V = sum_i f_i (Newton's third law).  Each step
    keeps a cell's own share >= 1/2 (no new extrema: a fraction stays in [0, 1]).
    The number of steps follows from the smallest cell: (l / dx)^2 x 6 for
    cubes of dx, e.g. 4 steps for l = 3 mm on 4 mm cells, 14 on 2 mm cells.
\*---------------------------------------------------------------------------*/
#ifndef cfdDem_diffusionSmoothing_H
#define cfdDem_diffusionSmoothing_H

#include "fvMesh.H"
#include "scalarField.H"
#include "vectorField.H"

namespace Foam
{
namespace cfdDem
{

class diffusionSmoothing
{
    const fvMesh& mesh_;
    const scalar length_;       // [m]: the filter's standard deviation; 0 = off
    label steps_;               // explicit steps of dtau_ (the same on every rank)
    scalar dtau_;               // [m2]

    template<class Type>
    void smoothField(Field<Type>& f) const;

public:

    diffusionSmoothing(const fvMesh& mesh, scalar length);

    bool active() const { return length_ > 0; }
    scalar length() const { return length_; }
    label steps() const { return steps_; }

    //- Smooth a per-volume cell field (fraction, force density) in place
    void smooth(scalarField& f) const;
    void smooth(vectorField& f) const;
};

} // namespace cfdDem
} // namespace Foam

#endif
