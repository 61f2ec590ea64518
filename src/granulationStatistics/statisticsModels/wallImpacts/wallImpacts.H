/*---------------------------------------------------------------------------*\
Class
    Foam::statisticsModels::wallImpacts

Description
    Particle-wall impacts per compartment and size class, counted apart from
    particle-particle collisions. An impact is a wall contact that begins:
    the wall's force on the particle is non-zero at the end of a DEM step
    and was zero at the step before (a flag per particle and wall, kept in
    a LIGGGHTS property/atom so it follows the particle across ranks). The
    impact speed is the particle velocity along the wall force at that
    step (the half-step velocity, before the wall pushed back) and the
    impact energy 0.5 m v_n^2.

        wallImpacts
        {
            walls   (walls distributor);    // ids of LIGGGHTS wall/gran fixes
        }

    Each wall fix must say "store_force yes" (LIGGGHTS then keeps the wall
    force of every particle in the property force_<id>).

    Output wallImpacts.dat, per interval: time [s]; per compartment and
    class: impacts [-], impacts per particle per second [1/s], mean impact
    energy [J]. Summary: wallImpactRatePerParticle and wallImpactEnergy per
    class in each compartment's dictionary.

SourceFiles
    wallImpacts.C

\*---------------------------------------------------------------------------*/

#ifndef wallImpacts_H
#define wallImpacts_H

#include "statisticsModel.H"
#include "intervalAndWindowSums.H"
#include "wordList.H"

namespace Foam
{
namespace statisticsModels
{

class wallImpacts
:
    public statisticsModel
{
    //- LIGGGHTS ids of the wall fixes
    const wordList walls_;

    //- Per (compartment, class): impacts and summed impact energy
    intervalAndWindowSums count_;
    intervalAndWindowSums energy_;

    //- The wall force of each local particle, for wall w
    double** wallForce(const label w) const;

    //- The "in contact at the last step" flag of each particle, wall w
    double* contactFlag(const label w) const;

    struct rates
    {
        scalarList count, perParticle, energy;
    };
    rates evaluate
    (
        scalarList count,
        scalarList energy,
        const scalar duration,
        const scalarList& meanNumber
    ) const;

public:

    TypeName("wallImpacts");

    wallImpacts(const dictionary& dict, const granulationStatistics& owner);

    void step(const demStep& s);

    void write(const scalar time);

    void summarise(dictionary& summary) const;
};

} // End namespace statisticsModels
} // End namespace Foam

#endif
