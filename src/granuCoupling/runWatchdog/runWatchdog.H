/*---------------------------------------------------------------------------*\
Class
    Foam::runWatchdog

Description
    Checks a coupled run once per coupling step and names the first thing
    that makes it untrustworthy, so the solver can stop cleanly (write the
    state for inspection, exit non-zero) instead of running on or crashing
    later. Settings, all optional (constant/couplingProperties; units in
    brackets):

        watchdog
        {
            maxParticleSpeed    50;     // [m/s] any particle faster
            maxContinuityError  1e-3;   // [-] time-step continuity error
                                        //   of the volume-averaged fluid,
                                        //   dt*mean|ddt(eps) + div(eps phi)|
            maxLostFraction     0.05;   // [-] particles removed from the
                                        //   DEM after leaving the mesh,
                                        //   over the particles at start
            checkFields         true;   // NaN or Inf in any volume field
        }

SourceFiles
    runWatchdog.C

\*---------------------------------------------------------------------------*/

#ifndef runWatchdog_H
#define runWatchdog_H

#include "fvMesh.H"
#include "demParticles.H"

namespace Foam
{

class runWatchdog
{
    const fileName dictFile_;
    //- The 'watchdog' sub-dictionary (empty: all defaults)
    const dictionary settings_;
    const scalar maxParticleSpeed_;
    const scalar maxContinuityError_;
    const scalar maxLostFraction_;
    const bool checkFields_;

    //- The first non-finite volume field, empty if none (collective)
    word nonFiniteField(const fvMesh& mesh) const;

public:

    //- From the optional sub-dictionary 'watchdog' of dict (file: dictFile)
    runWatchdog(const dictionary& dict, const fileName& dictFile);

    //- Empty if the run may go on, else what stops it, naming the
    //  setting (collective)
    string check
    (
        const fvMesh& mesh,
        const demParticles& particles,
        const scalar continuityError,
        const label particlesLost,
        const label particlesAtStart
    ) const;
};

} // End namespace Foam

#endif
