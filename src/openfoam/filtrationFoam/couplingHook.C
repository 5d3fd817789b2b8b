#include "couplingHook.H"
#include "rank_exchange.h"
#include "IOdictionary.H"
#include "fvcSurfaceIntegrate.H"
#include "Time.H"
#include "IFstream.H"
#include "OFstream.H"
#include "darcyResistance.H"
#include "foamFluidField.H"
#include "flowDriver.H"
#include "coupler.h"
#include "coupling_plan.h"
#include "dem_host.h"
#include <mpi.h>
#include <chrono>

const Foam::Enum<Foam::couplingHook::hookType> Foam::couplingHook::hookNames
({
    { hookType::none, "none" },
    { hookType::liggghts, "liggghts" },
});

Foam::couplingHook::couplingHook
(
    const volVectorField& U, const volScalarField& p, const dimensionedScalar& rho,
    const dimensionedScalar& nu, volScalarField& particleKsp, volVectorField& particleForce,
    darcyResistance& darcy, const flowDriver& driver
)
:
    type_(hookType::none),
    initialisedMpi_(false)
{
    const fvMesh& mesh = U.mesh();
    const IOdictionary props
    (
        IOobject("couplingProperties", mesh.time().constant(), mesh, IOobject::MUST_READ, IOobject::NO_WRITE)
    );
    type_ = hookNames.get("coupling", props);
    if (type_ == hookType::none) return;

    const dictionary& dict = props.subDict("liggghts");
    const fileName deck(dict.get<fileName>("deck").expand());
    Filtration::CouplingSettings settings;
    settings.demStepsPerInterval = dict.get<label>("demStepsPerFluidStep");
    settings.mu = (nu*rho).value();
    try
    {
        settings.law = Filtration::dragLawFromName(dict.get<word>("dragLaw"));
    }
    catch (const std::invalid_argument& e)
    {
        FatalIOErrorInFunction(dict) << "dragLaw: " << e.what() << exit(FatalIOError);
    }
    try
    {
        settings.pressureForce = Filtration::pressureForceFromName
        (
            dict.getOrDefault<word>("pressureForce", "undisturbedStress")
        );
    }
    catch (const std::invalid_argument& e)
    {
        FatalIOErrorInFunction(dict) << "pressureForce: " << e.what() << exit(FatalIOError);
    }
    try
    {
        settings.depositLoad = Filtration::depositLoadFromName(dict.getOrDefault<word>("depositLoad", "stokes"));
    }
    catch (const std::invalid_argument& e)
    {
        FatalIOErrorInFunction(dict) << "depositLoad: " << e.what() << exit(FatalIOError);
    }
    settings.apPoints = dict.getOrDefault<label>("auxiliaryPointCount", settings.apPoints);
    if (settings.apPoints < 6 || settings.apPoints % 2)
    {
        FatalIOErrorInFunction(dict) << "auxiliaryPointCount " << settings.apPoints
            << " must be even and at least 6 (multiples of 24 are exact for linear pressure)" << exit(FatalIOError);
    }
    const word deposit(dict.getOrDefault<word>("deposit", "none"));
    if (deposit != "none")
    {
        settings.deposit = true;
        settings.depositMode = deposit == "paper" ? Filtration::DepositMode::paper
            : deposit == "continuous" ? Filtration::DepositMode::continuous
            : (FatalIOErrorInFunction(dict) << "deposit '" << deposit
               << "' unknown; valid: none, paper, continuous" << exit(FatalIOError), Filtration::DepositMode::paper);
        if (!darcy.active())
        {
            FatalIOErrorInFunction(dict) << "deposit " << deposit << " needs a darcy model in filtrationProperties"
                << exit(FatalIOError);
        }
    }
    const word flow(dict.getOrDefault<word>("flow", "solved"));
    if (flow != "solved" && flow != "frozen")
    {
        FatalIOErrorInFunction(dict) << "flow '" << flow << "' unknown; valid: solved, frozen" << exit(FatalIOError);
    }
    frozenFlow_ = flow == "frozen";
    quasiSteady_ = dict.getOrDefault<scalar>("quasiSteady", 0);
    if (!(quasiSteady_ >= 0 && quasiSteady_ < 1))
    {
        FatalIOErrorInFunction(dict) << "quasiSteady = " << quasiSteady_ << " must lie in [0, 1) (0: solve the "
            << "flow every interval)" << exit(FatalIOError);
    }
    steadyFlow_ = dict.getOrDefault<scalar>("steadyFlow", 0);
    if (!(steadyFlow_ >= 0 && steadyFlow_ < 1))
    {
        FatalIOErrorInFunction(dict) << "steadyFlow = " << steadyFlow_ << " must lie in [0, 1) (0: one step "
            << "an interval)" << exit(FatalIOError);
    }
    steadyFlowMaxSteps_ = dict.getOrDefault<label>("steadyFlowMaxSteps", 500);
    if (steadyFlowMaxSteps_ < 1)
    {
        FatalIOErrorInFunction(dict) << "steadyFlowMaxSteps = " << steadyFlowMaxSteps_ << " must be >= 1"
            << exit(FatalIOError);
    }
    if (steadyFlow_ > 0 && frozenFlow_)
    {
        FatalIOErrorInFunction(dict) << "steadyFlow " << steadyFlow_ << " with flow frozen: a frozen flow is "
            << "not solved" << exit(FatalIOError);
    }
    stopWhenSettled_ = dict.getOrDefault<bool>("stopWhenSettled", false);
    // a frozen creeping flow raised step by step (coupler.h): the deposits' blow-off
    settings.rampEvery = dict.getOrDefault<label>("rampEvery", 0);
    settings.rampGrowth = dict.getOrDefault<scalar>("rampGrowth", 1.0);
    if (settings.rampEvery < 0 || (settings.rampEvery > 0 && !(settings.rampGrowth > 0)))
    {
        FatalIOErrorInFunction(dict) << "rampEvery must be >= 0 and rampGrowth > 0" << exit(FatalIOError);
    }
    if (settings.rampEvery > 0 && !frozenFlow_)
    {
        FatalIOErrorInFunction(dict) << "rampEvery needs flow frozen (the drag scales a frozen creeping flow)"
            << exit(FatalIOError);
    }
    settings.releaseAtFluidVelocity = dict.getOrDefault<word>("releaseVelocity", "deck") == "fluid";
    const word fold(dict.getOrDefault<word>("foldSources", "on"));
    if (fold != "on" && fold != "off")
    {
        FatalIOErrorInFunction(dict) << "foldSources '" << fold << "' unknown; valid: on, off" << exit(FatalIOError);
    }
    settings.foldSources = fold == "on";
    report_ = dict.getOrDefault<wordList>("report", wordList());
    particleColumns_ = dict.getOrDefault<wordList>("particleColumns", wordList());
    if (!report_.empty()) results_ = dict.get<fileName>("results").expand();
    // auto | on | off switches of the coupling plan
    auto autoOnOff = [&dict](const word& key)
    {
        const word value(dict.getOrDefault<word>(key, "auto"));
        if (value != "auto" && value != "on" && value != "off")
        {
            FatalIOErrorInFunction(dict) << key << " '" << value << "' unknown; valid: auto, on, off"
                << exit(FatalIOError);
        }
        return value == "auto" ? -1 : value == "on" ? 1 : 0;
    };
    const int feedback = autoOnOff("momentumFeedback"), auxiliary = autoOnOff("auxiliaryPoints");

    int ready = 0;
    MPI_Initialized(&ready);
    if (!ready)
    {
        MPI_Init(nullptr, nullptr);        // serial OpenFOAM does not initialise MPI
        initialisedMpi_ = true;
    }
    // restart: the DEM state written with the fluid's start time (write()), if there is one; the
    // deck reads it when `restarting` is 1 (read_restart ${restart_file} instead of building)
    restartDir_ = mesh.time().globalPath()/"liggghts";
    const fileName restartFile(restartDir_/(mesh.time().timeName() + ".restart"));
    const bool restarting = isFile(restartFile);
    const std::string logSuffix(restarting ? "." + mesh.time().timeName() : std::string());
    // a screen file, not "none": some LIGGGHTS fixes print to the screen unchecked
    std::vector<std::string> args
    {
        "-log", mesh.time().path()/word("log.liggghts" + logSuffix), "-screen", mesh.time().path()/"screen.liggghts",
        "-var", "restarting", restarting ? "1" : "0", "-var", "restart_file", restarting ? restartFile : "none"
    };
    // the deck's variables, as the DEM driver's -var NAME VALUE: the one way a deck is given its
    // values (its `variable NAME index DEFAULT` lines hold the defaults)
    const dictionary& variables = dict.subOrEmptyDict("deckVariables");
    for (const entry& e : variables)
    {
        args.insert(args.end(), {"-var", e.keyword(), variables.get<string>(e.keyword())});
    }
    dem_.reset(new Filtration::DemHost(MPI_COMM_WORLD, args));
    if (restarting) Info<< "coupling: DEM restarts from " << restartFile << endl;
    dem_->file(deck);

    const scalar dtFluid = mesh.time().deltaTValue(), interval = settings.demStepsPerInterval*dem_->timestep();
    if (mag(dtFluid - interval) > 1e-9*interval)
    {
        FatalIOErrorInFunction(dict) << "deltaT (" << dtFluid << " s) must equal demStepsPerFluidStep x the "
            << "deck's timestep (" << settings.demStepsPerInterval << " x " << dem_->timestep() << " s)"
            << exit(FatalIOError);
    }

    // what the scene needs (coupling/core/coupling_plan.h)
    Filtration::SceneFigures scene{};
    for (int i = 0; i < dem_->nLocal(); ++i)
    {
        scene.maxParticleDiameter = max(scene.maxParticleDiameter, 2*dem_->radius(i));
        scene.particleVolume += constant::mathematical::pi/6*pow3(2*dem_->radius(i));
        const scalar tau = dem_->mass(i)/(3*constant::mathematical::pi*settings.mu*2*dem_->radius(i));
        scene.minRelaxationTime = i ? min(scene.minRelaxationTime, tau) : tau;
    }
    reduce(scene.maxParticleDiameter, maxOp<scalar>());
    reduce(scene.particleVolume, sumOp<scalar>());
    scene.minCellSize = gMin(foamFluidField::cellSizes(mesh));      // 2D: not the slab's depth
    scene.domainVolume = gSum(mesh.V().field());
    // the Courant rate 0.5 sum_f |phi_f| / V: sum_i |u_i| / h_i on a hex, blind to a 2D slab's depth
    const surfaceScalarField& phi = mesh.lookupObject<surfaceScalarField>("phi");
    scene.maxSpeedPerCellSize = gMax(0.5*fvc::surfaceSum(mag(phi))().primitiveField()/mesh.V().field());
    scene.couplingInterval = interval;
    scene.darcyModel = darcy.active();
    Filtration::PlanSettings plan;
    plan.feedback = feedback;
    plan.auxiliary = auxiliary;
    Filtration::CouplingPlan chosen;
    if (restarting)
    {
        // the plan the run was started with: a restart continues the same model (the particle
        // volume fraction or the flow may have changed since, and the start was checked then)
        IFstream is(restartDir_/(mesh.time().timeName() + ".state"));
        const dictionary state(is);
        chosen.momentumFeedback = state.get<bool>("momentumFeedback");
        chosen.auxiliaryPoints = state.get<bool>("auxiliaryPoints");
        removedAtRestart_ = state.get<label>("removedOutside");
        chosen.log = "coupling plan of the restarted run: momentum feedback "
            + std::string(chosen.momentumFeedback ? "on" : "off") + ", auxiliary points "
            + std::string(chosen.auxiliaryPoints ? "on" : "off");
    }
    else
    {
        try
        {
            chosen = Filtration::planCoupling(scene, plan);
        }
        catch (const std::invalid_argument& e)
        {
            FatalIOErrorInFunction(dict) << e.what() << exit(FatalIOError);
        }
    }
    momentumFeedback_ = chosen.momentumFeedback;
    auxiliaryPoints_ = chosen.auxiliaryPoints;
    Info<< chosen.log.c_str() << endl;
    if (frozenFlow_ && chosen.momentumFeedback)
    {
        FatalIOErrorInFunction(dict) << "flow frozen needs one-way coupling: momentum feedback is on ("
            << chosen.log.c_str() << "); set momentumFeedback off or flow solved" << exit(FatalIOError);
    }
    settings.momentumFeedback = chosen.momentumFeedback;
    settings.apThreshold = chosen.auxiliaryPoints ? plan.apThreshold : GREAT;

    const foamFluidField::interpolationType interpolation = foamFluidField::interpolationNames.getOrDefault
    (
        "interpolation", dict, foamFluidField::interpolationType::cellGradient
    );
    Info<< "fluid at the particles: " << foamFluidField::interpolationNames[interpolation] << " interpolation"
        << endl;
    const scalar depositSmoothing = dict.getOrDefault<scalar>("depositSmoothing", 0);
    if (depositSmoothing < 0)
    {
        FatalIOErrorInFunction(dict) << "depositSmoothing (" << depositSmoothing << " m) must be >= 0"
            << exit(FatalIOError);
    }
    fluid_.reset(new foamFluidField
    (
        U, p, rho.value(), nu, driver, darcy, particleKsp, particleForce, interpolation, depositSmoothing
    ));
    stressDivergence_ = settings.pressureForce == Filtration::PressureForce::undisturbedStress;
    darcyLoad_ = settings.deposit && settings.depositLoad == Filtration::DepositLoad::darcy;
    Info<< "pressure force: " << dict.getOrDefault<word>("pressureForce", "undisturbedStress")
        << " (coupling/core/pressure_force.h), " << settings.apPoints << " auxiliary points per large particle"
        << "; deposit load: " << dict.getOrDefault<word>("depositLoad", "stokes") << " (coupling/core/deposit_load.h)"
        << endl;
    coupler_.reset(new Filtration::Coupler(*dem_, *fluid_, settings));
    coupler_->setRemovedOutside(removedAtRestart_);
}

