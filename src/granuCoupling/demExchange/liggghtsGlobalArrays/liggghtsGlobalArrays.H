/*---------------------------------------------------------------------------*\
Class
    Foam::demExchanges::liggghtsGlobalArrays

Description
    LIGGGHTS running in this process (library interface), exchanging dense
    per-tag arrays that every rank holds in full: LIGGGHTS' couple/cfd "mpi"
    data coupling fills them by an allreduce, so each rank sees all
    particles. Simple and exact; its cost grows with the total particle
    count on every rank, which is what a rank-local exchange would remove.

    The case's own LIGGGHTS script (key demScript) must contain

        atom_modify map array
        fix cfd  all couple/cfd couple_every 1 mpi
        fix cfd2 all couple/cfd/force/implicit

    and must not itself run the coupled phase: granuFoam issues the "run"
    commands, one per coupling interval.

    Keys (constant/couplingProperties):
        demScript     DEM/in.liggghts;   // LIGGGHTS input, relative to case
        demLogFile    log.liggghts;      // LIGGGHTS log file
        demVariables  { name value; }    // "variable name index value"
                                         // set before the script is read
        demOutputDir  DEM/post;          // restart and dump files

\*---------------------------------------------------------------------------*/

#ifndef liggghtsGlobalArrays_H
#define liggghtsGlobalArrays_H

#include "demExchange.H"
#include <mpi.h>

namespace LAMMPS_NS
{
    class LAMMPS;
}

namespace Foam
{
namespace demExchanges
{

class liggghtsGlobalArrays
:
    public demExchange
{
    //- Duplicate of the solver's communicator, owned by the DEM
    MPI_Comm demComm_;

    //- True if this class had to start MPI (serial run)
    bool startedMpi_;

    LAMMPS_NS::LAMMPS* lmp_;

    //- Where restart and dump files go
    fileName outputDir_;

    //- Script name, for messages
    fileName script_;

    //- Next "run" must set up the DEM again (first run, after deletion)
    bool needsSetup_;

    //- Dense [maxTag][width] arrays allocated by LIGGGHTS
    label arraySize_;
    double** position_;
    double** velocity_;
    double** radius_;
    double** implicitCoefficient_;
    double** fluidVelocity_;
    double** explicitForce_;

    //- (Re)allocate the arrays when the largest tag grew
    void resizeArrays(const label maxTag);

    void freeArrays();

    //- Execute one LIGGGHTS command
    void command(const std::string& line);

    //- Refuse scripts without the coupling fixes or the array map
    void checkScript() const;

public:

    TypeName("liggghtsGlobalArrays");

    liggghtsGlobalArrays(const dictionary& dict, const fileName& dictFile);

    ~liggghtsGlobalArrays();

    scalar demTimeStep() const;
    scalar smallestRayleighTime() const;
    void run(const label nSteps);
    void receive(demParticles& particles);
    void send(const demParticles& particles, const particleForces& forces);
    void remove(const labelUList& tags);
    void write(const word& timeName);

    //- The LIGGGHTS instance, for exchanges sharing it (src/granuHeat)
    LAMMPS_NS::LAMMPS& engine() const
    {
        return *lmp_;
    }
};

} // End namespace demExchanges
} // End namespace Foam

#endif
