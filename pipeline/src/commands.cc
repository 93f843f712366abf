#include "pipeline/commands.h"

#include "common/errors.h"
#include "common/interrupt.h"
#include "common/mpi_session.h"

#include <iostream>
#include <new>

namespace pipeline {

const std::vector<Command>& command_summaries() {
  static const std::vector<Command> list = {
      {"mesh", "build the ventilated-disc hex mesh with measured LRO/DTV (Gmsh MSH 4.1 + VTU)", {}},
      {"thermal", "transient thermo-mechanical FE of the stop; writes DTV_T(t, phi)", {}},
      {"judder",
       "8-DOF caliper/pad model driven by DTV0 (+ DTV_T): pressure, torque, BPV, BTV",
       {}},
      {"compare",
       "envelopes and T-M contributions C_u, C_l, C_a of two runs (without/with T-M)",
       {}},
      {"run", "the whole chain on one case: mesh, judder without/with T-M, thermal FE, report", {}},
      {"sweep", "run cases over line pressure, DTV0 amplitude or initial speed; summary table", {}},
      {"synth",
       "synthetic measured run (brake-dyno-run/1) from the judder model with artefacts",
       {}},
      {"close-loop", "fit and rank missing effects on a measured run's residual; report", {}},
      {"tei", "thermoelastic-instability onset of the disc-pad pair per circumferential order", {}},
  };
  return list;
}

namespace {
// An error message as the terminal gets it: each line through common::printable (a value read
// from a file may hold control characters, a terminal escape, or bytes that are not UTF-8: a
// Latin-1 header, a UTF-16 file), the line breaks kept.
std::string printable_lines(const std::string& text) {
  std::string out;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = text.find('\n', begin);
    out += common::printable(text.substr(begin, end == std::string::npos ? end : end - begin));
    if (end == std::string::npos)
      return out;
    out += '\n';
    begin = end + 1;
  }
}

void print_help(std::ostream& out, const std::vector<Command>& list) {
  out << "brake-judder: disc-brake judder with thermo-mechanical coupling\n\n"
         "usage: brake-judder <command> [parameters.prm|.json] [options]\n"
         "       brake-judder <command> --help\n"
         "       brake-judder --version\n"
         "       brake-judder <command> --print-parameters   (documented default parameters)\n\n"
         "commands:\n";
  for (const auto& c : list)
    out << "  " << c.name << std::string(c.name.size() < 12 ? 12 - c.name.size() : 1, ' ')
        << c.summary << "\n";
}
} // namespace

int main_dispatch(int argc, char** argv, const BuildInfo& build, const std::vector<Command>& list) {
  // MPI for the stages that can run on several ranks (`mpirun -np N brake-judder thermal ...`):
  // initialised at once under mpirun, else only by the stage that needs it (mpi_session.h), so
  // that --help, an input error and the serial stages do not pay its start-up.
  common::MpiSession mpi(argc, argv);
  // Ctrl-C / SIGTERM: children terminated, temporaries removed, exit 130 / 143 (interrupt.h).
  common::install_interrupt_handlers();

  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && (args[0] == "--version" || args[0] == "version")) {
    std::cout << "brake-judder " << build.version << " (commit " << build.commit << ")\n";
    return 0;
  }
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    print_help(std::cout, list);
    return args.empty() ? 2 : 0;
  }
  const std::string name = args[0];
  args.erase(args.begin());
  for (const auto& c : list) {
    if (c.name != name)
      continue;
    try {
      return c.run(args);
    } catch (const common::InputError& e) {
      std::cerr << "brake-judder " << name << ": error: " << printable_lines(e.what()) << "\n";
      return 2;
    } catch (const common::NumericalError& e) {
      std::cerr << "brake-judder " << name << ": numerical failure: " << printable_lines(e.what())
                << "\n";
      return 1;
    } catch (const std::bad_alloc&) {
      std::cerr << "brake-judder " << name
                << ": out of memory: the problem does not fit into this machine's memory "
                   "(reduce the mesh refinement, the output rate or the stop duration)\n";
      return 1;
    } catch (const std::exception& e) {
      std::cerr << "brake-judder " << name << ": internal error: " << printable_lines(e.what())
                << "\n";
      return 1;
    } catch (...) {
      std::cerr << "brake-judder " << name << ": internal error (unknown exception)\n";
      return 1;
    }
  }
  std::cerr << "brake-judder: unknown command '" << name << "'\n\n";
  print_help(std::cerr, list);
  return 2;
}

} // namespace pipeline
