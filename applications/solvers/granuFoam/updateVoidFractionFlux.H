// Face void fraction and fluid-phase volume flux follow the particles
voidFractionf = fvc::interpolate(voidFraction);
voidFractionPhi = voidFractionf*phi;
