/*---------------------------------------------------------------------------*\
Class
    Foam::demHeatExchange

Description
    The thermal half of the interface to the DEM engine: particle
    temperatures and heat capacities to the fluid solver, heat flows back.
    There is one implementation per demExchange implementation, selected
    by the demExchange's type name, because it shares that engine.

    The DEM integrates m_i Cp_i dT_i/dt = Q_i (+ conduction between
    particles when the script has it) with Q_i held constant over the
    coupling interval.

\*---------------------------------------------------------------------------*/

#ifndef demHeatExchange_H
#define demHeatExchange_H

#include "demExchange.H"
#include "demParticles.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{

class demHeatExchange
{
public:

    TypeName("demHeatExchange");

    declareRunTimeSelectionTable
    (
        autoPtr,
        demHeatExchange,
        engine,
        (const demExchange& dem, const dictionary& dict),
        (dem, dict)
    );

    demHeatExchange() = default;

    demHeatExchange(const demHeatExchange&) = delete;
    void operator=(const demHeatExchange&) = delete;

    //- The heat exchange for this DEM exchange; dict: the coupling
    //  settings (constant/couplingProperties, for demScript and messages)
    static autoPtr<demHeatExchange> New
    (
        const demExchange& dem,
        const dictionary& dict
    );

    virtual ~demHeatExchange() = default;

    //- Temperature [K] and heat capacity m Cp [J/K] of every particle,
    //  aligned with particles (all entries, whichever rank owns them)
    virtual void receive
    (
        const demParticles& particles,
        scalarField& temperature,
        scalarField& heatCapacity
    ) = 0;

    //- Heat flow into each particle [W] for the next DEM interval; an
    //  entry belongs to the rank whose cell holds the particle
    virtual void send
    (
        const demParticles& particles,
        const scalarField& heatFlow
    ) = 0;
};

} // End namespace Foam

#endif
