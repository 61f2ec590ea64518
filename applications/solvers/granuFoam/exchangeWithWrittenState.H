// Void fraction, particle forces and heat flows from the state that a
// restart point holds (particles, U, p, phi, T) and nothing else: done at
// start-up and after every write, so that a resumed run goes on exactly as
// the run that wrote the restart point.
coupling.exchange(U, p, nu, voidFractionPhi);
#include "updateVoidFractionFlux.H"
if (heatTransfer)
{
    heatExchangePtr->update(nu, voidFractionPhi);
    heatExchangePtr->sendHeatFlows(TPtr());
}
