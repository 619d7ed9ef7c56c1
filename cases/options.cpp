#include <cmath>
#include <sstream>

#include "cases/case.hpp"

namespace cascade {

namespace {
std::string number(double v) {
    std::ostringstream s;
    s.precision(10);
    s << v;
    return s.str();
}
}  // namespace

void require_range(const std::string& option, double value, double low, double high,
                   bool low_open, bool high_open, const std::string& unit,
                   const std::string& fix) {
    const bool ok = std::isfinite(value) && (low_open ? value > low : value >= low) &&
                    (high_open ? value < high : value <= high);
    if (ok) return;
    std::ostringstream s;
    s << "--" << option << " = " << number(value) << (unit.empty() ? "" : " ") << unit
      << " is outside " << (low_open ? '(' : '[') << number(low) << ", " << number(high)
      << (high_open ? ')' : ']') << ": " << fix;
    throw InputError(s.str());
}

void require_positive(const std::string& option, double value, const std::string& unit) {
    require_range(option, value, 0, HUGE_VAL, true, true, unit, "give a positive value");
}

void require_non_negative(const std::string& option, double value, const std::string& unit) {
    require_range(option, value, 0, HUGE_VAL, false, true, unit, "give zero or a positive value");
}

void add_common_options(CLI::App& app, CommonOptions& o) {
    app.add_option("--out", o.out, "output folder (created; must be empty unless --overwrite)")
        ->required();
    app.add_flag("--overwrite", o.overwrite, "allow writing into a non-empty --out folder");
    app.add_flag("--dry-run", o.dry_run,
                 "check the options and build the initial state, print what the run would be, write nothing");
    app.add_option("--dt", o.dt, "time step [s]; 0: from the Hertz contact time and the Rayleigh time")
        ->capture_default_str();
    app.add_option("--t-end", o.t_end, "simulated end time [s]; 0: the case's default")
        ->capture_default_str();
    app.add_option("--seed", o.seed, "random seed (same seed, same binary: identical output)")
        ->check(CLI::Validator(
            [](const std::string& text) {
                return !text.empty() && text.find_first_not_of("0123456789") == std::string::npos
                           ? std::string()
                           : "--seed = " + text + " is not a whole number >= 0: give e.g. 12345";
            },
            "N >= 0"))
        ->capture_default_str();
    app.add_option("--checkpoint-interval", o.checkpoint_interval,
                   "write DIR/checkpoint.bin every this much simulated time [s] (0: only on SIGINT/SIGTERM "
                   "and at a failure); resume with 'cascade run --resume DIR'")
        ->capture_default_str();
    app.add_option("--stop-after-steps", o.stop_after_steps,
                   "a planned interruption: write DIR/checkpoint.bin and stop after this many steps (0: never); "
                   "continue with 'cascade run --resume DIR'")
        ->capture_default_str();
    app.add_option("--snapshot-interval", o.snapshot_interval,
                   "write a ParaView snapshot DIR/snapshots/particles_STEP.vtp every this much simulated time [s], "
                   "listed in DIR/particles.pvd (0: none)")
        ->capture_default_str();
    app.add_option("--profile-interval", o.profile_interval,
                   "write height profiles (DIR/profiles.csv: packing fraction, coordination, dissipation rate "
                   "[W/m^3]) and the x-z dissipation field at the contact points (DIR/dissipation_field.csv) "
                   "every this much simulated time [s], in bins of one diameter (0: none)")
        ->capture_default_str();
    app.add_option("--output-interval", o.output_interval,
                   "simulated time between rows of energy.csv [s]; 0: t_end/200")
        ->capture_default_str();
    app.add_flag("--allow-unstable-dt", o.allow_unstable_dt,
                 "accept a --dt above the stability limit");
    app.add_option("--alarm-tolerance", o.alarm_tolerance,
                   "energy alarm: largest per-step decrease of a dissipation channel, relative "
                   "to the ledger scale")
        ->capture_default_str();
    app.add_option("--max-overlap-fraction", o.max_overlap_fraction,
                   "stop the run when an overlap exceeds this fraction of the smaller radius")
        ->capture_default_str();
    app.add_option("--max-integration-error", o.max_integration_error,
                   "stop the run when the integrator's energy error in the normal contacts (booked "
                   "stock minus Hertz potential of the live contacts, plus what finished contacts "
                   "still held) exceeds this fraction of the ledger scale")
        ->capture_default_str();
    app.add_option("--progress-interval", o.progress_interval,
                   "wall-clock seconds between progress lines on stderr")
        ->capture_default_str();
    app.add_flag("--quiet", o.quiet, "no progress lines and no audit on stdout");
    Material& m = o.material;
    app.add_option("--diameter", o.diameter, "particle diameter [m]")->capture_default_str();
    app.add_option("--density", m.density, "particle density [kg/m^3]")->capture_default_str();
    app.add_option("--youngs-modulus", m.youngs_modulus, "Young's modulus E [Pa]")
        ->capture_default_str();
    app.add_option("--poisson-ratio", m.poisson_ratio, "Poisson's ratio nu [-]")
        ->capture_default_str();
    app.add_option("--sliding-friction", m.sliding_friction, "sliding friction mu_s [-]")
        ->capture_default_str();
    app.add_option("--rolling-friction", m.rolling_friction,
                   "rolling friction mu_r [m] (a length: torque = mu_r |f_en|)")
        ->capture_default_str();
    app.add_option("--normal-damping", m.normal_damping,
                   "normal damping c_n [-] (restitution exp(-pi b/sqrt(1-b^2)), b = c_n sqrt(0.9))")
        ->capture_default_str();
    app.add_option("--tangential-damping", m.tangential_damping, "tangential damping c_t [-]")
        ->capture_default_str();
}

void validate_common_options(const CommonOptions& o) {
    require_non_negative("dt", o.dt, "s");
    require_non_negative("t-end", o.t_end, "s");
    require_non_negative("output-interval", o.output_interval, "s");
    require_non_negative("checkpoint-interval", o.checkpoint_interval, "s");
    require_non_negative("snapshot-interval", o.snapshot_interval, "s");
    require_non_negative("profile-interval", o.profile_interval, "s");
    require_range("alarm-tolerance", o.alarm_tolerance, 0, 1, true, true, "",
                  "give a small positive fraction, e.g. 1e-10");
    require_range("max-overlap-fraction", o.max_overlap_fraction, 0, 1, true, false, "",
                  "give a fraction of the radius, e.g. 0.25");
    require_range("max-integration-error", o.max_integration_error, 0, 1, true, false, "",
                  "give a fraction of the ledger scale, e.g. 0.25");
    require_non_negative("progress-interval", o.progress_interval, "s");
    require_positive("diameter", o.diameter, "m");
    const Material& m = o.material;
    require_positive("density", m.density, "kg/m^3");
    require_positive("youngs-modulus", m.youngs_modulus, "Pa");
    require_range("poisson-ratio", m.poisson_ratio, -1, 0.5, true, true, "",
                  "Poisson's ratio of an isotropic solid lies in (-1, 0.5)");
    require_non_negative("sliding-friction", m.sliding_friction, "");
    require_range("rolling-friction", m.rolling_friction, 0, 0.5 * o.diameter, false, false, "m",
                  "mu_r is a length, between 0 and the particle radius");
    // b = c_n √0.9 must stay below 1 for the Table 1 damping to give a rebound.
    require_range("normal-damping", m.normal_damping, 0, 1 / std::sqrt(0.9), false, true, "",
                  "c_n sqrt(0.9) must be below 1 (c_n < 1.054) for a rebound");
    require_non_negative("tangential-damping", m.tangential_damping, "");
}

}  // namespace cascade
