#include "cases/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "cases/option_table.hpp"
#include "cases/svg_plot.hpp"
#include "core/dem/contact_law.hpp"
#include "core/io/output.hpp"
#include "core/ledger/ledger_channels.hpp"

namespace cascade {
namespace fs = std::filesystem;
using svg::escape;

const std::vector<double>* CsvColumns::find(const std::string& name) const {
    for (std::size_t k = 0; k < names.size(); ++k)
        if (names[k] == name) return &columns[k];
    return nullptr;
}

CsvColumns read_csv_columns(const std::string& path) {
    CsvColumns table;
    std::ifstream in(path);
    std::string line;
    if (!std::getline(in, line)) return table;
    auto split = [](const std::string& text) {
        std::vector<std::string> fields;
        std::stringstream s(text);
        std::string field;
        while (std::getline(s, field, ',')) fields.push_back(field);
        return fields;
    };
    table.names = split(line);
    table.columns.assign(table.names.size(), {});
    while (std::getline(in, line)) {
        const std::vector<std::string> fields = split(line);
        if (fields.size() != table.names.size()) continue;  // a row cut by a failure
        for (std::size_t k = 0; k < fields.size(); ++k) {
            char* end = nullptr;
            const double v = std::strtod(fields[k].c_str(), &end);
            table.columns[k].push_back(end != fields[k].c_str() ? v : std::nan(""));
        }
    }
    return table;
}

RunRecord read_run(const std::string& folder) {
    RunRecord run;
    run.folder = folder;
    const fs::path summary = fs::path(folder) / "summary.json";
    std::ifstream in(summary);
    if (!in) throw InputError(folder + ": no summary.json: give the output folder of a Cascade run");
    try {
        run.summary = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw InputError(summary.string() + " is not valid JSON: " + e.what());
    }
    if (fs::exists(fs::path(folder) / "energy.csv")) run.energy = read_csv_columns((fs::path(folder) / "energy.csv").string());
    if (fs::exists(fs::path(folder) / "gas.csv")) run.gas = read_csv_columns((fs::path(folder) / "gas.csv").string());
    for (const fs::directory_entry& e : fs::directory_iterator(folder))
        if (e.is_regular_file()) run.files.push_back(e.path().filename().string());
    std::sort(run.files.begin(), run.files.end());
    return run;
}

namespace {

std::string number(double x, const char* conversion = "%.4g") { return std::isfinite(x) ? formatted(x, conversion) : "-"; }

double number_at(const nlohmann::json& j, const char* key, double fallback = std::nan("")) {
    return j.contains(key) && j.at(key).is_number() ? j.at(key).get<double>() : fallback;
}

std::string text_of(const nlohmann::json& value) {
    if (value.is_string()) return value.get<std::string>();
    if (value.is_number_float()) return number(value.get<double>(), "%.6g");
    return value.dump();
}

// The channels of the ledger that a run lists, unsplit (no _pp / _pw), in the table's order.
std::vector<const LedgerChannel*> listed_channels(const nlohmann::json& energy, ChannelKind kind) {
    std::vector<const LedgerChannel*> out;
    for (const LedgerChannel& c : ledger_channels)
        if (c.kind == kind && energy.contains(c.name)) out.push_back(&c);
    return out;
}

double final_value(const nlohmann::json& energy, const std::string& name) { return number_at(energy, name.c_str(), 0.0); }

// A stock's change over the run: the last row of energy.csv less the first (0 without the series).
double stock_change(const CsvColumns& energy, const std::string& name) {
    const std::vector<double>* c = energy.find(name);
    return c && c->size() >= 1 ? c->back() - c->front() : 0.0;
}

std::string status_class(const std::string& status) {
    if (status.rfind("completed", 0) == 0) return "ok";
    if (status == "failed") return "bad";
    return "warn";
}

// What to do after each guard of core/simulation.cpp stopped a run.
std::string advice(const std::string& what) {
    static const std::map<std::string, std::string> table = {
        {"energy alarm", "a dissipation channel decreased within a step: a sign error in a force law, or a time step "
                         "too long for the scene. Rerun with a smaller --dt; if it persists, the force law is wrong."},
        {"integration error", "the integrator's energy error in the normal contacts exceeded --max-integration-error: "
                              "the time step is too long for the collisions. Halve --dt."},
        {"gas energy alarm", "the gas ledger did not close after a gas step: a gas term was applied without being "
                             "booked. This is a bug; report it with the run folder."},
        {"non-finite state", "a position, velocity or force became NaN or infinite: usually an unstable time step or a "
                             "bad input. Check --dt against the stability limit above."},
        {"particle left the domain", "a particle passed a wall: the time step is too long for the impact speed, or the "
                                     "walls do not enclose the scene."},
        {"gas unstable", "the gas step's Courant number or divergence grew without bound: lower --gas-courant or use "
                         "more --gas-substeps."},
        {"runaway overlap", "an overlap exceeded --max-overlap-fraction of the smaller radius: the contacts are too "
                            "soft for the speeds, or --dt is too long."},
        {"step too long", "the time step exceeds the stability limit: lower --dt or pass --allow-unstable-dt knowingly."},
        {"output failed", "the run could not write its files: check the disk and the folder's permissions."}};
    const auto it = table.find(what);
    return it != table.end() ? it->second : "see the detail above.";
}

svg::LinePlot plot_of(const std::string& title, const std::string& x_label, const std::string& y_label, bool log_y = false) {
    svg::LinePlot p;
    p.title = title, p.x_label = x_label, p.y_label = y_label, p.log_y = log_y;
    return p;
}

const char* page_style =
    "body{font-family:sans-serif;max-width:1000px;margin:1em auto;padding:0 1em;color:#222}"
    "h1{font-size:1.5em}h2{font-size:1.15em;border-bottom:1px solid #ccc;margin-top:1.6em}"
    "table{border-collapse:collapse;font-size:0.9em}td,th{border:1px solid #ddd;padding:2px 6px;text-align:left}"
    "th{background:#f4f4f4}td.n{text-align:right;font-family:monospace}"
    ".ok{background:#e6f4e6;border:1px solid #6a6}.bad{background:#fbe3e3;border:1px solid #c55}"
    ".warn{background:#fff4dc;border:1px solid #d9a440}.box{padding:0.5em 0.8em;margin:0.6em 0}"
    ".meaning{color:#666;font-size:0.85em}";

void section_provenance(std::ostringstream& o, const RunRecord& run) {
    const nlohmann::json& s = run.summary;
    const nlohmann::json provenance = s.value("provenance", nlohmann::json::object());
    o << "<h2>Provenance</h2><table>";
    auto row = [&](const std::string& key, const std::string& value) {
        o << "<tr><th>" << escape(key) << "</th><td>" << escape(value) << "</td></tr>";
    };
    row("case", s.value("case", "?"));
    row("status", s.value("status", "?"));
    row("version", s.value("version", "?"));
    row("commit", provenance.value("commit", "not recorded"));
    row("command line", provenance.value("command_line", "not recorded"));
    row("particles", text_of(s.value("particles", nlohmann::json())));
    row("steps", text_of(s.value("steps", nlohmann::json())));
    row("simulated time [s]", number(number_at(s, "t_end"), "%.6g"));
    const nlohmann::json step = s.value("time_step", nlohmann::json::object());
    row("dt [s]", number(number_at(s, "dt"), "%.6g") + " (default from the rule " + step.value("rule", std::string("?")) +
                      ": " + number(number_at(step, "default_dt"), "%.4g") + " s; Hertz contact time " +
                      number(number_at(step, "hertz_contact_time"), "%.4g") + " s, Rayleigh time " +
                      number(number_at(step, "rayleigh_time"), "%.4g") + " s, stability limit " +
                      number(number_at(step, "stability_limit"), "%.4g") + " s)");
    row("wall time [s]", number(number_at(s, "wall_time_s"), "%.4g"));
    row("particle-steps per second", number(number_at(s, "particle_steps_per_s"), "%.4g"));
    o << "</table>";
}

void section_parameters(std::ostringstream& o, const RunRecord& run) {
    o << "<h2>Parameters</h2><p class=\"meaning\">Every option by its long name (SI units; cases/README.md gives "
         "each one's meaning).</p><table>";
    const nlohmann::json parameters = run.summary.value("parameters", nlohmann::json::object());
    for (auto it = parameters.begin(); it != parameters.end(); ++it)
        o << "<tr><th>" << escape(it.key()) << "</th><td class=\"n\">" << escape(text_of(it.value())) << "</td></tr>";
    o << "</table>";
}

void section_closure(std::ostringstream& o, const RunRecord& run) {
    const nlohmann::json audit = run.summary.value("audit", nlohmann::json::object());
    const bool closed = audit.value("closed", false);
    o << "<h2>The closure</h2><div class=\"box " << (closed ? "ok" : "bad") << "\" id=\"closure\">"
      << escape(closure_sentence(run.summary)) << "</div>";
    o << "<p>Work in " << number(number_at(audit, "work_in_J"), "%.6e") << " J = stocks gained "
      << number(number_at(audit, "stock_change_J"), "%.6e") << " J + dissipated "
      << number(number_at(audit, "dissipation_total_J"), "%.6e") << " J + integration error in the numerical channels (contact_release_normal, damping_prediction) "
      << number(number_at(audit, "numerical_total_J"), "%.3e") << " J; residual "
      << number(number_at(audit, "residual_J"), "%.3e") << " J. The physical (integration) residual, the booked "
      << "normal stock against the Hertz potential of the live contacts, is "
      << number(number_at(audit, "physical_residual_rel"), "%.3e") << " of the scale at the end and at most "
      << number(number_at(audit, "max_physical_residual_rel"), "%.3e")
      << " over the run: that one measures the time step, not the books.</p>";
    const std::vector<double>* t = run.energy.find("time");
    const std::vector<double>* r = run.energy.find("residual_rel");
    svg::LinePlot plot = plot_of("closure residual against time", "time [s]", "|residual| / scale", true);
    plot.has_reference = true;
    plot.reference_y = number_at(audit, "tolerance_rel", 1e-11);
    plot.reference_label = "tolerance " + number(plot.reference_y, "%.0e");
    std::vector<svg::Series> series;
    if (t && r) {
        svg::Series s{"residual_rel", *t, *r, svg::colour(0), false};
        for (double& v : s.y) v = std::fabs(v);
        series.push_back(s);
    }
    o << svg::line_plot(plot, series);
}

void section_account(std::ostringstream& o, const RunRecord& run) {
    const nlohmann::json energy = run.summary.value("energy", nlohmann::json::object());
    svg::Column in{"injected", {}}, held{"held (stocks gained)", {}}, out{"dissipated and taken out", {}};
    std::size_t k = 0;
    for (const LedgerChannel* c : listed_channels(energy, ChannelKind::work)) {
        const double w = final_value(energy, c->name);
        if (w > 0) in.segments.push_back({c->name, w, svg::colour(k++)});
        if (w < 0) out.segments.push_back({std::string(c->name) + " (taken out)", -w, svg::colour(k++)});
    }
    for (const LedgerChannel* c : listed_channels(energy, ChannelKind::stock)) {
        const double change = stock_change(run.energy, c->name);
        if (change > 0) held.segments.push_back({c->name, change, svg::colour(k++)});
        if (change < 0) in.segments.push_back({std::string(c->name) + " (released)", -change, svg::colour(k++)});
    }
    for (const LedgerChannel* c : listed_channels(energy, ChannelKind::dissipation)) {
        if (c->by_contact_kind) {
            for (const char* kind : {"_pp", "_pw"}) {
                const double d = final_value(energy, std::string(c->name) + kind);
                if (d > 0) out.segments.push_back({std::string(c->name) + kind, d, svg::colour(k++)});
            }
        } else if (final_value(energy, c->name) > 0) {
            out.segments.push_back({c->name, final_value(energy, c->name), svg::colour(k++)});
        }
    }
    for (const LedgerChannel* c : listed_channels(energy, ChannelKind::numerical)) {
        const double n = final_value(energy, c->name);
        if (n != 0) (n > 0 ? out : in).segments.push_back({std::string(c->name) + " (integration error)", std::fabs(n), "#bbbbbb"});
    }
    o << "<h2>Where the energy went</h2><p class=\"meaning\">Each column stacks the run's account at its end [J]: what "
         "the works put in (and the stocks released), what the stocks hold more than at the start, and what the "
         "mechanisms dissipated, particle-particle (_pp) and particle-wall (_pw). The first column equals the other "
         "two together, to the closure's residual.</p>"
      << svg::stacked_columns({in, held, out}, "energy [J]");
    o << "<table><tr><th>channel</th><th>kind</th><th>value [J]</th><th>_pp [J]</th><th>_pw [J]</th><th>meaning</th></tr>";
    for (const LedgerChannel& c : ledger_channels) {
        if (!energy.contains(c.name)) continue;
        o << "<tr><td>" << escape(c.name) << "</td><td>" << to_string(c.kind) << "</td><td class=\"n\">"
          << number(final_value(energy, c.name), "%.6e") << "</td>";
        for (const char* kind : {"_pp", "_pw"}) {
            const std::string name = std::string(c.name) + kind;
            o << "<td class=\"n\">" << (energy.contains(name) ? number(final_value(energy, name), "%.4e") : "") << "</td>";
        }
        o << "<td class=\"meaning\">" << escape(c.meaning) << "</td></tr>";
    }
    o << "</table>";
    // the dissipation's shares
    double total = 0;
    for (const LedgerChannel* c : listed_channels(energy, ChannelKind::dissipation)) total += final_value(energy, c->name);
    if (total > 0) {
        o << "<h3>Dissipation shares</h3><table><tr><th>mechanism</th><th>share</th><th>particle-particle</th>"
             "<th>particle-wall</th></tr>";
        for (const LedgerChannel* c : listed_channels(energy, ChannelKind::dissipation)) {
            const double d = final_value(energy, c->name);
            o << "<tr><td>" << escape(c->name) << "</td><td class=\"n\">" << number(100 * d / total, "%.2f") << " %</td>";
            for (const char* kind : {"_pp", "_pw"})
                o << "<td class=\"n\">"
                  << (c->by_contact_kind ? number(100 * final_value(energy, std::string(c->name) + kind) / total, "%.2f") + " %"
                                         : std::string())
                  << "</td>";
            o << "</tr>";
        }
        o << "</table>";
    }
}

// A coupled run's gas ledger and the two ledgers together (core/README.md, "Energy and momentum
// of the gas"): their closures and every term [J].
void section_gas(std::ostringstream& o, const RunRecord& run) {
    const nlohmann::json& s = run.summary;
    if (!s.contains("gas_energy")) return;
    const nlohmann::json& gas = s.at("gas_energy");
    const bool closed = gas.value("closed", false);
    o << "<h2>The gas's books</h2><div class=\"box " << (closed ? "ok" : "bad") << "\">The gas ledger "
      << (closed ? "closed" : "did NOT close") << ": the largest relative residual over the run was "
      << number(number_at(gas, "max_residual_rel"), "%.2e") << (closed ? ", within" : ", above") << " the tolerance "
      << number(number_at(gas, "tolerance_rel"), "%.0e") << ".</div>";
    auto table = [&](const nlohmann::json& terms, const char* title) {
        o << "<h3>" << title << "</h3><table>";
        for (auto it = terms.begin(); it != terms.end(); ++it)
            if (it.value().is_number())
                o << "<tr><th>" << escape(it.key()) << "</th><td class=\"n\">" << number(it.value().get<double>(), "%.6e")
                  << "</td></tr>";
        if (terms.contains("balance") && terms.at("balance").is_string())
            o << "<tr><td colspan=\"2\" class=\"meaning\">" << escape(terms.at("balance").get<std::string>()) << "</td></tr>";
        o << "</table>";
    };
    table(gas, "gas ledger [J]");
    if (s.contains("two_phase_energy")) table(s.at("two_phase_energy"), "both phases together [J]");
    // the gas's cumulative terms against time (gas.csv, core/README.md: its columns)
    const std::vector<double>* t = run.gas.find("time");
    if (!t || t->empty()) return;
    std::vector<svg::Series> series;
    for (const char* column : {"pumping", "drag_power", channel_name("work_drag"), channel_name("work_pressure_gradient"),
                               "slip_dissipation", "viscous_dissipation", "particle_dissipation"})
        if (const std::vector<double>* y = run.gas.find(column))
            series.push_back({column, *t, *y, svg::colour(series.size()), false});
    o << svg::line_plot(plot_of("the gas's ledger against time (cumulative, gas.csv)", "time [s]", "energy [J]"), series);
}

void section_series(std::ostringstream& o, const RunRecord& run) {
    const std::vector<double>* t = run.energy.find("time");
    o << "<h2>Against time</h2>";
    if (!t || t->empty()) {
        o << "<p>No energy.csv in the folder: no time series.</p>";
        return;
    }
    const nlohmann::json energy = run.summary.value("energy", nlohmann::json::object());
    auto series_of = [&](ChannelKind kind, bool relative) {
        std::vector<svg::Series> out;
        for (const LedgerChannel* c : listed_channels(energy, kind)) {
            const std::vector<double>* y = run.energy.find(c->name);
            if (!y) continue;
            svg::Series s{c->name, *t, *y, svg::colour(out.size()), false};
            if (relative)
                for (double& v : s.y) v -= y->front();
            out.push_back(s);
        }
        return out;
    };
    o << svg::line_plot(plot_of("stocks (change since t = 0)", "time [s]", "energy [J]"), series_of(ChannelKind::stock, true));
    std::vector<svg::Series> transfers = series_of(ChannelKind::work, false);
    for (svg::Series& s : series_of(ChannelKind::dissipation, false)) {
        s.dashed = true;
        s.colour = svg::colour(transfers.size());
        transfers.push_back(s);
    }
    o << svg::line_plot(plot_of("cumulative works (solid) and dissipation (dashed)", "time [s]", "energy [J]"), transfers);
    // dissipation rates between rows
    std::vector<svg::Series> rates;
    for (const LedgerChannel* c : listed_channels(energy, ChannelKind::dissipation)) {
        const std::vector<double>* y = run.energy.find(c->name);
        if (!y || y->size() < 2) continue;
        svg::Series s{c->name, {}, {}, svg::colour(rates.size()), false};
        for (std::size_t k = 1; k < y->size(); ++k) {
            const double dt = (*t)[k] - (*t)[k - 1];
            if (!(dt > 0)) continue;
            s.x.push_back(0.5 * ((*t)[k] + (*t)[k - 1]));
            s.y.push_back(((*y)[k] - (*y)[k - 1]) / dt);
        }
        rates.push_back(s);
    }
    o << svg::line_plot(plot_of("dissipation rates (between rows of energy.csv)", "time [s]", "power [W]", true), rates);
}

void flatten(const nlohmann::json& j, const std::string& prefix, int depth, std::vector<std::pair<std::string, std::string>>& rows) {
    for (auto it = j.begin(); it != j.end(); ++it) {
        const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
        if (it.value().is_object() && depth < 2) {
            flatten(it.value(), key, depth + 1, rows);
        } else if (it.value().is_primitive()) {
            rows.emplace_back(key, text_of(it.value()));
        } else if (it.value().is_array()) {
            rows.emplace_back(key, "(" + std::to_string(it.value().size()) + " values, in summary.json)");
        }
    }
}

void section_results(std::ostringstream& o, const RunRecord& run) {
    o << "<h2>The case's results</h2><p class=\"meaning\">summary.json's results (units in each key's name or in "
         "cases/README.md; deeper objects and arrays are in the file).</p>";
    const nlohmann::json results = run.summary.value("results", nlohmann::json::object());
    std::vector<std::pair<std::string, std::string>> rows;
    if (results.is_object()) flatten(results, "", 0, rows);
    if (rows.empty()) {
        o << "<p>None.</p>";
        return;
    }
    o << "<table>";
    for (const auto& [key, value] : rows) {
        const bool meaning = key.size() >= 7 && key.compare(key.size() - 7, 7, "meaning") == 0;
        o << "<tr><th>" << escape(key) << "</th><td" << (meaning ? " class=\"meaning\"" : " class=\"n\"") << ">"
          << escape(value) << "</td></tr>";
    }
    o << "</table>";
}

// The case's results against their references, where the case has them: closed forms of the
// law, the classical results its scene reproduces, the correlations it is compared with.
void section_references(std::ostringstream& o, const RunRecord& run) {
    const nlohmann::json& s = run.summary;
    const nlohmann::json results = s.value("results", nlohmann::json::object());
    const nlohmann::json parameters = s.value("parameters", nlohmann::json::object());
    if (!results.is_object()) return;
    struct Reference {
        std::string quantity;
        double value, reference;
        std::string reference_text, source;
    };
    std::vector<Reference> rows;
    auto result = [&](const char* key) { return number_at(results, key); };
    const std::string name = s.value("case", "");
    if (name == "impact") {
        const double c_n = number_at(parameters, "normal-damping", 0.0);
        rows.push_back({"normal restitution", result("restitution_normal"), law::restitution_from_damping(c_n), "",
                        "the Table 1 normal law's closed form e = exp(-pi b / sqrt(1 - b^2)), b = c_n sqrt(0.9) "
                        "(exact; a difference is the time step's)"});
    } else if (name == "rolling" && number_at(parameters, "spin", 0.0) == 0 && number_at(parameters, "slope", 0.0) == 0) {
        rows.push_back({"speed when the sliding ends [m/s]", result("speed_at_slip_end"),
                        5.0 / 7.0 * number_at(parameters, "speed"), "",
                        "a solid sphere launched without spin rolls at 5/7 of its speed (angular momentum about the "
                        "contact point)"});
    } else if (name == "cooling") {
        rows.push_back({"cooling time tau [s]", result("tau_fitted"), result("tau_haff"), "",
                        "Haff (1983) with the Enskog collision frequency (verify/README.md, cooling.haff)"});
    } else if (name == "settling") {
        rows.push_back({"packing fraction", result("packing_fraction"), NAN, "0.55-0.64",
                        "random loose to random close packing of frictional spheres (Scott & Kilgour 1969; Onoda & "
                        "Liniger 1990)"});
    } else if (name == "fluidization") {
        rows.push_back({"pressure-drop plateau / buoyant weight per area", result("plateau_over_weight"), 1.0, "",
                        "a fluidized bed carries its weight"});
        const nlohmann::json mf = results.value("minimum_fluidization_velocity", nlohmann::json::object());
        const double rising = number_at(mf, "rising");
        rows.push_back({"U_mf, rising branch [m/s]", rising, result("minimum_fluidization_velocity_implied"), "",
                        "the implemented drag's own balance at the settled porosity"});
        rows.push_back({"U_mf, rising branch [m/s]", rising, result("minimum_fluidization_velocity_ergun"), "",
                        "Ergun (1952) at the settled porosity"});
        rows.push_back({"U_mf, rising branch [m/s]", rising, result("minimum_fluidization_velocity_wen_yu"), "",
                        "Wen & Yu (1966)"});
    }
    if (rows.empty()) return;
    o << "<h2>Against references</h2><table><tr><th>quantity</th><th>Cascade</th><th>reference</th>"
         "<th>difference</th><th>reference's source</th></tr>";
    for (const Reference& r : rows) {
        const std::string reference = r.reference_text.empty() ? number(r.reference, "%.6g") : r.reference_text;
        const std::string difference =
            std::isfinite(r.reference) && r.reference != 0 && std::isfinite(r.value)
                ? number(100 * (r.value / r.reference - 1), "%+.2f") + " %"
                : "-";
        o << "<tr><td>" << escape(r.quantity) << "</td><td class=\"n\">" << number(r.value, "%.6g") << "</td><td class=\"n\">"
          << escape(reference) << "</td><td class=\"n\">" << difference << "</td><td class=\"meaning\">"
          << escape(r.source) << "</td></tr>";
    }
    o << "</table>";
}

void section_guards(std::ostringstream& o, const RunRecord& run) {
    const nlohmann::json& s = run.summary;
    const nlohmann::json audit = s.value("audit", nlohmann::json::object());
    o << "<h2>Guards and alarms</h2>";
    if (s.contains("failure")) {
        const nlohmann::json& f = s.at("failure");
        o << "<div class=\"box bad\" id=\"failure\"><b>The run stopped: " << escape(f.value("what", "?")) << "</b> at step "
          << escape(text_of(f.value("step", nlohmann::json()))) << ", t = " << number(number_at(f, "time"), "%.6g")
          << " s.<br>" << escape(f.value("detail", "")) << "<br><i>What to do:</i> " << escape(advice(f.value("what", "")))
          << (std::find(run.files.begin(), run.files.end(), "checkpoint.bin") != run.files.end()
                  ? " The last good state is in checkpoint.bin."
                  : "")
          << "</div>";
    } else {
        o << "<div class=\"box ok\">No guard or alarm stopped the run.</div>";
    }
    o << "<p>Energy alarm: the largest decrease of a dissipation channel within a step was "
      << number(number_at(audit, "worst_dissipation_decrease_rel"), "%.3e") << " of the ledger scale (the alarm fires above "
      << number(number_at(audit, "alarm_tolerance_rel"), "%.0e") << ").</p>";
}

void section_files(std::ostringstream& o, const RunRecord& run) {
    o << "<h2>Files</h2><ul>";
    for (const std::string& f : run.files) {
        const bool paraview = f.size() > 4 && (f.compare(f.size() - 4, 4, ".pvd") == 0 || f.compare(f.size() - 4, 4, ".vti") == 0 ||
                                               f.compare(f.size() - 4, 4, ".vtp") == 0);
        o << "<li><a href=\"" << escape(f) << "\">" << escape(f) << "</a>" << (paraview ? " (ParaView)" : "") << "</li>";
    }
    if (fs::exists(fs::path(run.folder) / "snapshots")) o << "<li><a href=\"snapshots/\">snapshots/</a> (ParaView)</li>";
    o << "</ul>";
}

}  // namespace

std::string closure_sentence(const nlohmann::json& summary) {
    const nlohmann::json audit = summary.value("audit", nlohmann::json::object());
    if (!audit.contains("max_residual_rel")) return "The books were not kept: this run has no audit.";
    const double worst = number_at(audit, "max_residual_rel"), tolerance = number_at(audit, "tolerance_rel");
    const bool closed = audit.value("closed", false);
    return std::string(closed ? "The books closed" : "The books did NOT close") +
           ": the largest relative residual over the run was " + number(worst, "%.2e") + (closed ? ", within" : ", above") +
           " the tolerance " + number(tolerance, "%.0e") + ".";
}

std::string report_html(const RunRecord& run) {
    const nlohmann::json& s = run.summary;
    const std::string status = s.value("status", "unknown");
    std::ostringstream o;
    o << "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>Cascade report: "
      << escape(s.value("case", "run")) << "</title><style>" << page_style << "</style></head><body>";
    o << "<h1>Cascade run report: " << escape(s.value("case", "?")) << "</h1>";
    o << "<div class=\"box " << status_class(status) << "\" id=\"status\">Status: " << escape(status) << ".";
    if (s.contains("failure"))
        o << " Stopped by the guard <b>" << escape(s.at("failure").value("what", "?")) << "</b> at step "
          << escape(text_of(s.at("failure").value("step", nlohmann::json()))) << " (t = "
          << number(number_at(s.at("failure"), "time"), "%.6g") << " s): see <a href=\"#failure\">Guards and alarms</a>.";
    o << "</div>";
    section_closure(o, run);
    section_account(o, run);
    section_gas(o, run);
    section_series(o, run);
    section_references(o, run);
    section_results(o, run);
    section_guards(o, run);
    section_provenance(o, run);
    section_parameters(o, run);
    section_files(o, run);
    o << "<p class=\"meaning\">Written by cascade report from " << escape(run.folder)
      << "/summary.json and energy.csv. Every energy in joules, every power in watts.</p></body></html>\n";
    return o.str();
}

std::string comparison_html(const RunRecord& run, const RunRecord& other) {
    std::ostringstream o;
    o << "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>Cascade: " << escape(run.folder) << " vs "
      << escape(other.folder) << "</title><style>" << page_style
      << "td.differs{background:#fbe3e3}</style></head><body><h1>Cascade runs side by side</h1>";
    o << "<table><tr><th></th><th>A: " << escape(run.folder) << "</th><th>B: " << escape(other.folder) << "</th></tr>";
    auto both = [&](const std::string& name, const std::string& a, const std::string& b) {
        o << "<tr><th>" << escape(name) << "</th><td" << (a != b ? " class=\"differs\"" : "") << ">" << escape(a) << "</td><td"
          << (a != b ? " class=\"differs\"" : "") << ">" << escape(b) << "</td></tr>";
    };
    both("case", run.summary.value("case", "?"), other.summary.value("case", "?"));
    both("status", run.summary.value("status", "?"), other.summary.value("status", "?"));
    both("closure", closure_sentence(run.summary), closure_sentence(other.summary));
    const nlohmann::json pa = run.summary.value("provenance", nlohmann::json::object());
    const nlohmann::json pb = other.summary.value("provenance", nlohmann::json::object());
    both("commit", pa.value("commit", "not recorded"), pb.value("commit", "not recorded"));
    o << "</table>";
    // channels
    const nlohmann::json ea = run.summary.value("energy", nlohmann::json::object());
    const nlohmann::json eb = other.summary.value("energy", nlohmann::json::object());
    std::vector<std::string> names;
    for (auto it = ea.begin(); it != ea.end(); ++it) names.push_back(it.key());
    for (auto it = eb.begin(); it != eb.end(); ++it)
        if (!ea.contains(it.key())) names.push_back(it.key());
    std::size_t differing = 0;
    std::ostringstream rows;
    for (const std::string& name : names) {
        const double a = number_at(ea, name.c_str()), b = number_at(eb, name.c_str());
        const double scale = std::max(std::fabs(a), std::fabs(b));
        const double relative = scale > 0 ? std::fabs(a - b) / scale : 0.0;
        const bool differs = !(a == b);
        differing += differs;
        rows << "<tr><td>" << escape(name) << "</td><td class=\"n\">" << number(a, "%.10e") << "</td><td class=\"n\">"
             << number(b, "%.10e") << "</td><td class=\"n" << (differs ? " differs" : "") << "\">" << number(a - b, "%.3e")
             << "</td><td class=\"n" << (differs ? " differs" : "") << "\">" << number(relative, "%.2e") << "</td></tr>";
    }
    o << "<h2>Ledger channels [J]</h2><p id=\"channels-summary\">" << differing << " of " << names.size()
      << " channels differ (highlighted; identical runs differ in none).</p><table><tr><th>channel</th><th>A</th><th>B</th>"
         "<th>A - B</th><th>|A - B| / max(|A|, |B|)</th></tr>"
      << rows.str() << "</table>";
    // parameters and results that differ
    auto differences = [&](const char* title, const nlohmann::json& a, const nlohmann::json& b) {
        std::vector<std::pair<std::string, std::string>> ra, rb;
        if (a.is_object()) flatten(a, "", 0, ra);
        if (b.is_object()) flatten(b, "", 0, rb);
        std::map<std::string, std::pair<std::string, std::string>> merged;
        for (const auto& [k, v] : ra) merged[k].first = v;
        for (const auto& [k, v] : rb) merged[k].second = v;
        o << "<h2>" << title << " that differ</h2><table><tr><th>key</th><th>A</th><th>B</th></tr>";
        std::size_t shown = 0;
        for (const auto& [k, v] : merged)
            if (v.first != v.second && k.find("wall_time") == std::string::npos) {
                o << "<tr><th>" << escape(k) << "</th><td class=\"differs\">" << escape(v.first) << "</td><td class=\"differs\">"
                  << escape(v.second) << "</td></tr>";
                ++shown;
            }
        if (shown == 0) o << "<tr><td colspan=\"3\">none</td></tr>";
        o << "</table>";
    };
    differences("Parameters", run.summary.value("parameters", nlohmann::json::object()),
                other.summary.value("parameters", nlohmann::json::object()));
    differences("Results", run.summary.value("results", nlohmann::json::object()),
                other.summary.value("results", nlohmann::json::object()));
    o << "</body></html>\n";
    return o.str();
}

std::string write_comparison(const std::string& folder, const std::string& other) {
    const std::string html = comparison_html(read_run(folder), read_run(other));
    const std::string path = (fs::path(folder) / "report_vs.html").string();
    write_file_atomically(path, [&](std::ostream& out) { out << html; });
    return path;
}

std::string write_report(const std::string& folder) {
    const RunRecord run = read_run(folder);
    const std::string html = report_html(run);
    const std::string path = (fs::path(folder) / "report.html").string();
    write_file_atomically(path, [&](std::ostream& out) { out << html; });
    return path;
}

int report_command(const std::string& folder, const std::string& other) {
    try {
        std::cout << (other.empty() ? write_report(folder) : write_comparison(folder, other)) << '\n';
        return 0;
    } catch (const InputError& e) {
        std::cerr << "cascade: error: " << e.what() << '\n';
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "cascade: report failed: " << e.what() << '\n';
        return 3;
    }
}

}  // namespace cascade
