// The run driver shared by every case: time step, output folder, energy.csv, progress,
// guards, summary.json and the audit printed at the end.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>

#include <unistd.h>

#include <spdlog/spdlog.h>

#include "cascade_commit.hpp"
#include "cascade_version.hpp"
#include "core/ledger/bookkeeping.hpp"
#include "cases/case.hpp"
#include "cases/report.hpp"
#include "core/io/checkpoint.hpp"
#include "core/io/lammps_data.hpp"
#include "core/io/output.hpp"
#include "core/io/profiles.hpp"
#include "core/io/vtk_output.hpp"
#include "core/ledger/ledger_channels.hpp"
#include "core/ledger/two_phase_budget.hpp"

namespace cascade {

namespace {

// The bins of the profiles: the scene's domain where it is bounded, else the particles' extent
// at the start; bins of one largest diameter.
SpatialBins profile_bins(const Scene& scene) {
    const Particles& p = scene.particles;
    Vec3 low = Vec3::Constant(HUGE_VAL), high = Vec3::Constant(-HUGE_VAL);
    double d = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        low = low.cwiseMin(p.position[i] - Vec3::Constant(p.radius[i]));
        high = high.cwiseMax(p.position[i] + Vec3::Constant(p.radius[i]));
        d = std::max(d, 2 * p.radius[i]);
    }
    for (int k = 0; k < 3; ++k) {
        if (std::isfinite(scene.domain_low[k])) low[k] = scene.domain_low[k];
        if (std::isfinite(scene.domain_high[k])) high[k] = scene.domain_high[k];
    }
    return SpatialBins::covering(low, high, d);
}

// A copy of `j` for the terminal: arrays of more than 8 entries become "[N values]".
nlohmann::json abbreviated(const nlohmann::json& j) {
    if (j.is_array() && j.size() > 8) return "[" + std::to_string(j.size()) + " values]";
    if (!j.is_structured()) return j;
    nlohmann::json out = j.is_array() ? nlohmann::json::array() : nlohmann::json::object();
    for (auto it = j.begin(); it != j.end(); ++it) {
        if (j.is_array())
            out.push_back(abbreviated(*it));
        else
            out[it.key()] = abbreviated(it.value());
    }
    return out;
}

nlohmann::json channels_json(const LedgerSnapshot& s) {
    nlohmann::json e = nlohmann::json::object();
    for (const auto& [name, value] : s.channels) e[name] = to_json_number(value);
    return e;
}

// SIGINT and SIGTERM ask the run to write a checkpoint and stop after the current step.
volatile std::sig_atomic_t stop_signal = 0;
extern "C" void request_stop(int signal) { stop_signal = signal; }

struct SignalGuard {
    SignalGuard() {
        stop_signal = 0;
        previous_int = std::signal(SIGINT, request_stop);
        previous_term = std::signal(SIGTERM, request_stop);
    }
    ~SignalGuard() {
        std::signal(SIGINT, previous_int);
        std::signal(SIGTERM, previous_term);
    }
    void (*previous_int)(int);
    void (*previous_term)(int);
};

}  // namespace

// Whether --out can hold the run, checked before anything runs and without writing: an
// existing folder must be empty (or --overwrite given) and writable; a new one needs its
// nearest existing ancestor to be a writable folder.
void prepare_output_folder(const CommonOptions& o) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::exists(o.out, ec)) {
        if (!fs::is_directory(o.out, ec))
            throw InputError("--out " + o.out + " exists and is not a folder: give a new folder");
        if (!fs::is_empty(o.out, ec) && !o.overwrite)
            throw InputError("--out " + o.out +
                             " is not empty: give a new folder or add --overwrite");
        if (::access(o.out.c_str(), W_OK | X_OK) != 0)
            throw InputError("--out " + o.out + " is not writable: give a folder you may write to");
        return;
    }
    fs::path ancestor = fs::absolute(fs::path(o.out), ec).parent_path();
    while (!ancestor.empty() && !fs::exists(ancestor, ec) && ancestor != ancestor.parent_path())
        ancestor = ancestor.parent_path();
    if (!fs::is_directory(ancestor, ec))
        throw InputError("--out " + o.out + " cannot be created: " + ancestor.string() +
                         " is a file, not a folder; give a path through folders");
    if (::access(ancestor.c_str(), W_OK | X_OK) != 0)
        throw InputError("--out " + o.out + " cannot be created: " + ancestor.string() +
                         " is not writable; give a folder you may write to");
}

