/* filtration-dem: run a LIGGGHTS deck with the filtration plugin loaded (DEM-only scenes).

   filtration-dem -in DECK [-report NAME[,NAME...] -results FILE] [LIGGGHTS options...]
   After the deck has run, each named equal-style variable is evaluated and written to FILE as a
   JSON object {"NAME": value, ...} (rank 0). All other options go to LIGGGHTS unchanged.
*/
#include <mpi.h>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>
#include "dem_host.h"

namespace {

std::vector<std::string> split(const std::string &list, char sep)
{
  std::vector<std::string> out;
  std::stringstream ss(list);
  for (std::string item; std::getline(ss, item, sep);)
    if (!item.empty()) out.push_back(item);
  return out;
}

int usage(const char *msg)
{
  std::fprintf(stderr, "filtration-dem: %s\nusage: filtration-dem -in DECK [-report A,B -results FILE] [LIGGGHTS options]\n", msg);
  return 2;
}

}  // namespace

int main(int argc, char **argv)
{
  // LIGGGHTS writes to stdout and may MPI_Abort on an error: line-buffer so the message survives
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);

  std::string deck, results;
  std::vector<std::string> report, lammps_args;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "-in" && has_value) deck = argv[++i];
    else if (a == "-report" && has_value) report = split(argv[++i], ',');
    else if (a == "-results" && has_value) results = argv[++i];
    else lammps_args.push_back(a);
  }
  int status = 0;
  if (deck.empty()) status = usage("no deck given (-in DECK)");
  else if (!report.empty() && results.empty()) status = usage("-report needs -results FILE");
  else if (!std::ifstream(deck)) status = usage(("cannot read deck '" + deck + "'").c_str());
  if (status) {
    MPI_Finalize();
    return status;
  }

  {
    Filtration::DemHost host(MPI_COMM_WORLD, lammps_args);
    host.file(deck);
    std::vector<double> values;
    for (const auto &name : report) values.push_back(host.variable(name));
    if (rank == 0 && !results.empty()) {
      std::ofstream out(results);
      out << std::setprecision(17) << "{";
      for (size_t k = 0; k < report.size(); ++k)
        out << (k ? ", " : "") << "\"" << report[k] << "\": " << values[k];
      out << "}\n";
    }
  }
  MPI_Finalize();
  return 0;
}
