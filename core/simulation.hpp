// A DEM run: the scene, the stages in kick-drift-kick order, the ledger and the guards.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/dem/contact_detection.hpp"
#include "core/dem/contact_forces.hpp"
#include "core/gas/gas_phase.hpp"
#include "core/dem/integration.hpp"
#include "core/ledger/ledger.hpp"
#include "core/ledger/ledger_channels.hpp"
#include "core/dem/material.hpp"
#include "core/dem/particles.hpp"
#include "core/dem/periodic.hpp"
#include "core/dem/recirculation.hpp"
#include "core/dem/sphere_records.hpp"
#include "core/dem/walls.hpp"

namespace cascade {

class StateWriter;

// A gas phase for a coupled run: its grid over the box, its settings, and the gas step
// as a whole number of DEM steps.
struct GasConfig {
    GasGrid grid;
    GasSettings settings;
    int substeps = 1;         // 0: the run driver sets the largest whole number with a step <= target_dt
    double target_dt = 1e-4;  // [s]
};

struct Scene {
    Particles particles;
    std::vector<Wall> walls;
    Material material;
    // The walls' own material, where it differs from the particles' (wall_youngs_modulus [Pa],
    // wall_poisson_ratio); read through wall_youngs() and wall_poisson(), which fall back on the
    // particles' material.
    std::optional<double> wall_youngs_modulus, wall_poisson_ratio;
    double wall_youngs() const { return wall_youngs_modulus.value_or(material.youngs_modulus); }
    double wall_poisson() const { return wall_poisson_ratio.value_or(material.poisson_ratio); }
    Vec3 gravity = Vec3::Zero();     // [m/s²]
    PeriodicBox periodic;            // periodic axes and lengths (core/dem/periodic.hpp); none by default
    // The region the particles' centres must stay in [m]; a centre outside stops the run
    // (status 3, "particle left the domain"). Unbounded by default; cases with walls set it.
    Vec3 domain_low = Vec3::Constant(-std::numeric_limits<double>::infinity());
    Vec3 domain_high = Vec3::Constant(std::numeric_limits<double>::infinity());
    std::optional<GasConfig> gas;    // none: a dry run, which never touches the gas code
    // Particles leaving the top re-inserted at the bottom (core/dem/recirculation.hpp); none by default
    std::optional<Recirculation> recirculation;
};

struct SimulationSettings {
    double dt = 0;                        // [s]
    double skin = 0;                      // Verlet skin [m]; 0: 0.2 × the smallest radius
    double alarm_tolerance = 1e-10;       // per-step decrease of a dissipation channel, relative
                                          // to the ledger scale, that stops the run
    double max_overlap_fraction = 0.25;   // δ_n / R beyond which the run stops (runaway overlap)
    // The integrator's energy error in the normal contacts, relative to the ledger scale,
    // beyond which the run stops ("integration error", Simulation::step).
    double max_integration_error = 0.25;
    bool attribute_dissipation = false;   // share every dissipation channel out to particles
    // With attribute_dissipation: also add it up at the contact points in these bins
    std::optional<SpatialBins> dissipation_bins;
};

// Why a run stopped early (exit status 3).
struct Failure {
    std::string what;     // "non-finite state", "runaway overlap", "energy alarm", "integration error", ...
    std::string detail;   // particles, positions, velocities, term
    std::uint64_t step = 0;
    double time = 0;
};

class Simulation {
public:
    Simulation(Scene scene, const SimulationSettings& settings);

    void step();
    // Guards after a step: non-finite state, a particle outside the domain, runaway overlap,
    // energy alarm.
    std::optional<Failure> check() const;