namespace {

// The largest run accepted, in time steps. Its step count is exact in a double and, at the
// fastest single-sphere rate (about 1e7 steps/s), more than a day of computing: a larger count
// is a mistyped --t-end or --dt, not a run.
constexpr double max_steps = 1e12;

void require_step_count(const char* option, double interval, double dt) {
    const double steps = interval / dt;
    if (!(steps <= max_steps)) {
        char msg[300];
        std::snprintf(msg, sizeof msg,
                      "--%s = %g s is %.3g steps of dt = %g s, more than the %.0e a run may take: give a "
                      "shorter --%s or a larger --dt",
                      option, interval, steps, dt, max_steps, option);
        throw InputError(msg);
    }
}

}  // namespace

// The scene a case's options describe, with dt, t_end and the output interval settled (the
// default dt rule, the stability limit and its refusal): shared by `run` and `export`.
// Throws InputError.
PreparedScene prepare_scene(Case& c, CommonOptions& o) {
    PreparedScene prepared;
    Scene& scene = prepared.scene;
    TimeStepEstimate& estimate = prepared.estimate;
    c.validate(o);
    scene = c.build(o);
    if (scene.particles.size() == 0) throw InputError("the case has no particles");
    prepared.wall_youngs_modulus = scene.wall_youngs();
    prepared.wall_effective_modulus = law::effective_modulus(scene.material.youngs_modulus, scene.material.poisson_ratio,
                                                             scene.wall_youngs(), scene.wall_poisson());
    estimate = estimate_time_step(scene.particles, scene.material, prepared.wall_effective_modulus,
                                  c.expected_impact_speed(scene));
    if (o.dt == 0) o.dt = estimate.recommended;
    if (o.dt > estimate.stability_limit && !o.allow_unstable_dt) {
        char msg[400];
        std::snprintf(msg, sizeof msg,
                      "--dt = %g s is above the stability limit %g s (Hertz contact time %g s "
                      "at %g m/s, Rayleigh time %g s): give a smaller --dt, or add "
                      "--allow-unstable-dt",
                      o.dt, estimate.stability_limit, estimate.hertz_contact_time,
                      estimate.impact_speed, estimate.rayleigh_time);
        throw InputError(msg);
    }
    if (scene.gas && scene.gas->substeps == 0)
        scene.gas->substeps = std::max(1, static_cast<int>(std::floor(scene.gas->target_dt / o.dt + 1e-9)));
    if (o.t_end == 0) o.t_end = c.default_t_end(scene, estimate);
    require_step_count("t-end", o.t_end, o.dt);
    require_step_count("output-interval", o.output_interval, o.dt);
    require_step_count("snapshot-interval", o.snapshot_interval, o.dt);
    require_step_count("profile-interval", o.profile_interval, o.dt);
    require_step_count("checkpoint-interval", o.checkpoint_interval, o.dt);
    if (o.output_interval == 0) o.output_interval = o.t_end / 200;
    if (o.output_interval < o.dt) o.output_interval = o.dt;
    return prepared;
}

namespace {

// Closure tolerance: round-off of the long-double ledger and the double kicks (ledger identity of
// core/README.md, energy ledger); anything above it is a bookkeeping error.
constexpr double closure_tolerance_rel = 1e-11;

// Integration error of the normal springs of the live contacts, relative to the ledger scale.
double physical_rel(const LedgerSnapshot& a) {
    return a.scale > 0 ? static_cast<double>(std::fabs(a.elastic_normal_booked - a.hertz_potential) / a.scale) : 0.0;
}

// Steps between two events of an interval [s]; 0 for an interval of 0 (the event never happens).
std::uint64_t steps_per(double interval, double dt) {
    return interval > 0 ? std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(interval / dt))) : 0;
}

// One run of a case, in the stages a reader follows: the outputs are set up (fresh, or from a
// checkpoint), the time-step loop runs with its observers (output rows, snapshots, profiles,
// checkpoints, planned stops, signals, progress), then the final state, summary.json and the
// audit on the console. Every file the run writes is named here.
class CaseRun {
public:
    CaseRun(Case& c, CommonOptions& o, PreparedScene prepared, std::chrono::steady_clock::time_point wall_start)
        : c_(c), o_(o), estimate_(prepared.estimate), wall_start_(wall_start),
          n_(prepared.scene.particles.size()), settings_(settings_for(c, o, prepared.scene)),
          sim_(std::move(prepared.scene), settings_), out_(o.out) {}

