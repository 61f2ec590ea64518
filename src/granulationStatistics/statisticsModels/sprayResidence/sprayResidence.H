/*---------------------------------------------------------------------------*\
Class
    Foam::statisticsModels::sprayResidence

Description
    Time each particle has spent in the spray zone (eq 6.20): the sum of the
    DEM steps at whose end its centre lies in any of the zones (exact to one
    DEM step per pass). The time is kept with the particle (a LIGGGHTS
    property/atom, so it follows the particle across ranks and restarts).

        sprayResidence
        {
            zones                       // particleRegions, usually cones
            {
                nozzle { type cone; apex (0 0 0.4); axis (0 0 -1);
                         halfAngle 20; length 0.25; }
            }
            bins        50;             // histogram bins [-], default 50
            maxTime     2;              // upper edge of the last bin [s]
        }

    At every write, for all particles and per compartment (a particle's
    current one): the mean accumulated time tau_spray [s] (the integral of
    t E(t), exact, not from the histogram), the fraction that never entered,
    the median t50 [s] (linear within a bin), and the distribution E(t)
    [1/s] and cumulative F(t) [-] (sprayResidenceDistribution.dat: one row
    per write and compartment; F at the left edge of bin 0 is the fraction
    never sprayed; times beyond maxTime fall in the last bin).

    Summary: sprayTimeFraction, the share of process time a particle spends
    in the zone over the averaging window [-] (intensive), and meanSprayTime
    and fractionNeverSprayed at its end.

SourceFiles
    sprayResidence.C

\*---------------------------------------------------------------------------*/

#ifndef sprayResidence_H
#define sprayResidence_H

#include "statisticsModel.H"
#include "intervalAndWindowSums.H"
#include "particleRegion.H"
#include "PtrList.H"

namespace Foam
{
namespace statisticsModels
{

class sprayResidence
:
    public statisticsModel
{
    PtrList<particleRegion> zones_;

    const label nBins_;

    const scalar maxTime_;

    const label nCompartments_;

    //- Particle-time in the zone, and particle-time, per compartment
    intervalAndWindowSums sprayed_;
    intervalAndWindowSums present_;

    bool inZone(const point& p) const;

    //- The accumulated times of this rank's particles
    double* sprayTimes() const;

    //- Reduced distribution of the current particles' times, per
    //  compartment then overall: histogram counts (nBins per row),
    //  particles, sum of times, particles never sprayed
    struct distribution
    {
        scalarList histogram, particles, sumTime, never;
    };
    distribution current() const;

public:

    TypeName("sprayResidence");

    sprayResidence(const dictionary& dict, const granulationStatistics& owner);

    void step(const demStep& s);

    void write(const scalar time);

    void summarise(dictionary& summary) const;
};

} // End namespace statisticsModels
} // End namespace Foam

#endif
