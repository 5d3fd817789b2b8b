#include "dem_host.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <stdexcept>
#include <string>
#include <vector>
#include "atom.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "fix_filtration_drag.h"
#include "fix_property_atom.h"
#include "modify.h"
#include "particle_state.h"
#include "update.h"
#include "input.h"
#include "lammps.h"
#include "registrar.h"
#include "variable.h"

using namespace Filtration;

namespace Filtration {

DemHost::DemHost(MPI_Comm comm, const std::vector<std::string> &args)
{
  std::vector<std::string> owned;
  owned.reserve(args.size() + 1);
  owned.push_back("liggghts");
  owned.insert(owned.end(), args.begin(), args.end());
  std::vector<char *> argv;
  for (auto &a : owned) argv.push_back(&a[0]);
  argv.push_back(nullptr);
  lmp_ = new LAMMPS_NS::LAMMPS(static_cast<int>(owned.size()), argv.data(), comm);
  filtration_register_fixes(lmp_);
  bindProperties();
}

DemHost::~DemHost() { delete lmp_; }

void DemHost::file(const std::string &deck)
{
  std::string path = deck;
  setUp_ = false;
  lmp_->input->file(&path[0]);
  bindProperties();
}

void DemHost::execute(const std::string &line)
{
  std::string copy = line;
  lmp_->input->one(&copy[0]);
  bindProperties();  // a run or a command may have moved the per-atom arrays
}

void DemHost::command(const std::string &line)
{
  setUp_ = false;
  execute(line);
}

void DemHost::setting(const std::string &line) { execute(line); }

bool DemHost::hasVariable(const std::string &name)
{
  std::string copy = name;
  return lmp_->input->variable->find(&copy[0]) >= 0;
}

double DemHost::variable(const std::string &name)
{
  std::string copy = name;
  const int index = lmp_->input->variable->find(&copy[0]);
  if (index < 0) {
    const std::string msg = "deck defines no variable '" + name + "'";
    lmp_->error->all(FLERR, msg.c_str());
  }
  return lmp_->input->variable->compute_equal(index);
}

double *DemHost::property(const char *name, int ncomponents) const
{
  auto *p = static_cast<LAMMPS_NS::FixPropertyAtom *>(
      lmp_->modify->find_fix_property(name, "property/atom", ncomponents == 1 ? "scalar" : "vector",
                                      ncomponents == 1 ? 0 : ncomponents, 0, "coupling", false));
  if (!p) return nullptr;
  if (ncomponents == 1) return p->vector_atom;
  return p->array_atom ? p->array_atom[0] : nullptr;  // one block (LIGGGHTS' 2D arrays)
}

long DemHost::tag(int i) const { return lmp_->atom->tag[i]; }
double DemHost::timestep() const { return lmp_->update->dt; }

void DemHost::bindProperties()
{
  LAMMPS_NS::Atom *atom = lmp_->atom;
  nlocal_ = &atom->nlocal;
  x_ = atom->x ? atom->x[0] : nullptr;
  v_ = atom->v ? atom->v[0] : nullptr;
  radius_ = atom->radius;
  rmass_ = atom->rmass;
  state_ = property(STATE_PROPERTY, 1);
  fluidVelocity_ = property(FLUID_VELOCITY_PROPERTY, 3);
  fluidForce_ = property(FLUID_FORCE_PROPERTY, 3);
  fluidImpulse_ = property(FLUID_IMPULSE_PROPERTY, 3);
  sampleOwner_ = property(COUPLING_CELL_PROPERTY, 2);
  const LAMMPS_NS::Domain *d = lmp_->domain;
  if (!d->box_exist) return;
  const int periodic[3] = {d->xperiodic, d->yperiodic, d->zperiodic};
  for (int k = 0; k < 3; ++k) {
    periodic_[k] = periodic[k] != 0;
    boxLo_[k] = d->boxlo[k];
    boxHi_[k] = d->boxhi[k];
  }
}

double *DemHost::missingProperty() const
{
  lmp_->error->all(FLERR, "coupling: the deck needs 'fix ... filtration/drag ... flow coupled'");
  throw std::logic_error("unreachable");  // error->all does not return
}

long DemHost::countMoving()
{
  long moving = 0, all = 0;
  for (int i = 0; i < nLocal(); ++i) moving += state(i) != IMMOBILISED;
  MPI_Allreduce(&moving, &all, 1, MPI_LONG, MPI_SUM, lmp_->world);
  return all + pendingInsertions();  // a stream being injected has not settled
}

long DemHost::pendingInsertions() const
{
  // fix filtration/inject's global count of rows still to create
  long pending = 0;
  LAMMPS_NS::Modify *modify = lmp_->modify;
  for (int f = 0; f < modify->nfix; ++f)
    if (std::string(modify->fix[f]->style) == "filtration/inject")
      pending += static_cast<long>(modify->fix[f]->compute_scalar());
  return pending;
}

long DemHost::countAll()
{
  long n = nLocal(), all = 0;
  MPI_Allreduce(&n, &all, 1, MPI_LONG, MPI_SUM, lmp_->world);
  return all;
}

void DemHost::writeVariables(const std::vector<std::string> &names, const std::string &path,
                             const std::vector<std::pair<std::string, double>> &extra)
{
  std::vector<std::pair<std::string, double>> values;
  for (const auto &name : names) values.push_back({name, variable(name)});
  values.insert(values.end(), extra.begin(), extra.end());
  int rank = 0;
  MPI_Comm_rank(lmp_->world, &rank);
  if (rank != 0) return;
  std::ofstream out(path);
  out << std::setprecision(17) << "{";
  for (size_t k = 0; k < values.size(); ++k)
    out << (k ? ", " : "") << "\"" << values[k].first << "\": " << values[k].second;
  out << "}\n";
  if (!out) lmp_->error->one(FLERR, ("cannot write " + path).c_str());
}

void DemHost::setFlowScale(double s)
{
  char line[128];
  std::snprintf(line, sizeof line, "fix_modify drag scale %.17g", s);
  setting(line);
  std::snprintf(line, sizeof line, "variable flow_scale equal %.17g", s);
  setting(line);
}

std::vector<LAMMPS_NS::FixFiltrationDrag *> DemHost::dragFixes() const
{
  std::vector<LAMMPS_NS::FixFiltrationDrag *> drags;
  LAMMPS_NS::Modify *modify = lmp_->modify;
  for (int f = 0; f < modify->nfix; ++f)
    if (std::string(modify->fix[f]->style) == "filtration/drag")
      drags.push_back(static_cast<LAMMPS_NS::FixFiltrationDrag *>(modify->fix[f]));
  return drags;
}

bool DemHost::foldSources(FoldedSources *target)
{
  // one drag fix folds; with several (particle groups of their own) the coupler takes them all
  fold_ = dragFixes().size() == 1 ? target : nullptr;
  return fold_ != nullptr;
}

void DemHost::run(long steps)
{
  if (!lmp_->update->first_update) setUpFirstRun();
  if (fold_) dragFixes()[0]->foldSources(fold_);  // for this run alone (not the set-up's run 0)
  execute("run " + std::to_string(steps) + (setUp_ ? " pre no" : " pre yes") + " post no");
  setUp_ = true;
}

void DemHost::setUpFirstRun()
{
  // LIGGGHTS sets every fix property/atom value to its default in the set-up of the first run
  // (why its `set` refuses to follow a fix property/atom without a run). The coupling writes its
  // samples (fluid velocity, force) before the interval's run: at the first run they were lost,
  // and every particle present from the start took its first interval in fluid at rest, an error
  // of order dt/tau in its velocity (first order in the step in singleFibre's inertial capture).
  // So the first run is preceded by a set-up of its own, and the samples are kept across it by tag
  // (created atoms sit on their own rank: the set-up migrates none). The fluid impulse is the
  // run's to sum: it starts from 0.
  if (lmp_->atom->map_style == 0)
    lmp_->error->all(FLERR, "coupling: the deck needs 'atom_modify map array' (or hash): particles are found by tag");
  double *const arrays[] = {fluidVelocity_, fluidForce_, sampleOwner_};
  const int widths[] = {3, 3, 2};
  const int n = nLocal();
  std::vector<long> tags(n);
  std::vector<std::vector<double>> kept(3);
  for (int i = 0; i < n; ++i) tags[i] = tag(i);
  for (int a = 0; a < 3; ++a)
    if (arrays[a]) kept[a].assign(arrays[a], arrays[a] + widths[a] * n);
  execute("run 0 pre yes post no");
  setUp_ = true;
  double *const bound[] = {fluidVelocity_, fluidForce_, sampleOwner_};
  for (int j = 0; j < n; ++j) {
    const int i = lmp_->atom->map(static_cast<int>(tags[j]));
    if (i < 0 || i >= nLocal()) continue;
    for (int a = 0; a < 3; ++a)
      if (bound[a] && !kept[a].empty()) std::copy_n(&kept[a][widths[a] * j], widths[a], bound[a] + widths[a] * i);
  }
}

long DemHost::remove(const std::vector<long> &tags)
{
  // every rank must issue the same commands: gather the (few) tags everywhere first
  int nprocs = 1, local = static_cast<int>(tags.size());
  MPI_Comm_size(lmp_->world, &nprocs);
  std::vector<int> counts(nprocs), offsets(nprocs, 0);
  MPI_Allgather(&local, 1, MPI_INT, counts.data(), 1, MPI_INT, lmp_->world);
  for (int r = 1; r < nprocs; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
  const int total = offsets[nprocs - 1] + counts[nprocs - 1];
  if (total == 0) return 0;
  std::vector<long> all(total);
  MPI_Allgatherv(tags.data(), local, MPI_LONG, all.data(), counts.data(), offsets.data(), MPI_LONG, lmp_->world);
  for (int k = 0; k < total; k += 200) {
    std::string ids;
    for (int j = k; j < std::min(total, k + 200); ++j) ids += " " + std::to_string(all[j]);
    command("group filtration_gone id" + ids);
  }
  command("delete_atoms group filtration_gone compress no");
  command("group filtration_gone delete");
  return total;
}

}  // namespace Filtration