    // The outputs of a new run, or those of the interrupted run being resumed. Returns 0, or the
    // exit status of a checkpoint that cannot be resumed.
    int set_up_outputs();
    void loop();
    // The final state, summary.json and the report; returns the exit status.
    int finish();

private:
    static SimulationSettings settings_for(const Case& c, const CommonOptions& o, const Scene& scene) {
        SimulationSettings settings;
        settings.dt = o.dt;
        settings.alarm_tolerance = o.alarm_tolerance;
        settings.max_overlap_fraction = o.max_overlap_fraction;
        settings.max_integration_error = o.max_integration_error;
        // snapshots and profiles carry it
        settings.attribute_dissipation = o.snapshot_interval > 0 || o.profile_interval > 0 || c.attributes_dissipation();
        if (o.profile_interval > 0) settings.dissipation_bins = profile_bins(scene);
        return settings;
    }
    std::string path(const std::string& file) const { return (out_ / file).string(); }
    void write_row();
    void write_row_files();  // the row of s_ in energy.csv (and gas.csv), and in the outcome
    void write_profiles();
    void write_snapshot();
    // `reuse`: a previous checkpoint's state buffer, to serialise into without allocating
    CheckpointFile make_checkpoint(std::vector<unsigned char> reuse = {});
    void report_progress(std::chrono::steady_clock::time_point now);
    nlohmann::json summary(double wall_time) const;
    void print_audit(const nlohmann::json& summary, double wall_time) const;

    Case& c_;
    CommonOptions& o_;
    const TimeStepEstimate estimate_;
    const std::chrono::steady_clock::time_point wall_start_;
    const std::size_t n_;
    const SimulationSettings settings_;
    Simulation sim_;
    const std::filesystem::path out_;

    // outputs
    std::unique_ptr<EnergyCsv> csv_;
    std::unique_ptr<GasCsv> gas_csv_;  // coupled runs
    std::unique_ptr<ProfileFiles> profiles_;
    std::vector<std::pair<double, std::string>> snapshots_;  // (time, file) listed in particles.pvd
    LedgerSnapshot s_;                                         // the audit of the last row
    double max_residual_rel_ = 0, max_physical_rel_ = 0;
    std::optional<std::uint64_t> resumed_at_;
    std::vector<std::string> case_files_;  // the case's own files (Case::write_files)

    // the loop's outcome
    std::optional<Failure> failure_;
    std::optional<CheckpointFile> last_good_;  // the state at the last row, written if the run fails
    int interrupted_ = 0;
    bool planned_stop_ = false, finished_early_ = false;
    std::uint64_t first_step_ = 0, total_steps_ = 0;
    std::chrono::steady_clock::time_point loop_start_, loop_end_, last_progress_;
};

int CaseRun::set_up_outputs() {
    if (!o_.resume_from.empty()) {
        try {
            const CheckpointFile f = read_checkpoint(path("checkpoint.bin"));
            sim_.read_state(f.simulation);
            c_.restore_observation_state(nlohmann::json::parse(f.case_state));
            const nlohmann::json driver = nlohmann::json::parse(f.driver);
            csv_ = std::make_unique<EnergyCsv>(path("energy.csv"), driver.at("csv_bytes").get<std::uintmax_t>());
            max_residual_rel_ = driver.at("max_residual_rel");
            max_physical_rel_ = driver.at("max_physical_residual_rel");
            snapshots_ = driver.at("snapshots").get<std::vector<std::pair<double, std::string>>>();
            if (o_.profile_interval > 0)
                profiles_ = std::make_unique<ProfileFiles>(o_.out, *settings_.dissipation_bins, driver.at("profiles"));
            if (sim_.gas()) gas_csv_ = std::make_unique<GasCsv>(path("gas.csv"), driver.at("gas_csv"));
            resumed_at_ = sim_.steps();
        } catch (const std::exception& e) {
            std::cerr << "cascade: error: cannot resume from " << o_.resume_from << ": " << e.what() << '\n';
            return 2;
        }
        s_ = sim_.audit();
        return 0;
    }
    csv_ = std::make_unique<EnergyCsv>(path("energy.csv"));
    if (sim_.gas()) gas_csv_ = std::make_unique<GasCsv>(path("gas.csv"));
    s_ = sim_.audit();
    write_row_files();
    max_residual_rel_ = static_cast<double>(s_.residual_rel);
    if (o_.snapshot_interval > 0) write_snapshot();
    if (o_.profile_interval > 0) {
        profiles_ = std::make_unique<ProfileFiles>(o_.out, *settings_.dissipation_bins);
        write_profiles();
    }
    return 0;
}

