// Fluid momentum, divided by rho_f; the particle drag is implicit in U
fvVectorMatrix UEqn
(
    fvm::ddt(voidFraction, U) + fvm::div(voidFractionPhi, U)
  - fvm::Sp(fvc::ddt(voidFraction) + fvc::div(voidFractionPhi), U)
  - fvm::laplacian(voidFraction*nu, U)
  - fvc::div(voidFraction*nu*dev2(T(fvc::grad(U))))
 ==
    coupling.momentumSource(U)
);

UEqn.relax();

volScalarField rAU(1.0/UEqn.A());
surfaceScalarField rAUf("rAUf", fvc::interpolate(rAU));

// Gravity and explicit particle forces as face fluxes (balanced against
// the pressure gradient on the faces, no checkerboarding)
surfaceScalarField phiForces
(
    fvc::flux(rAU*coupling.forceDensity())
  + rAUf*voidFractionf*(g & mesh.Sf())
);

// Weight of grad p on the faces: eps_f (model A) or 1 (model B)
surfaceScalarField pressureGradientWeight("pressureGradientWeight", voidFractionf);
if (!pressureGradientTimesVoidFraction)
{
    pressureGradientWeight = dimensionedScalar("one", dimless, 1.0);
}

if (pimple.momentumPredictor())
{
    solve
    (
        UEqn
     ==
        reconstructFaceFlux
        (
            phiForces/rAUf
          - pressureGradientWeight*fvc::snGrad(p)*mesh.magSf()
        )
    );
}
