#include "liggghtsGlobalArraysHeat.H"
#include "liggghtsGlobalArrays.H"
#include "addToRunTimeSelectionTable.H"

// LIGGGHTS
#include "lammps.h"
#include "atom.h"
#include "modify.h"
#include "fix_property_global.h"
#include "memory.h"
#include "library_cfd_coupling.h"

namespace Foam
{
namespace demHeatExchanges
{
    defineTypeNameAndDebug(liggghtsGlobalArrays, 0);
    addToRunTimeSelectionTable(demHeatExchange, liggghtsGlobalArrays, engine);
}
}


void Foam::demHeatExchanges::liggghtsGlobalArrays::checkScript() const
{
    if (!lmp_.modify->find_fix_style_strict("couple/cfd/convection", 0))
    {
        FatalErrorInFunction
            << "heatTransfer on (in " << dictFile_ << ") but the DEM script "
            << script_ << " (key demScript) has no 'fix ... "
            << "couple/cfd/convection'. Add, after the couple/cfd fix," << nl
            << "    fix ftca all property/global thermalCapacity "
            << "peratomtype <Cp [J/(kg K)]>" << nl
            << "    fix cfd3 all couple/cfd/convection T0 <T_p0 [K]>" << nl
            << exit(FatalError);
    }
    auto* capacity = dynamic_cast<LAMMPS_NS::FixPropertyGlobal*>
    (
        lmp_.modify->find_fix_property
        (
            "thermalCapacity", "property/global", "peratomtype", 0, 0,
            "granuFoam", false
        )
    );
    if (!capacity)
    {
        FatalErrorInFunction
            << "The DEM script " << script_ << " (key demScript in "
            << dictFile_ << ") defines no particle heat capacity: add"
            << nl << "    fix ftca all property/global thermalCapacity "
            << "peratomtype <Cp [J/(kg K)] per atom type>" << nl
            << exit(FatalError);
    }
    for (int t = 0; t < lmp_.atom->ntypes; ++t)
    {
        if (!(capacity->compute_vector(t) > 0))
        {
            FatalErrorInFunction
                << "thermalCapacity " << capacity->compute_vector(t)
                << " J/(kg K) of atom type " << t + 1 << " in the DEM script "
                << script_ << " (key demScript in " << dictFile_
                << ") must be positive" << exit(FatalError);
        }
    }
}


void Foam::demHeatExchanges::liggghtsGlobalArrays::freeArrays()
{
    double*** arrays[] = {&temperature_, &heatCapacity_, &heatFlow_};
    for (double*** a : arrays)
    {
        if (*a)
        {
            lmp_.memory->destroy(*a);
            *a = nullptr;
        }
    }
    arraySize_ = 0;
}


void Foam::demHeatExchanges::liggghtsGlobalArrays::resizeArrays
(
    const label maxTag
)
{
    if (maxTag <= arraySize_)
    {
        return;
    }
    freeArrays();
    allocate_external_double(temperature_, 1, maxTag, 0.0, &lmp_);
    allocate_external_double(heatCapacity_, 1, maxTag, 0.0, &lmp_);
    allocate_external_double(heatFlow_, 1, maxTag, 0.0, &lmp_);
    arraySize_ = maxTag;
}


Foam::demHeatExchanges::liggghtsGlobalArrays::liggghtsGlobalArrays
(
    const demExchange& dem,
    const dictionary& dict
)
:
    lmp_
    (
        dynamic_cast<const demExchanges::liggghtsGlobalArrays&>(dem).engine()
    ),
    script_(dict.get<fileName>("demScript")),
    dictFile_(dict.name()),
    arraySize_(0),
    temperature_(nullptr),
    heatCapacity_(nullptr),
    heatFlow_(nullptr)
{
    checkScript();
}


Foam::demHeatExchanges::liggghtsGlobalArrays::~liggghtsGlobalArrays()
{
    freeArrays();
}


void Foam::demHeatExchanges::liggghtsGlobalArrays::receive
(
    const demParticles& particles,
    scalarField& temperature,
    scalarField& heatCapacity
)
{
    const label maxTag = liggghts_get_maxtag(&lmp_);
    resizeArrays(max(maxTag, 1));

    void* data = temperature_;
    data_liggghts_to_of("Temp", "scalar-atom", &lmp_, data, "double");

    // m Cp of the atoms this DEM rank holds, summed over the ranks: every
    // rank gets every particle's, as for the coupling's own arrays
    for (label t = 0; t < arraySize_; ++t)
    {
        heatCapacity_[t][0] = 0;
    }
    auto* capacity = dynamic_cast<LAMMPS_NS::FixPropertyGlobal*>
    (
        lmp_.modify->find_fix_property
        (
            "thermalCapacity", "property/global", "peratomtype", 0, 0,
            "granuFoam"
        )
    );
    const LAMMPS_NS::Atom& atom = *lmp_.atom;
    for (int i = 0; i < atom.nlocal; ++i)
    {
        heatCapacity_[atom.tag[i] - 1][0] =
            atom.rmass[i]*capacity->compute_vector(atom.type[i] - 1);
    }
    MPI_Allreduce
    (
        MPI_IN_PLACE, heatCapacity_[0], arraySize_, MPI_DOUBLE, MPI_SUM,
        lmp_.world
    );

    temperature.setSize(particles.size());
    heatCapacity.setSize(particles.size());
    forAll(particles.tag, i)
    {
        const label t = particles.tag[i] - 1;
        temperature[i] = temperature_[t][0];
        heatCapacity[i] = heatCapacity_[t][0];
    }
}


void Foam::demHeatExchanges::liggghtsGlobalArrays::send
(
    const demParticles& particles,
    const scalarField& heatFlow
)
{
    const label maxTag = liggghts_get_maxtag(&lmp_);
    resizeArrays(max(maxTag, 1));

    for (label t = 0; t < arraySize_; ++t)
    {
        heatFlow_[t][0] = 0;
    }
    forAll(particles.tag, i)
    {
        if (particles.cell[i] >= 0)
        {
            heatFlow_[particles.tag[i] - 1][0] = heatFlow[i];
        }
    }

    // Set on the owning fluid rank only: LIGGGHTS sums over the ranks
    data_of_to_liggghts
    (
        "convectiveHeatFlux", "scalar-atom", &lmp_, heatFlow_, "double"
    );
}
