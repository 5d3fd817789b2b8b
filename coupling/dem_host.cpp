#include "dem_host.h"

#include <stdexcept>
#include <vector>
#include "error.h"
#include "input.h"
#include "lammps.h"
#include "registrar.h"
#include "variable.h"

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
}

DemHost::~DemHost() { delete lmp_; }

void DemHost::file(const std::string &deck)
{
  std::string path = deck;
  lmp_->input->file(&path[0]);
}

void DemHost::command(const std::string &line)
{
  std::string copy = line;
  lmp_->input->one(&copy[0]);
}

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

}  // namespace Filtration
