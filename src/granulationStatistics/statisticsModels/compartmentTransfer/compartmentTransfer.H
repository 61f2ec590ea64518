/*---------------------------------------------------------------------------*\
Class
    Foam::statisticsModels::compartmentTransfer

Description
    Exact transfer between compartments (eqs 6.22-6.23). A crossing is
    counted in the DEM step in which a particle's compartment changes, so a
    particle that crosses and comes back between two coupling steps counts
    twice, once each way. The transfer rate from compartment a to b for size
    class k is

        psi_ab,k = crossings_ab,k / (duration * mean N_a,k)     [1/s]

    (particles per particle in a, per second). No settings.

    Output transfer.dat, per interval: time, then for every ordered pair of
    compartments (outside included) and class the crossings, then the
    transfer rates. Summary: in each compartment's dictionary,
    transferRate { <to> (psi per class); } and crossings { <to> (...); }.

SourceFiles
    compartmentTransfer.C

\*---------------------------------------------------------------------------*/

#ifndef compartmentTransfer_H
#define compartmentTransfer_H

#include "statisticsModel.H"
#include "intervalAndWindowSums.H"

namespace Foam
{
namespace statisticsModels
{

class compartmentTransfer
:
    public statisticsModel
{
    //- Number of compartments including outside
    const label nCompartments_;

    //- Crossings per (from, to, class)
    intervalAndWindowSums crossings_;

    //- The entries with from != to, and their column names
    labelList moves_;
    wordList moveNames_;

    label index(const label from, const label to, const label k) const;

    //- Transfer rates from crossings over a duration and mean numbers
    scalarList rates
    (
        const scalarList& crossings,
        const scalar duration,
        const scalarList& meanNumber
    ) const;

public:

    TypeName("compartmentTransfer");

    compartmentTransfer(const dictionary& dict, const granulationStatistics& owner);

    void step(const demStep& s);

    void write(const scalar time);

    void summarise(dictionary& summary) const;
};

} // End namespace statisticsModels
} // End namespace Foam

#endif