    double time() const { return time_; }
    std::uint64_t steps() const { return steps_; }
    double dt() const { return dt_; }
    // The spheres' state at the last full step, in the order and units of the scene's particles
    // (filled from the run's records when read after a step).
    const Particles& particles() const;
    // One sphere's state at the last full step, the same numbers as particles() holds for it,
    // without filling the whole view (an observer that follows one sphere every step).
    SphereState sphere(std::size_t i) const;
    const std::vector<Wall>& walls() const { return scene_.walls; }
    std::vector<Wall>& walls() { return scene_.walls; }
    // The scene as given, but for its particles, whose state is particles().
    const Scene& scene() const { return scene_; }
    const ForceSettings& force_settings() const { return force_stage_.settings(); }
    // The raw ledger, which includes the first half kick of the next step (see audit()).
    const EnergyLedger& ledger() const { return ledger_; }
    const EvaluationResult& last_evaluation() const { return evaluation_; }
    // The raw ledger's dissipation channels by particle (and by place, with dissipation_bins),
    // if the settings asked for it (nullptr otherwise).
    const DissipationAttribution* dissipation_attribution() const {
        return attribute_dissipation_ ? &attribution_ : nullptr;
    }
    // The gas phase of a coupled run (nullptr otherwise) and the last evaluation's fluid forces.
    const GasPhase* gas() const { return gas_.get(); }
    // (coupled runs only: std::logic_error otherwise)
    const FluidForces& fluid_forces() const;
    // The contacts of the last evaluation, by ContactKind, and the candidate lists.
    const ContactSet& contacts() const { return contacts_; }
    const LiveContacts& live_contacts(int kind) const { return contacts_.live[kind]; }
    // The force stage (whether its law runs vectorised; the tests switch it to the reference).
    ForceStage& force_stage() { return force_stage_; }
    const ForceStage& force_stage() const { return force_stage_; }
    const NeighbourSearch& neighbour_search() const { return search_; }
    // The ledger at the current full step: the booked-ahead half kick (ledger.hpp) taken off.
    LedgerSnapshot audit();
    // Largest per-step decrease of a watched dissipation channel so far, relative to the scale.
    double worst_alarm_ratio() const { return worst_alarm_ratio_; }

    // Checkpoints (core/io/checkpoint.hpp): everything the next steps read. read_state expects a
    // Simulation built from the same scene and settings; it throws CheckpointError if the saved
    // state does not fit it (another particle count or wall set).
    // `buffer`: storage to reuse (its contents are replaced), see StateWriter.
    std::vector<unsigned char> write_state(std::vector<unsigned char> buffer = {}) const;
    void read_state(const std::vector<unsigned char>& state);

private:
    void write_state_to(StateWriter& w) const;
    void evaluate(bool advance_history);
    void wrap_into_periodic_box();
    // stops the run (alarm_) where a watched dissipation channel fell over the step by more than
    // the tolerance; `before` is watched_dissipation at the step's start
    void check_energy_alarm(const std::array<Energy, watched_value_count>& before, Energy scale);
    void check_integration_error(Energy scale);
    // The gas energy alarm: the gas ledger's closure after a gas step beyond its tolerance.
    void check_gas_closure();
    void book_sphere_forces(const KickSums& sums);
    bool streamable() const;
    DissipationAttribution* attribution() { return attribute_dissipation_ ? &attribution_ : nullptr; }
    const FluidForces* fluid() const { return gas_ ? &gas_->forces() : nullptr; }
    KickSettings kick_settings() const {
        return {dt_, scene_.gravity, fluid(), vectorised_kicks_};
    }

    Scene scene_;
    double dt_;
    double alarm_tolerance_;
    double max_overlap_fraction_;
    double max_integration_error_;
    ForceStage force_stage_;
    NeighbourSearch search_;
    ContactSet contacts_;
    SphereRecords records_;
    bool vectorised_kicks_ = false;
    KickGuards guards_;  // what the last second half kick found (check())
    mutable Particles view_;            // particles(), filled from records_
    mutable bool view_current_ = true;
    // whether the next step's drift needs a neighbour rebuild, as the last second half kick
    // tested it (unknown at the start and after a checkpoint is read)
    enum class Rebuild { unknown, needed, not_needed } rebuild_ahead_ = Rebuild::unknown;
    EnergyLedger ledger_;
    EvaluationResult evaluation_;
    std::vector<Vec3> mean_velocity_, mean_spin_;
    bool attribute_dissipation_ = false;
    DissipationAttribution attribution_;
    std::unique_ptr<GasPhase> gas_;
    std::vector<RecirculationMove> moves_;  // this step's re-insertions (scratch)
    double time_ = 0;
    std::uint64_t steps_ = 0;
    std::optional<Failure> alarm_;
    double worst_alarm_ratio_ = 0;
};

}  // namespace cascade
