// Air energy (spec eq 6.15, divided by rho_f Cp_f), the particles' heat
// implicit in T; then each particle's heat for the next DEM interval.
if (heatTransfer)
{
    volScalarField& T = TPtr();
    particleFluidHeatExchange& heatExchange = heatExchangePtr();

    heatExchange.update(nu, voidFractionPhi);

    fvScalarMatrix TEqn
    (
        fvm::ddt(voidFraction, T) + fvm::div(voidFractionPhi, T)
      - fvm::laplacian(voidFraction*heatExchange.thermalDiffusivity(), T)
     ==
        heatExchange.fluidSource(T)
    );
    TEqn.solve();

    heatExchange.sendHeatFlows(T);
    heatBalancePtr->update(TEqn, T, voidFraction, voidFractionPhi);
}