void CaseRun::write_row_files() {
    csv_->write(sim_.time(), sim_.steps(), s_);
    if (gas_csv_) gas_csv_->write(sim_.time(), sim_.steps(), *sim_.gas(), s_, centre_height_quantile(sim_.particles(), 0.99));
    if (o_.outcome) {
        o_.outcome->row_times.push_back(sim_.time());
        o_.outcome->rows.push_back(s_);
    }
}

void CaseRun::write_row() {
    s_ = sim_.audit();
    write_row_files();
    max_residual_rel_ = std::max(max_residual_rel_, static_cast<double>(s_.residual_rel));
    max_physical_rel_ = std::max(max_physical_rel_, physical_rel(s_));
}

void CaseRun::write_profiles() {
    profiles_->write(sim_.time(), sim_.particles(), coordination_numbers(sim_.particles().size(), sim_.contacts()),
                     *sim_.dissipation_attribution());
}

// snapshots/particles_STEP.vtp listed in particles.pvd, and in coupled runs the gas field beside
// it, snapshots/gas_STEP.vti listed in gas.pvd
void CaseRun::write_snapshot() {
    namespace fs = std::filesystem;
    char name[64];
    std::snprintf(name, sizeof name, "snapshots/particles_%09llu.vtp", static_cast<unsigned long long>(sim_.steps()));
    fs::create_directories(out_ / "snapshots");
    write_vtp(path(name), sim_.particles(), coordination_numbers(sim_.particles().size(), sim_.contacts()),
              sim_.dissipation_attribution());
    snapshots_.emplace_back(sim_.time(), name);
    write_pvd(path("particles.pvd"), snapshots_);
    if (const GasPhase* gas = sim_.gas()) {
        std::vector<std::pair<double, std::string>> fields;
        for (const auto& [time, file] : snapshots_) {
            std::string field = file;
            field.replace(field.find("particles_"), 10, "gas_");
            field.replace(field.size() - 4, 4, ".vti");
            fields.emplace_back(time, field);
        }
        write_vti(path(fields.back().second), gas->state());
        write_pvd(path("gas.pvd"), fields);
    }
}

CheckpointFile CaseRun::make_checkpoint(std::vector<unsigned char> reuse) {
    CheckpointFile f;
    f.case_name = c_.name();
    f.arguments = o_.arguments;
    f.simulation = sim_.write_state(std::move(reuse));
    f.driver = nlohmann::json{{"csv_bytes", csv_->bytes()},
                              {"max_residual_rel", max_residual_rel_},
                              {"max_physical_residual_rel", max_physical_rel_},
                              {"snapshots", snapshots_},
                              {"profiles", profiles_ ? profiles_->state() : nlohmann::json()},
                              {"gas_csv", gas_csv_ ? gas_csv_->state() : nlohmann::json()}}
                   .dump();
    f.case_state = c_.observation_state().dump();
    return f;
}

void CaseRun::report_progress(std::chrono::steady_clock::time_point now) {
    last_progress_ = now;
    const double elapsed = std::chrono::duration<double>(now - loop_start_).count();
    const double rate = static_cast<double>(sim_.steps() - first_step_) / elapsed;
    const LedgerSnapshot live = sim_.audit();
    spdlog::info("t = {:.4g} / {:.4g} s ({:.0f}%), {:.3g} steps/s, ETA {:.0f} s, "
                 "contacts {}, residual_rel {:.2e}",
                 sim_.time(), o_.t_end, 100.0 * sim_.time() / o_.t_end, rate,
                 static_cast<double>(total_steps_ - sim_.steps()) / rate,
                 sim_.last_evaluation().live_contacts[0] + sim_.last_evaluation().live_contacts[1],
                 static_cast<double>(live.residual_rel));
}

