// A case: a scene builder with its own options and its own results. The run driver
// (run_case.cpp) does everything the cases share: time step, output, progress, guards, audit.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/simulation.hpp"
#include "core/dem/time_step.hpp"

namespace cascade {

// Bad input: reported as one line "cascade: error: ..." with exit status 2.
struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// What a run hands back to a caller in the same process (the verification suite, the tests),
// beside its files: summary.json's content, and the ledger's snapshot at every row of energy.csv
// (of a resumed run, the rows since the resumption) with the row's time [s].
struct RunOutcome {
    nlohmann::json summary;
    std::vector<double> row_times;
    std::vector<LedgerSnapshot> rows;
};

// Options every DEM case takes (INTERFACE.md). Zero for dt, t_end or output_interval means
// "derived": the summary reports the effective value.
struct CommonOptions {
    std::string out;
    bool overwrite = false;
    bool dry_run = false;
    double dt = 0;                 // [s]
    double t_end = 0;              // [s]
    unsigned long seed = 12345;
    double output_interval = 0;    // [s]
    double checkpoint_interval = 0;  // [s] of simulated time; 0: only on a signal or failure
    double snapshot_interval = 0;    // [s] of simulated time between .vtp snapshots; 0: none
    double profile_interval = 0;     // [s] of simulated time between rows of profiles.csv; 0: none
    std::uint64_t stop_after_steps = 0;  // planned interruption (checkpoint and stop); 0: never
    // Set by the command line, not options: the folder whose checkpoint this run resumes, and
    // the arguments after `run` that started the run (stored in its checkpoints).
    std::string resume_from;
    std::vector<std::string> arguments;
    // Set by an in-process caller (run_case_in_process, cases/command_line.hpp): where the run
    // hands back its summary and rows; nullptr from the command line.
    RunOutcome* outcome = nullptr;
    bool allow_unstable_dt = false;
    double alarm_tolerance = 1e-10;
    double max_overlap_fraction = 0.25;
    double max_integration_error = 0.25;
    double progress_interval = 2;  // wall-clock seconds between progress lines
    bool quiet = false;
    double diameter = 2e-3;        // [m]
    Material material;
};

class Case {
public:
    virtual ~Case() = default;
    virtual std::string name() const = 0;
    virtual std::string description() const = 0;
    // The case's defaults for the shared options (diameter and material).
    virtual void set_defaults(CommonOptions& options) const = 0;
    virtual void add_options(CLI::App& app) = 0;
    // Build the scene; throws InputError for inconsistent options (e.g. particles that cannot fit).
    virtual Scene build(const CommonOptions& options) = 0;
    virtual double expected_impact_speed(const Scene& scene) const = 0;
    virtual double default_t_end(const Scene& scene, const TimeStepEstimate& estimate) const = 0;
    // Called after every step; may record what results() needs.
    virtual void observe(const Simulation&) {}
    // True when the case has what it came for (stops before t_end).
    virtual bool done(const Simulation&) const { return false; }
    virtual nlohmann::json results(const Simulation& simulation) const = 0;
    // Checkpoints: what observe() has recorded so far (exact: doubles round-trip through JSON),
    // and its restoration on resume, after build().
    virtual nlohmann::json observation_state() const { return nlohmann::json::object(); }
    virtual void restore_observation_state(const nlohmann::json&) {}
    // Option values the case derived while building (e.g. a box taken from a data file); they
    // replace the command-line values in summary.json's `parameters`.
    virtual nlohmann::json effective_parameters() const { return nlohmann::json::object(); }
};

std::vector<std::unique_ptr<Case>> make_cases();

// Range checks with a message that names the option, the value, the range and the fix.
void require_positive(const std::string& option, double value, const std::string& unit);
void require_non_negative(const std::string& option, double value, const std::string& unit);
void require_range(const std::string& option, double value, double low, double high,
                   bool low_open, bool high_open, const std::string& unit, const std::string& fix);

// Register the shared options on a case's command.
void add_common_options(CLI::App& app, CommonOptions& options);
void validate_common_options(const CommonOptions& options);

// Run a parsed case: returns the exit status (0 ok, 2 bad input, 3 failed during the run).
int run_case(Case& c, CommonOptions& options, const CLI::App& app);

// Refuses an --out that is a file, or a non-empty folder without --overwrite (InputError).
void prepare_output_folder(const CommonOptions& options);

// A case's scene with dt, t_end and the output interval settled in `options` (run_case.cpp).
struct PreparedScene {
    Scene scene;
    TimeStepEstimate estimate;
    double wall_youngs_modulus = 0;     // the walls' E [Pa]: the scene's own, or the particles'
    double wall_effective_modulus = 0;  // E* of a particle on a wall [Pa] (core/README.md, contact law)
};
PreparedScene prepare_scene(Case& c, CommonOptions& options);

// `cascade export lammps <case>`: the case's initial scene as a LAMMPS data file, an input deck
// and a README in options.out (cases/export_lammps.cpp). Returns the exit status.
int export_lammps(Case& c, CommonOptions& options);

// `cascade compare lammps DIR [--run RUN]`: the stocks of the exported run in LAMMPS (DIR) and
// of Cascade's run of the same case (RUN, default DIR/cascade, run when missing), side by side
// (cases/compare_lammps.cpp). `program` is argv[0]. Returns the exit status.
int compare_lammps(const std::string& folder, const std::string& run_folder, const std::string& program);

}  // namespace cascade