void Foam::couplingHook::write(const Time& runTime) const
{
    if (!dem_ || !runTime.writeTime()) return;
    if (Pstream::master()) mkDir(restartDir_);
    MPI_Barrier(MPI_COMM_WORLD);
    if (!particleColumns_.empty())
    {
        // the particles at this time as text (liggghts/<time>.particles): what each one is and where
        std::string columns;
        for (const word& c : particleColumns_) columns += " " + c;
        dem_->command("write_dump all custom " + restartDir_/(runTime.timeName() + ".particles") + columns
                      + " modify sort id");
    }
    // LIGGGHTS refuses to write (or read) a state without particles ("atom types must start from 1")
    if (dem_->countAll() == 0) return;
    // every rank takes part in write_restart; the master writes the coupler's own counters
    dem_->command("write_restart " + restartDir_/(runTime.timeName() + ".restart"));
    if (Pstream::master())
    {
        OFstream os(restartDir_/(runTime.timeName() + ".state"));
        os  << "removedOutside " << coupler_->removedOutside() << ";" << nl
            << "momentumFeedback " << (momentumFeedback_ ? "true" : "false") << ";" << nl
            << "auxiliaryPoints " << (auxiliaryPoints_ ? "true" : "false") << ";" << nl;
    }
}

Foam::couplingHook::~couplingHook()
{
    if (coupler_)
    {
        Info<< "coupling time: exchange+feedback " << couplingSeconds_ << " s, DEM " << demSeconds_
            << " s, " << 1e9*couplingSeconds_/max(particleCouplings_, 1.0) << " ns per particle per coupling"
            << ", deposit field " << coupler_->depositSeconds() << " s (in exchange+feedback)" << endl;
        // docs/coupling.md: the DEM's last half kick summed the sources on every rank
        Info<< "momentum sources folded into the DEM in " << foldedIntervals_ << " of " << intervals_
            << " intervals" << endl;
        // the coupling's own messages between ranks (rank_exchange.h), the largest rank's, per interval
        const Filtration::ExchangeVolume& v = Filtration::exchangeVolume();
        const scalar perInterval = 1.0/max(scalar(intervals_), 1.0);
        Info<< "coupling exchange: " << returnReduce(scalar(v.bytes), maxOp<scalar>())*perInterval
            << " bytes, " << returnReduce(scalar(v.messages), maxOp<scalar>())*perInterval
            << " messages per rank per interval (largest rank), " << label(v.calls)/max(label(intervals_), 1)
            << " exchanges" << endl;
        if (quasiSteady_ > 0)
        {
            Info<< "quasi-steady flow: solved in " << flowSolves_ << " of " << flowSolves_ + flowSkips_
                << " intervals (quasiSteady " << quasiSteady_ << ")" << endl;
        }
    }
    if (dem_ && !report_.empty())
    {
        std::vector<std::string> names(report_.begin(), report_.end());
        dem_->writeVariables(names, results_, {{"removed_outside", double(coupler_->removedOutside())}});
    }
    coupler_.reset();
    dem_.reset();
    if (initialisedMpi_) MPI_Finalize();
}

