#pragma once
// `brake-judder sweep`: one case file, one case parameter swept over a list of values (the
// paper's other pressures 15/25/35/45 bar, the DTV0 amplitude through Inputs/DTV0 scale, the
// initial speed). Each value is a full `brake-judder run` in its own folder DIR/<slug>_<value>,
// run as a separate process (up to --jobs at once); then DIR/sweep.csv, sweep.json and
// sweep.png (max BPV / BTV without and with T-M and the T-M contributions against the value).
#include <string>
#include <vector>

namespace pipeline {

/// `brake-judder sweep [case.prm] [--parameter "Stop/Line pressure"] [--values "15,25,35,45"]
///  [--jobs 2] [--output DIR] [--set ...] [--force]`; returns the exit status (non-zero if any
///  case failed; the others' results are kept).
int sweep_command(const std::vector<std::string>& args);

} // namespace pipeline