void CaseRun::loop() {
    const std::string checkpoint_path = path("checkpoint.bin");
    total_steps_ = static_cast<std::uint64_t>(std::ceil(o_.t_end / o_.dt - 1e-9));
    const std::uint64_t output_every = std::max<std::uint64_t>(1, steps_per(o_.output_interval, o_.dt));
    const std::uint64_t snapshot_every = steps_per(o_.snapshot_interval, o_.dt);
    const std::uint64_t profile_every = steps_per(o_.profile_interval, o_.dt);
    const std::uint64_t checkpoint_every = steps_per(o_.checkpoint_interval, o_.dt);
    if constexpr (!ledger_bookkeeping)  // said even with --quiet: such a run must not pass for an audited one
        spdlog::warn("benchmark build (CASCADE_LEDGER_NOOP): the energy bookkeeping is compiled out; this run "
                     "keeps no audit");
    if (!o_.quiet)
        spdlog::info("{}: {} particles, dt = {:.4g} s (default rule {:.4g} s, stability limit {:.4g} s), "
                     "t_end = {:.4g} s, {} steps{}",
                     c_.name(), n_, o_.dt, estimate_.recommended, estimate_.stability_limit, o_.t_end, total_steps_,
                     resumed_at_ ? ", resumed at step " + std::to_string(*resumed_at_) : std::string());
    last_good_ = make_checkpoint();
    SignalGuard signals;
    last_progress_ = loop_start_ = std::chrono::steady_clock::now();
    first_step_ = sim_.steps();
    while (sim_.steps() < total_steps_) {
        sim_.step();
        c_.observe(sim_);
        failure_ = sim_.check();
        const bool done = c_.done(sim_);
        const bool last = done || sim_.steps() == total_steps_;
        const bool row = failure_ || last || sim_.steps() % output_every == 0;
        if (row) write_row();
        if (snapshot_every > 0 && (sim_.steps() % snapshot_every == 0 || last)) write_snapshot();
        if (profile_every > 0 && (sim_.steps() % profile_every == 0 || last)) write_profiles();
        // after every file of this step, so that a resume from it neither loses nor repeats a row
        // (not at the last step: no failure can follow it, so the state would never be used)
        if (row && !failure_ && !last) last_good_ = make_checkpoint(std::move(last_good_->simulation));
        if (failure_) break;
        if (done) {
            finished_early_ = true;
            break;
        }
        if (checkpoint_every > 0 && sim_.steps() % checkpoint_every == 0)
            write_checkpoint(checkpoint_path, make_checkpoint());
        if (o_.stop_after_steps > 0 && sim_.steps() == o_.stop_after_steps) {
            planned_stop_ = true;
            s_ = sim_.audit();
            write_checkpoint(checkpoint_path, make_checkpoint());
            break;
        }
        if (stop_signal != 0) {
            interrupted_ = stop_signal;
            s_ = sim_.audit();
            write_checkpoint(checkpoint_path, make_checkpoint());
            break;
        }
        const auto now = std::chrono::steady_clock::now();
        if (!o_.quiet && o_.progress_interval > 0 &&
            std::chrono::duration<double>(now - last_progress_).count() > o_.progress_interval)
            report_progress(now);
    }
    loop_end_ = std::chrono::steady_clock::now();  // before the final state file: not part of the loop
    if (failure_ && last_good_) write_checkpoint(checkpoint_path, *last_good_);
}

