// vsa-sim: runs scenarios and studies of VSA Workbench from the command line.
#include <exception>
#include <iostream>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"vsa-sim — simulate the two-inertia variable stiffness actuator"};
  app.require_subcommand(1);
  vsa::cli::register_run(app);
  vsa::cli::register_bench(app);
  vsa::cli::register_lmi(app);
  vsa::cli::register_table2(app);
  vsa::cli::register_rig(app);
#ifdef VSA_SIM_PLOT
  vsa::cli::register_plot(app);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "vsa-sim: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
