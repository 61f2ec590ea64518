// Continuity errors of the volume-averaged fluid, ddt(eps) + div(eps phi)
// (OpenFOAM's continuityErrs.H measures div(phi), which is not zero here);
// the time-step error is what the watchdog checks.
{
    const volScalarField contErr
    (
        fvc::ddt(voidFraction) + fvc::div(voidFractionPhi)
    );

    continuityError = runTime.deltaTValue()
       *mag(contErr)().weightedAverage(mesh.V()).value();

    const scalar globalContErr = runTime.deltaTValue()
       *contErr.weightedAverage(mesh.V()).value();
    cumulativeContErr += globalContErr;

    Info<< "time step continuity errors : sum local = " << continuityError
        << ", global = " << globalContErr
        << ", cumulative = " << cumulativeContErr
        << endl;
}