int CaseRun::finish() {
    write_lammps_data(path("state.data"), sim_.particles(),
                      "Cascade " + c_.name() + " at t = " + std::to_string(sim_.time()) + " s, step " +
                          std::to_string(sim_.steps()),
                      sim_.scene().domain_low, sim_.scene().domain_high);
    try {
        case_files_ = c_.write_files(sim_, o_.out);
    } catch (const std::exception& e) {
        std::cerr << "cascade: error: the case's files in " << o_.out << " could not be written: " << e.what() << '\n';
        if (!failure_) failure_ = Failure{"output failed", e.what(), sim_.steps(), sim_.time()};
    }
    const double wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
    const nlohmann::json summary = this->summary(wall_time);
    write_json_atomically(path("summary.json"), summary);
    if (o_.outcome) o_.outcome->summary = summary;
    if (o_.report) {
        try {
            const std::string page = write_report(o_.out);
            if (!o_.quiet) std::printf("report: %s\n", page.c_str());
        } catch (const std::exception& e) {
            std::cerr << "cascade: the report page was not written: " << e.what() << '\n';
        }
    }
    if (failure_) {
        std::cerr << "cascade: run failed at step " << failure_->step << " (t = " << failure_->time
                  << " s): " << failure_->what << ": " << failure_->detail;
        if (last_good_) std::cerr << "; the last good state is in " << path("checkpoint.bin");
        std::cerr << '\n';
        return 3;
    }
    if (interrupted_) {
        std::cerr << "cascade: interrupted by signal " << interrupted_ << " at step " << sim_.steps()
                  << "; checkpoint " << path("checkpoint.bin") << "; continue with: cascade run --resume " << o_.out
                  << '\n';
        return 128 + interrupted_;
    }
    if (!o_.quiet) print_audit(summary, wall_time);
    return 0;
}

// summary.json: one key a line, so it is long (about 80 lines); the keys are the contract's
// (cases/INTERFACE.md).
nlohmann::json CaseRun::summary(double wall_time) const {
    const double loop_time = std::chrono::duration<double>(loop_end_ - loop_start_).count();
    nlohmann::json summary;
    summary["case"] = c_.name();
    summary["version"] = version_string;
    std::string command = "cascade run";
    for (const std::string& a : o_.arguments) command += " " + a;
    summary["provenance"] = {{"version", version_string},
                             {"commit", source_commit},
                             {"command_line", command + " --out " + o_.out},
                             {"meaning", "the program's version, the source tree's commit when it was built "
                                         "(-modified: with uncommitted changes), and the run's command line with "
                                         "--config inlined"}};
    // every option by its long name: the shared ones, the case's, then the values the case derived
    summary["parameters"] = nlohmann::json::object();
    add_parameters(summary["parameters"], o_);
    c_.add_parameters(summary["parameters"]);
    summary["parameters"].update(c_.effective_parameters());
    summary["parameters"]["dt"] = o_.dt;
    summary["parameters"]["t-end"] = o_.t_end;
    summary["parameters"]["output-interval"] = o_.output_interval;
    summary["dt"] = o_.dt;
    summary["time_step"] = {{"default_dt", estimate_.recommended},
                            {"stability_limit", estimate_.stability_limit},
                            {"hertz_contact_time", estimate_.hertz_contact_time},
                            {"rayleigh_time", estimate_.rayleigh_time},
                            {"expected_impact_speed", estimate_.impact_speed},
                            {"rule", "min(t_c/50, 0.2 T_R); limit min(Verlet/2, T_R)"}};
    summary["steps"] = sim_.steps();
    summary["t_end"] = sim_.time();
    summary["particles"] = n_;
    summary["wall_time_s"] = wall_time;
    summary["loop_time_s"] = loop_time;  // the time-step loop alone: no set-up, no final output
    summary["particle_steps_per_s"] =
        loop_time > 0 ? static_cast<double>(n_) * static_cast<double>(sim_.steps() - first_step_) / loop_time : 0.0;
    if (resumed_at_) summary["resumed_at_step"] = *resumed_at_;
    summary["neighbour_list_builds"] = sim_.neighbour_search().builds();
    summary["neighbour_list"] = {{"builds", sim_.neighbour_search().builds()},
                                 {"skin_m", sim_.neighbour_search().skin()},
                                 {"candidate_pairs", sim_.contacts().candidates[particle_particle].size()},
                                 {"candidate_wall_pairs", sim_.contacts().candidates[particle_wall].size()},
                                 {"contact_kernel", sim_.force_stage().vectorised() ? "avx2" : "scalar"}};
    summary["energy"] = channels_json(s_);
    if constexpr (!ledger_bookkeeping) summary["ledger"] = "compiled out (benchmark build CASCADE_LEDGER_NOOP): no audit";
    summary["audit"] = {
        {"residual_J", to_json_number(s_.residual)},
        {"residual_rel", to_json_number(s_.residual_rel)},
        {"max_residual_rel", max_residual_rel_},
        {"tolerance_rel", closure_tolerance_rel},
        {"closed", max_residual_rel_ <= closure_tolerance_rel},
        {"scale_J", to_json_number(s_.scale)},
        {"physical_residual_J", to_json_number(s_.elastic_normal_booked - s_.hertz_potential)},
        {"physical_residual_rel", physical_rel(s_)},
        {"max_physical_residual_rel", max_physical_rel_},
        {"gravity_potential_residual_J", to_json_number(s_.gravity_potential_residual)},
        {"gravity_potential_residual_expected_J", to_json_number(s_.gravity_potential_residual_expected)},
        {"work_in_J", to_json_number(s_.work_in)},
        {"stock_change_J", to_json_number(s_.stock_change)},
        {"dissipation_total_J", to_json_number(s_.dissipated)},
        {"numerical_total_J", to_json_number(s_.numerical)},
        {"worst_dissipation_decrease_rel", sim_.worst_alarm_ratio()},
        {"alarm_tolerance_rel", o_.alarm_tolerance}};
    if (const GasPhase* gas = sim_.gas()) {
        summary["gas_energy"] =
            gas->energy_json(s_.value(channel_name("work_drag")), s_.value(channel_name("work_pressure_gradient")));
        summary["two_phase_energy"] = to_json(two_phase_budget(gas->energy(), s_));
        summary["gas_momentum"] = gas->momentum_json();
        const GasGrid& g = gas->state().grid;
        summary["gas"] = {{"cells", {g.n[0], g.n[1], g.n[2]}},
                          {"cell_size_m", {g.h[0], g.h[1], g.h[2]}},
                          {"gas_dt", gas->gas_dt()},
                          {"substeps", gas->substeps()},
                          {"gas_steps", gas->gas_steps()},
                          {"max_continuity_residual_per_s", gas->state().worst_divergence},
                          {"max_courant_number", gas->state().worst_courant},
                          {"impulse_to_walls_Ns", {gas->state().impulse_to_walls.x(), gas->state().impulse_to_walls.y(),
                                                   gas->state().impulse_to_walls.z()}},
                          {"scheme", "model A, staggered grid, AB2 predictor, projection on eps*u (LDLT), "
                                     "cloud-in-cell porosity and coupling"}};
    }
    summary["results"] = c_.results(sim_);
    summary["status"] = failure_       ? "failed"
                        : interrupted_ ? "interrupted (signal " + std::to_string(interrupted_) +
                                            "): resume with cascade run --resume " + o_.out
                        : planned_stop_ ? "stopped after " + std::to_string(sim_.steps()) +
                                             " steps (--stop-after-steps): resume with cascade run --resume " + o_.out
                        : finished_early_ ? "completed (case criterion)"
                                         : "completed";
    if (failure_)
        summary["failure"] = {{"what", failure_->what}, {"detail", failure_->detail},
                              {"step", failure_->step}, {"time", failure_->time}};
    return summary;
}

