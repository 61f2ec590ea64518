{
    volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));

    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        fvc::flux(HbyA) + voidFractionf*rAUf*fvc::ddtCorr(U, phi)
    );

    if (p.needReference())
    {
        adjustPhi(phiHbyA, U, p);
    }

    phiHbyA += phiForces;

    const surfaceScalarField rAUfWeighted("rAUfWeighted", rAUf*pressureGradientWeight);
    constrainPressure(p, U, phiHbyA, rAUfWeighted);

    // Volume-averaged continuity: ddt(eps) + div(eps_f phi) = 0
    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn
        (
            fvm::laplacian(voidFractionf*pressureGradientWeight*rAUf, p)
         ==
            fvc::ddt(voidFraction) + fvc::div(voidFractionf*phiHbyA)
        );

        pEqn.setReference(pRefCell, pRefValue);

        pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            phi = phiHbyA - pEqn.flux()/voidFractionf;

            p.relax();

            U = HbyA
              + rAU*reconstructFaceFlux((phiForces - pEqn.flux()/voidFractionf)/rAUf);
            U.correctBoundaryConditions();
        }
    }

    voidFractionPhi = voidFractionf*phi;
}

#include "voidFractionContinuityErrs.H"
