/*---------------------------------------------------------------------------*\
    Model A (Zhou et al. 2010, set I): the pressure-gradient force on a particle,
    -V_p grad(P), with the gradient the gas's face balance implies.

    The solver's model-A face balance puts the drag of the two half cells of a
    face in series (openfoam-solver/UEqn.H: (Ksl/(rho eps^2))_f eps_f U_f =
    -snGrad p, linear interpolation of the cell resistances).  The pressure at
    the face between them is then not the mean of the two cell pressures but
    the one between two resistances in series:

        p_f = (p_o/R_o + p_n/R_n)_f / (1/R_o + 1/R_n)_f ,  R = Ksl/eps^2

    (linear interpolation of p/R and 1/R; equals delta_n R_n p_o + delta_o R_o
    p_n over delta_o R_o + delta_n R_n).  The Gauss gradient with these face
    pressures splits each face's pressure drop over its two half cells as the
    gas's balance does, so the mixture's pressure force sum_c V_c grad p_c is the
    inlet-outlet drop and a particle in cell c carries the share (1 - eps_c):
    dP A = sum of drag and pressure force on the particles, as in model B.
    With the mean of the cell pressures (fvc::grad) a cell at the bed surface
    saw half its bed's gradient: dP came out 1.5-2.3 % above the fluid force
    on the particles (cases/fluidization-curve).  Without particles (R = 0
    everywhere) this is fvc::grad(p).  The gas column's own weight (p holds
    g.x) is taken out before the weighting and put back on the faces.
\*---------------------------------------------------------------------------*/
#ifndef cfdDem_particlePressureGradient_H
#define cfdDem_particlePressureGradient_H

#include "volFields.H"

namespace Foam
{
namespace cfdDem
{

// grad p [p's units / m] in each cell; Ksl and voidfraction as the solver used
// them for p; g the gravitational acceleration (zero: none)
tmp<volVectorField> particlePressureGradient
(
    const volScalarField& p,
    const volScalarField& Ksl,
    const volScalarField& voidfraction,
    const vector& g
);

} // End namespace cfdDem
} // End namespace Foam

#endif
