/*---------------------------------------------------------------------------*\
Application
    filtrationFoam

Description
    Transient incompressible laminar solver (PIMPLE) for viscous flow through fibre filters:

        ddt(U) + div(U U) = -grad(p) + div(nu grad U) - R U - Ksp U + F + g_p e
        div(U) = 0

    R: Darcy resistance of deposits (darcyResistance: none | depot | kozenyCarman | ...) and of
       fibres immersed in a voxel mesh (immersedSolid: none | penalised, which adds a wall-shear
       sink to the fluid cells next to them);
    Ksp, F: implicit and explicit particle momentum source (filled by the coupling layer);
    g_p e: body force of the flow driver (none | fixedFlowRate | fixedPressureDrop).
    The inlet-outlet pressure drop is written every time step (pressureDrop).

    Configuration: constant/filtrationProperties (darcy, optional immersedSolid, flowDriver, pressureDrop,
    optional steadyTolerance and steadyAcceleration: a steady solve Anderson-accelerated), constant/couplingProperties (coupling;
    optional steadyFlow: each solved interval iterated to its steady flow by the same accelerated steps), constant/transportProperties
    (nu, rho), constant/turbulenceProperties (simulationType laminar).
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "turbulentTransportModel.H"
#include "pimpleControl.H"
#include "fvOptions.H"
#include "darcyResistance.H"
#include "immersedSolid.H"
#include "flowDriver.H"
#include "pressureDrop.H"
#include "couplingHook.H"
#include "seriesPressureGradient.H"
#include "steadyAcceleration.H"

#include <chrono>

int main(int argc, char *argv[])
{
    argList::addNote("Laminar PIMPLE solver for filtration with Darcy deposits and particle coupling.");

    #include "postProcess.H"
    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createControl.H"
    #include "createFields.H"
    #include "initContinuityErrs.H"

    turbulence->validate();

    // Optional: end the run when the pressure drop changes by less than this per step (relative)
    const scalar steadyTolerance = filtrationProperties.getOrDefault<scalar>("steadyTolerance", 0);
    // Anderson acceleration of a steady solve, and of each solved interval of a coupled run with
    // steadyFlow (restarted there: the sources changed); a coupled run without it takes one step
    steadyAcceleration acceleration(mesh, filtrationProperties.subOrEmptyDict("steadyAcceleration"), nu.value());
    // a coupled run with steadyFlow iterates each solved interval to its steady flow, accelerated
    const scalar intervalTolerance = coupling.steadyFlow();
    const bool accelerate =
        acceleration.active() && ((steadyTolerance > 0 && !coupling.active()) || intervalTolerance > 0);
    const bool consistentStep = accelerate ? acceleration.consistent() : pimple.consistent();
    Info<< "steadyAcceleration " << (accelerate ? acceleration.typeName() : word("none")) << nl;
    // after a step (the fields hold G(x_k)): the accelerated x_{k+1}, g_p included
    auto accelerateStep = [&]()
    {
        scalar gradP = driver.gradP();
        acceleration.endStep(U, p, phi, gradP);
        driver.setGradP(gradP);
    };
    // steady to tolerance t: pressure drop and flow rate moved by under t since the last step and,
    // accelerated, the step's own change (relative rms) as small, since consecutive accelerated
    // pressure drops can agree before the flow has converged
    auto steadyWithin = [&](scalar t, scalar dpNow, scalar dpLast, scalar UsNow, scalar UsLast)
    {
        return mag(dpNow - dpLast) <= t*mag(dpNow) && mag(UsNow - UsLast) <= t*mag(UsNow)
            && (!accelerate || acceleration.residual() <= t);
    };

    Info<< "\nStarting time loop\n" << endl;

    scalar dpOld = 0, UsOld = 0;
    bool flowMeasured = false;   // dp and U_s evaluated once
    // wall time of the flow solve itself (the PIMPLE loop), apart
    // from the coupling and the time loop's bookkeeping: what quasi-steady flow saves
    double flowSeconds = 0;
    double fieldWriteSeconds = 0, demWriteSeconds = 0;   // the written times: fields, the DEM's state
    label flowSolves = 0, pseudoSteps = 0, unconverged = 0;
    // wall time of the time loop (the set-up before it excluded): less the coupling's and the
    // DEM's, the fluid's share of the run, flow solve and each step's bookkeeping (writes, dp)
    const auto loopStart = std::chrono::steady_clock::now();
    while (runTime.run())
    {
        ++runTime;
        Info<< "Time = " << runTime.timeName() << nl << endl;

        coupling.beforeFluidStep();
        if (coupling.settled())
        {
            Info<< "Every particle is captured or gone: end" << nl;
            runTime.writeAndEnd();
            driver.write();
            coupling.write(runTime);
            break;
        }

        // one-way coupling through a steady flow: the flow is not solved again (frozen); quasi-
        // steady: only when its sources changed (couplingHook::solveFlow)
        const bool solveFlow = coupling.solveFlow();
        const bool iterated = solveFlow && intervalTolerance > 0;   // to the interval's steady flow
        const auto solveStart = std::chrono::steady_clock::now();
        if (iterated && accelerate) acceleration.restart();         // new sources: a new map
        scalar dpIt = dpOld, UsIt = UsOld;   // the last interval's: one step can be steady already
        for (label step = 0; solveFlow; ++step)
        {
            // a pseudo step of the iteration: no time passes, the last step's flow is the old one
            if (step > 0)
            {
                U.oldTime() = U;
                phi.oldTime() = phi;
            }
            if (accelerate) acceleration.beginStep(U, p, phi, driver.gradP());
            while (pimple.loop())
            {
                #include "UEqn.H"

                while (pimple.correct())
                {
                    #include "pEqn.H"
                }

                if (pimple.turbCorr())
                {
                    laminarTransport.correct();
                    turbulence->correct();
                }
            }
            if (!iterated) break;
            // as the steady solve's step below: measure, drive, accelerate, test
            const scalar dpI = dp.measure(p, U, driver, rho), UsI = dp.superficialVelocity();
            driver.endStep(U, p, phi);
            if (accelerate) accelerateStep();
            ++pseudoSteps;
            const bool steadyInterval = steadyWithin(intervalTolerance, dpI, dpIt, UsI, UsIt);
            dpIt = dpI;
            UsIt = UsI;
            if (steadyInterval) break;
            if (step + 1 == coupling.steadyFlowMaxSteps())
            {
                ++unconverged;
                break;
            }
        }

        flowSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - solveStart).count();
        flowSolves += solveFlow;

        // steady when neither the pressure drop nor the superficial velocity changes any more; a
        // step that did not solve the flow (frozen, or quasi-steady) left U, p and the driver as
        // they were: the last values stand, unevaluated and without reductions over the ranks
        const bool evaluate = solveFlow || !flowMeasured;
        const scalar dpNew = evaluate ? dp.update(p, U, driver, rho) : dp.repeat();
        const scalar UsNew = dp.superficialVelocity();
        flowMeasured = true;
        Info<< "pressureDrop = " << dpNew << " Pa, superficial velocity = " << UsNew << " m/s" << endl;

        coupling.afterFluidStep(solveFlow, mag(dpNew - dpOld)/max(mag(dpNew), VSMALL));
        if (evaluate && !iterated) driver.endStep(U, p, phi);
        if (accelerate && !iterated && solveFlow)
        {
            accelerateStep();
            Info<< "steadyAcceleration: step change " << acceleration.residual() << nl;
        }
        const bool steady =
            solveFlow
         && steadyTolerance > 0
         && runTime.timeIndex() > 2
         && mag(dpNew) + mag(UsNew) > 0
         && steadyWithin(steadyTolerance, dpNew, dpOld, UsNew, UsOld);
        dpOld = dpNew;
        UsOld = UsNew;
        const auto writeStart = std::chrono::steady_clock::now();
        if (steady)
        {
            Info<< "Steady: pressure drop changed by less than " << steadyTolerance << " (relative)" << nl;
            runTime.writeAndEnd();
        }
        else if (runTime.value() > runTime.endTime().value() - 0.5*runTime.deltaTValue() && !runTime.writeTime())
        {
            runTime.writeNow();     // the last step is always written: a run can be continued from it
        }
        else
        {
            runTime.write();
        }
        driver.write();
        const auto demWriteStart = std::chrono::steady_clock::now();
        coupling.write(runTime);
        const auto writeEnd = std::chrono::steady_clock::now();
        fieldWriteSeconds += std::chrono::duration<double>(demWriteStart - writeStart).count();
        demWriteSeconds += std::chrono::duration<double>(writeEnd - demWriteStart).count();

        runTime.printExecutionTime(Info);
    }

    if (intervalTolerance > 0)
    {
        Info<< "steady intervals: " << pseudoSteps << " pseudo steps in " << flowSolves << " solved intervals"
            << " (steadyFlow " << intervalTolerance << "), " << unconverged << " not steady in "
            << coupling.steadyFlowMaxSteps() << " steps" << nl;
    }
    Info<< "flow solve time: " << flowSeconds << " s in " << flowSolves << " solved steps" << nl
        << "time loop: " << std::chrono::duration<double>(std::chrono::steady_clock::now() - loopStart).count()
        << " s" << nl
        << "writes: fields " << fieldWriteSeconds << " s, DEM state " << demWriteSeconds << " s" << nl;
    Info<< "End\n" << endl;

    return 0;
}
