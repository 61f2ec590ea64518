#include "heatBalance.H"
#include "fvMatrices.H"
#include "surfaceFields.H"
#include "OSspecific.H"

Foam::heatBalance::heatBalance
(
    const fvMesh& mesh,
    const particleFluidHeatExchange& heat
)
:
    mesh_(mesh),
    heat_(heat),
    started_(false),
    initialStored_(0),
    enthalpyIn_(0),
    enthalpyOut_(0),
    previousMeanParticleT_(0)
{
    DynamicList<label> patches;
    forAll(mesh.boundary(), patchi)
    {
        const fvPatch& pp = mesh.boundary()[patchi];
        if (!pp.coupled() && pp.type() != "empty")
        {
            patches.append(patchi);
        }
    }
    patches_.transfer(patches);
}


void Foam::heatBalance::openLog()
{
    const fileName dir
    (
        mesh_.time().globalPath()/"postProcessing"/"granuHeat"
       /Time::timeName(mesh_.time().startTime().value())
    );
    mkDir(dir);
    log_.reset(new OFstream(dir/"heatBalance.dat"));
    OFstream& os = log_();
    os.precision(10);
    os  << "# time[s] particles meanParticleT[K] meanParticleTRate[K/s]"
        << " meanAirT[K] particleHeatRate[W]";
    for (const label patchi : patches_)
    {
        os  << " T_" << mesh_.boundary()[patchi].name() << "[K]";
    }
    for (const label patchi : patches_)
    {
        os  << " H_" << mesh_.boundary()[patchi].name() << "[W]";
    }
    os  << " storedAir[J] storedParticles[J] inTransit[J]"
        << " enthalpyIn[J] enthalpyOut[J] balanceError[J] relativeError[-]"
        << nl;
}


void Foam::heatBalance::update
(
    const fvScalarMatrix& TEqn,
    const volScalarField& T,
    const volScalarField& voidFraction,
    const surfaceScalarField& voidFractionPhi
)
{
    const scalar rhoCp = heat_.volumetricHeatCapacity();
    const scalar Tref = heat_.referenceTemperature();
    const scalar dt = mesh_.time().deltaTValue();

    // Particles: each counted on the rank whose cell holds it
    const demParticles& particles = heat_.particles();
    const scalarField& Tp = heat_.particleTemperature();
    const scalarField& mCp = heat_.particleHeatCapacity();
    const scalarField& Q = heat_.heatFlow();
    label nParticles = 0;
    scalar sumTp = 0, storedParticles = 0, heatRate = 0;
    forAll(particles.tag, i)
    {
        if (particles.cell[i] < 0) continue;
        ++nParticles;
        sumTp += Tp[i];
        storedParticles += mCp[i]*(Tp[i] - Tref);
        heatRate += Q[i];
    }
    reduce(nParticles, sumOp<label>());
    reduce(sumTp, sumOp<scalar>());
    reduce(storedParticles, sumOp<scalar>());
    reduce(heatRate, sumOp<scalar>());
    const scalar inTransit = heatRate*dt;
    const scalar meanTp = nParticles ? sumTp/nParticles : 0;

    const scalarField airVolume(voidFraction.primitiveField()*mesh_.V());
    const scalar totalAirVolume = gSum(airVolume);
    const scalar meanAirT = gSum(airVolume*T.primitiveField())/totalAirVolume;
    const scalar storedAir =
        rhoCp*gSum(airVolume*(T.primitiveField() - Tref));

    if (!started_)
    {
        // The state before this step: the air of the old time level (as
        // the ddt term has it), the particles as received (nothing was in
        // transit during the first interval)
        const scalarField oldAirVolume
        (
            voidFraction.oldTime().primitiveField()*mesh_.V()
        );
        initialStored_ =
            rhoCp*gSum(oldAirVolume*(T.oldTime().primitiveField() - Tref))
          + storedParticles;
        previousMeanParticleT_ = meanTp;
        started_ = true;
    }

    // Face fluxes of the convection-diffusion operator: outward [K m3/s]
    const tmp<surfaceScalarField> tflux(TEqn.flux());
    const surfaceScalarField& flux = tflux();

    scalarField patchT(patches_.size(), Zero);
    scalarField patchH(patches_.size(), Zero);
    forAll(patches_, k)
    {
        const label patchi = patches_[k];
        const scalarField& phib = voidFractionPhi.boundaryField()[patchi];
        const scalarField& Tb = T.boundaryField()[patchi];
        const scalarField& magSf = mesh_.magSf().boundaryField()[patchi];

        // Relative to T_ref: the air carries rho Cp (T - T_ref)
        patchH[k] = -rhoCp*gSum
        (
            flux.boundaryField()[patchi] - Tref*phib
        );

        const scalar massFlow = gSum(phib);
        const scalar enthalpyFlow = gSum(phib*Tb);
        const scalar absFlow = gSum(mag(phib));
        patchT[k] =
            absFlow > VSMALL && mag(massFlow) > 1e-9*absFlow
          ? enthalpyFlow/massFlow
          : gSum(magSf*Tb)/gSum(magSf);

        if (patchH[k] > 0)
        {
            enthalpyIn_ += patchH[k]*dt;
        }
        else
        {
            enthalpyOut_ -= patchH[k]*dt;
        }
    }

    const scalar stored = storedAir + storedParticles + inTransit;
    const scalar error = stored - initialStored_ - (enthalpyIn_ - enthalpyOut_);
    const scalar relativeError =
        enthalpyIn_ > VSMALL ? error/enthalpyIn_ : 0;
    const scalar rate = (meanTp - previousMeanParticleT_)/dt;
    previousMeanParticleT_ = meanTp;

    if (!Pstream::master())
    {
        return;
    }
    if (!log_.valid())
    {
        openLog();
    }
    OFstream& os = log_();
    os  << mesh_.time().timeName() << ' ' << nParticles << ' ' << meanTp
        << ' ' << rate << ' ' << meanAirT << ' ' << heatRate;
    for (const scalar t : patchT)
    {
        os  << ' ' << t;
    }
    for (const scalar h : patchH)
    {
        os  << ' ' << h;
    }
    os  << ' ' << storedAir << ' ' << storedParticles << ' ' << inTransit
        << ' ' << enthalpyIn_ << ' ' << enthalpyOut_ << ' ' << error << ' '
        << relativeError << endl;
}