void CaseRun::print_audit(const nlohmann::json& summary, double wall_time) const {
    std::printf("%s: %llu steps of %.4g s to t = %.6g s, %zu particles, %.3g s wall, %.3g particle-steps/s\n",
                c_.name().c_str(), static_cast<unsigned long long>(sim_.steps()), o_.dt, sim_.time(), n_,
                wall_time, summary["particle_steps_per_s"].get<double>());
    std::printf("energy audit [J]            (time level: full step t = %.6g s)\n", sim_.time());
    for (const auto& [name, value] : s_.channels)
        if (name.size() < 3 || (name.compare(name.size() - 3, 3, "_pp") != 0 &&
                                name.compare(name.size() - 3, 3, "_pw") != 0))
            std::printf("  %-34s % .10Le\n", name.c_str(), value);
    std::printf("  closure residual %.3Le J, residual_rel %.3Le (max over run %.3e, tolerance %.0e): %s\n",
                s_.residual, s_.residual_rel, max_residual_rel_, closure_tolerance_rel,
                max_residual_rel_ <= closure_tolerance_rel ? "closed" : "NOT CLOSED");
    std::printf("  dissipated %.10Le J = work in %.10Le J - kinetic and elastic energy gained %.10Le J"
                " - integration error in the numerical channels %.3Le J\n",
                s_.dissipated, s_.work_in, s_.stock_change, s_.numerical);
    std::printf("  physical residual (booked normal stock - Hertz potential of live contacts): %.3e of the scale, max over run %.3e\n",
                physical_rel(s_), max_physical_rel_);
    std::printf("  work_gravity + delta potential_gravity = %.3Le J (kick-drift-kick boundary term; closed form "
                "sum g.(F_end - F_start) dt^2/8 = %.3Le J)\n",
                s_.gravity_potential_residual, s_.gravity_potential_residual_expected);
    if (summary.contains("gas_energy")) {
        const auto& ge = summary["gas_energy"];
        const auto& both = summary["two_phase_energy"];
        std::printf("gas ledger [J]: pumping %.6e, drag on the gas %.6e (work on the particles %.6e, slip dissipation "
                    "%.6e), viscous %.6e, kinetic %.6e; closure residual %.3e, max over run %.2e of the scale (%s)\n",
                    ge["pumping_J"].get<double>(), ge["drag_power_J"].get<double>(),
                    ge["work_on_particles_drag_J"].get<double>(), ge["slip_dissipation_J"].get<double>(),
                    ge["viscous_dissipation_J"].get<double>(), ge["kinetic_J"].get<double>(),
                    ge["residual_J"].get<double>(), ge["max_residual_rel"].get<double>(),
                    ge["closed"].get<bool>() ? "closed" : "NOT CLOSED");
        std::printf("  numerical (the discretisation's; zero in the continuum): advection %.3e, pressure %.3e, "
                    "pressure-gradient force %.3e\n",
                    ge["numerical_advection_J"].get<double>(), ge["numerical_pressure_J"].get<double>(),
                    ge["numerical_pressure_gradient_force_J"].get<double>());
        std::printf("two-phase budget [J]: supplied %.6e = gas kinetic change %.3e + particle stocks %.3e + viscous "
                    "%.3e + slip %.3e + particle dissipation %.3e + numerical %.3e; residual %.3e (%.2e of the scale)\n",
                    both["supplied_J"].get<double>(), both["kinetic_change_gas_J"].get<double>(),
                    both["stock_change_particles_J"].get<double>(), both["viscous_dissipation_J"].get<double>(),
                    both["slip_dissipation_J"].get<double>(), both["dissipated_particles_J"].get<double>(),
                    both["numerical_particles_J"].get<double>() - both["numerical_advection_J"].get<double>() -
                        both["numerical_pressure_J"].get<double>() -
                        both["numerical_pressure_gradient_force_J"].get<double>(),
                    both["residual_J"].get<double>(), both["residual_rel"].get<double>());
    }
    std::printf("results (arrays abbreviated; all in summary.json): %s\n", abbreviated(summary["results"]).dump().c_str());
    std::string files = o_.out + "/energy.csv, " + o_.out + "/summary.json";
    if (o_.profile_interval > 0) files += ", " + o_.out + "/profiles.csv, " + o_.out + "/dissipation_field.csv";
    for (const std::string& name : case_files_) files += ", " + o_.out + "/" + name;
    std::printf("files: %s\n", files.c_str());
}

}  // namespace

