/*---------------------------------------------------------------------------*\
Struct
    Foam::demStep

Description
    What the statistics models see of one DEM step: the rank-local particles
    (LIGGGHTS arrays, valid until the step ends), their compartment now and
    at the previous step, and their size class.

    Seen from LIGGGHTS' post_force stage of velocity Verlet: x is the
    position at the end of the step and v the half-step velocity that moved
    it there, so x - dt v is exactly the position at the previous step. The
    models use that to find contacts and crossings that begin in this step
    without keeping per-pair state.

\*---------------------------------------------------------------------------*/

#ifndef demStep_H
#define demStep_H

#include "labelList.H"
#include "scalar.H"

namespace LAMMPS_NS
{
    class LAMMPS;
}

namespace Foam
{

struct demStep
{
    //- The DEM engine, for neighbour lists and per-atom properties
    LAMMPS_NS::LAMMPS& dem;

    //- Time at the end of the step [s] and the DEM step [s]
    scalar time;
    scalar deltaT;

    //- Particles owned by this rank: indices 0 .. nLocal-1
    label nLocal;
    const int* tag;
    double** x;
    double** v;
    const double* radius;
    const double* mass;

    //- Compartment index now and at the previous step (-1: not yet
    //  assigned, e.g. just inserted); the value nCompartments is "outside
    //  every compartment"
    const labelList& compartment;
    const labelList& previousCompartment;

    //- Size class of each local particle
    const labelList& sizeClass;
};

} // End namespace Foam

#endif