void Foam::couplingHook::beforeFluidStep()
{
    if (!coupler_) return;
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    fluid_->update(stressDivergence_, darcyLoad_, !frozenFlow_ && flowSolved_);
    coupler_->exchange();
    const auto t1 = clock::now();
    coupler_->advance();
    const auto t2 = clock::now();
    coupler_->feedback();
    const auto t3 = clock::now();
    couplingSeconds_ += std::chrono::duration<double>((t1 - t0) + (t3 - t2)).count();
    demSeconds_ += std::chrono::duration<double>(t2 - t1).count();
    particleCouplings_ += returnReduce(scalar(dem_->nLocal()), sumOp<scalar>());
    foldedIntervals_ += returnReduce(label(coupler_->sourcesFolded()), minOp<label>());
    ++intervals_;
    if (stopWhenSettled_)
    {
        const long moving = dem_->countMoving();
        if (released_ < 0) released_ = moving;
        Info<< "progress " << released_ - moving << "/" << released_ << " settled" << endl;
        settled_ = moving == 0;
    }
    Info<< "coupling: " << returnReduce(label(dem_->nLocal()), sumOp<label>()) << " particles, "
        << coupler_->removedOutside() << " removed outside the mesh so far" << endl;
    sourcesChanged_ = sourcesChanged_ || coupler_->depositChanged();
}

bool Foam::couplingHook::solveFlow()
{
    if (frozenFlow_) return false;
    if (!coupler_ || quasiSteady_ <= 0) return true;
    // lastFluidForce is summed over the ranks' particles: reduce it so every rank decides alike
    vector F(coupler_->lastFluidForce()[0], coupler_->lastFluidForce()[1], coupler_->lastFluidForce()[2]);
    reduce(F, sumOp<vector>());
    const bool forceMoved = mag(F - forceAtSolve_) > quasiSteady_*max(mag(F), VSMALL);
    const bool solve = !flowConverged_ || sourcesChanged_ || forceMoved;
    if (solve) forceAtSolve_ = F;
    ++(solve ? flowSolves_ : flowSkips_);
    return solve;
}

void Foam::couplingHook::afterFluidStep(bool solved, scalar dpChange)
{
    flowSolved_ = solved;
    if (!solved) return;
    flowConverged_ = dpChange <= quasiSteady_;
    sourcesChanged_ = false;
}
