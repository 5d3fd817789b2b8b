/*---------------------------------------------------------------------------*\
Class
    Foam::couplingHook

Description
    Where the particle coupling layer is called, once per fluid time step (one coupling
    interval), before the fluid step. Selected in constant/couplingProperties:

    \verbatim
    coupling     liggghts;     // none: pure CFD solver
    liggghts
    {
        deck                  "in.scene";   // LIGGGHTS deck (fix filtration/drag ... flow coupled)
        demStepsPerFluidStep  10;           // deltaT must equal this times the deck's timestep
        dragLaw               stokes;       // coupling/core/drag_laws.h
        momentumFeedback      auto;         // auto | on | off
        auxiliaryPoints       auto;         // auto (large particles) | off
        auxiliaryPointCount   48;           // M per large particle (even; multiples of 24 exact)
        pressureForce         undisturbedStress;  // none | paper | undisturbedStress
                                            //   (coupling/core/pressure_force.h)
        deposit               paper;        // paper | continuous | none
        depositSmoothing      0;            // [m] smoothing length of the deposit field (0: none)
        interpolation         cellGradient; // cellGradient | cellQuadratic | cellPoint |
                                            //   streamFunction (foamFluidField.H)
        // optional
        flow                  solved;       // solved | frozen (one-way through a steady flow)
        releaseVelocity       deck;         // deck | fluid: new particles start at the fluid velocity
        stopWhenSettled       false;        // end once every particle is captured or gone
        rampEvery             0;            // flow frozen: the drag's flow raised by rampGrowth
        rampGrowth            1.02;         //   every rampEvery steps (deck variable flow_scale)
        report                (captured);   // deck variables written at the end, with
        results               "dem.json";   //   removed_outside, as one JSON object
    }
    \endverbatim

    The coupling fills particleKsp (implicit, [1/s]) and particleForce (explicit, [m/s2]) and the
    Darcy model's deposit field; with `none` they stay zero.
\*---------------------------------------------------------------------------*/

#ifndef couplingHook_H
#define couplingHook_H

#include "volFields.H"
#include "Enum.H"
#include "autoPtr.H"
#include <memory>

namespace Filtration { class DemHost; class Coupler; }

namespace Foam
{

class darcyResistance;
class flowDriver;
class foamFluidField;

class couplingHook
{
public:
    enum class hookType { none, liggghts };
    static const Enum<hookType> hookNames;

private:
    hookType type_;
    bool initialisedMpi_;
    std::unique_ptr<foamFluidField> fluid_;
    std::unique_ptr<Filtration::DemHost> dem_;
    std::unique_ptr<Filtration::Coupler> coupler_;
    double couplingSeconds_ = 0, demSeconds_ = 0, particleCouplings_ = 0;   // timing
    long intervals_ = 0;                     // coupling intervals run
    label foldedIntervals_ = 0;              // of them, those whose sources the DEM summed (all ranks)
    bool frozenFlow_ = false, stopWhenSettled_ = false, settled_ = false;
    long released_ = -1;                 // particles moving at the first interval
    wordList report_;
    // particleColumns: LIGGGHTS dump columns of the particle table written at every write time
    wordList particleColumns_;
    fileName results_;
    fileName restartDir_;                // liggghts/ at the case root: <time>.restart, <time>.state
    bool momentumFeedback_ = false, auxiliaryPoints_ = false;   // the coupling plan, for restarts
    bool stressDivergence_ = false;      // the pressure force model needs the fluid's stress
    bool darcyLoad_ = false;             // depositLoad darcy: the deposits need the Darcy resistance
    long removedAtRestart_ = 0;
    // quasiSteady: the flow is solved again only when its sources changed (quasiSteady_ > 0)
    scalar quasiSteady_ = 0;
    bool flowSolved_ = true;             // the flow was solved in the last step
    bool flowConverged_ = false;         // its last solve changed the pressure drop by < quasiSteady_
    bool sourcesChanged_ = true;         // deposits rebuilt since the last solve
    vector forceAtSolve_ = Zero;        // the particles' force on the fluid at the last solve
    label flowSolves_ = 0, flowSkips_ = 0;
    // steadyFlow: a solved interval is iterated to its steady flow (pseudo steps, no time passing)
    scalar steadyFlow_ = 0;
    label steadyFlowMaxSteps_ = 500;

public:
    couplingHook
    (
        const volVectorField& U, const volScalarField& p, const dimensionedScalar& rho,
        const dimensionedScalar& nu, volScalarField& particleKsp, volVectorField& particleForce,
        darcyResistance& darcy, const flowDriver& driver
    );
    ~couplingHook();

    const word& typeName() const { return hookNames[type_]; }
    bool active() const { return type_ != hookType::none; }

    //- Exchange with the particles and advance them over one coupling interval
    void beforeFluidStep();

    //- At the fluid's write times: the DEM state (LIGGGHTS write_restart) and the coupler's
    //  counters to liggghts/<time>.restart and .state; a run started from that time reads them
    void write(const Time& runTime) const;

    //- flow frozen: one-way coupling through a steady flow, which is not solved again
    bool frozenFlow() const { return frozenFlow_; }

    //- Solve the flow in this step? Not when frozen; with quasiSteady q > 0 (creeping flow responds
    //  at once to its sources), only while its last solve still changed the pressure drop by more
    //  than q (relative), or when the deposits changed, or when the particles' total force on the
    //  fluid moved by more than q of itself since the last solve (collective: the same on all ranks)
    bool solveFlow();

    //- steadyFlow tolerance t > 0: each solved interval's flow is iterated (pseudo steps within
    //  the interval, Anderson-accelerated as a steady solve) until the pressure drop, the flow
    //  rate and the step's change move by under t (the creeping flow's instant response to its
    //  sources); 0: one relaxed step an interval, whose pseudo time step shrinks as h^2 (README)
    scalar steadyFlow() const { return steadyFlow_; }
    label steadyFlowMaxSteps() const { return steadyFlowMaxSteps_; }

    //- After the step: whether the flow was solved and the pressure drop's relative change
    void afterFluidStep(bool solved, scalar dpChange);
    //- stopWhenSettled and no particle left moving after the last interval
    bool settled() const { return settled_; }
};

}

#endif
