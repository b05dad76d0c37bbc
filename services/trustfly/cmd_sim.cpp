// `trustfly sim`: placeholder until the embedded runner lands (libs/sim).
#include "commands.hpp"

namespace tf::cli {
void register_sim(CLI::App&, const GlobalOptions&, Action&) {}
}  // namespace tf::cli
