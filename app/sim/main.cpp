// vsa-sim: runs scenarios and studies of VSA Workbench from the command line.
// Exit codes: commands.hpp (and README, "Exit codes").
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>

#include "commands.hpp"
#include "vsa/core/output_file.hpp"
#include "vsa/core/simulation.hpp"
#include "vsa/core/version.hpp"

namespace {

// Standard output is an output too: a table printed to /dev/full or a closed pipe is an error.
int check_stdout() {
  errno = 0;
  std::cout.flush();  // synced with stdio: this flushes stdout, and sets errno if that fails
  if (std::fflush(stdout) != 0 || std::ferror(stdout) || !std::cout) {
    const int err = errno;
    std::cerr << "vsa-sim: cannot write standard output: "
              << (err != 0 ? std::strerror(err) : "write error") << '\n';
    return vsa::cli::kExitIoError;
  }
  return vsa::cli::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace vsa::cli;
  CLI::App app{"vsa-sim — simulate the two-inertia variable stiffness actuator"};
  app.set_version_flag("--version", vsa::version_text("vsa-sim"));
  app.require_subcommand(1);
  register_run(app);
  register_bench(app);
  register_lmi(app);
  register_table2(app);
  register_rig(app);
  register_keys(app);
  register_sweep(app);
  register_bode(app);
  register_frf(app);
  register_spectrum(app);
  register_identify(app);
#ifdef VSA_SIM_PLOT
  register_plot(app);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);  // CLI11's codes, and the rig's (a CLI::RuntimeError)
    const int out = check_stdout();
    return rc != kExitOk ? rc : out;
  } catch (const vsa::DivergenceError& e) {
    std::cerr << "vsa-sim: " << e.what() << '\n';
    return kExitDiverged;
  } catch (const vsa::IoError& e) {
    std::cerr << "vsa-sim: " << e.what() << '\n';
    return kExitIoError;
  } catch (const std::exception& e) {
    std::cerr << "vsa-sim: " << e.what() << '\n';
    return kExitInvalidInput;
  }
  return check_stdout();
}
