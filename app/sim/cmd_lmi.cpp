// vsa-sim lmi --xi 0.5 --omega 0.1 [--X 3.9]: the feasible observer gains of Eq. 18.
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "vsa/core/lmi.hpp"

namespace vsa::cli {

namespace {

struct LmiOptions {
  double xi = 0.5;
  double omega = 0.1;
  double X = 0.0;
  double J = 1.8433e-2;
};

void lmi_command(const LmiOptions& o) {
  const LmiRange r = lmi_feasible_range(o.xi, o.omega);
  if (!r.feasible) {
    std::printf("xi = %g, Omega = %g: Eq. 18 has no feasible X (needs xi*Omega <= 1)\n", o.xi,
                o.omega);
    return;
  }
  std::printf("xi = %g, Omega = %g: feasible %s\n", o.xi, o.omega, lmi_bounds_text(r).c_str());
  if (o.X > 0.0) {
    std::printf(
        "X = %g is %s; observer rate 1/(X*J) = %.3f 1/s (J = %g kg m^2), "
        "Lyapunov-guaranteed rate Omega/(2 X^2 J) = %.3f 1/s\n",
        o.X, lmi_feasible(o.X, o.xi, o.omega) ? "feasible" : "INFEASIBLE", observer_rate(o.X, o.J),
        o.J, observer_guaranteed_rate(o.X, o.J, o.omega));
  }
}

}  // namespace

void register_lmi(CLI::App& app) {
  auto opts = std::make_shared<LmiOptions>();
  CLI::App* cmd = app.add_subcommand("lmi", "feasible range of the observer gain X (Eq. 18)");
  cmd->add_option("--xi", opts->xi, "bound xi on |dJ/dt|")->check(CLI::NonNegativeNumber);
  cmd->add_option("--omega", opts->omega, "Omega of Eq. 18")->check(CLI::PositiveNumber);
  cmd->add_option("--X", opts->X, "a gain to check and to report the observer rate of");
  cmd->add_option("--J", opts->J, "load inertia for the rates, kg m^2")->check(CLI::PositiveNumber);
  cmd->callback([opts] { lmi_command(*opts); });
}

}  // namespace vsa::cli