int run_case(Case& c, CommonOptions& o) {
    const auto wall_start = std::chrono::steady_clock::now();
    std::optional<PreparedScene> prepared;
    try {
        validate_common_options(o);
        if (o.resume_from.empty()) prepare_output_folder(o);
        prepared = prepare_scene(c, o);
    } catch (const InputError& e) {
        std::cerr << "cascade: error: " << e.what() << '\n';
        return 2;
    }
    if (o.dry_run) {
        std::printf("dry run: %s, %zu particles, %zu walls, dt = %.6g s (default %.6g s, stability limit %.6g s), "
                    "t_end = %.6g s, %.0f steps; nothing written\n",
                    c.name().c_str(), prepared->scene.particles.size(), prepared->scene.walls.size(), o.dt,
                    prepared->estimate.recommended, prepared->estimate.stability_limit, o.t_end,
                    std::ceil(o.t_end / o.dt - 1e-9));
        return 0;
    }
    if (std::error_code ec; !std::filesystem::create_directories(o.out, ec) && ec) {
        std::cerr << "cascade: error: --out " << o.out << " cannot be created: " << ec.message() << '\n';
        return 2;
    }
    CaseRun run(c, o, std::move(*prepared), wall_start);
    if (const int status = run.set_up_outputs(); status != 0) return status;
    run.loop();
    return run.finish();
}

}  // namespace cascade
