// `cascade compare lammps DIR [--run RUN]`: the stocks both codes report, side by
// side. DIR is a folder written by `cascade export lammps` in which LAMMPS has run (its
// log.lammps); RUN is Cascade's output folder of the same case (default DIR/cascade, run here
// with the exported arguments when it does not exist yet). Matches the rows by step (the deck's
// thermo interval is Cascade's output interval) and writes DIR/compare.csv: time [s], step, and
// for each shared stock (kinetic_translational, kinetic_rotational, potential_gravity when there
// is gravity) Cascade's value, LAMMPS's and their difference [J]. Prints, per stock, the values at
// the last common row, the largest difference over the run and that difference relative to the
// stock's largest magnitude; then draws DIR/compare.png with paper-figures/compare_lammps.py when
// /usr/bin/python3 has matplotlib.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cases/case.hpp"
#include "cases/command_line.hpp"
#include "core/ledger/ledger_channels.hpp"

namespace cascade {
namespace {

namespace fs = std::filesystem;

struct Series {
    std::vector<long long> step;
    std::vector<double> time;
    std::map<std::string, std::vector<double>> stock;  // Cascade's channel names [J]
};

// The thermo table of the deck in.cascade writes: "Step Time c_ket c_ker [f_grav] Atoms CPU".
Series read_lammps_log(const fs::path& path) {
    std::ifstream in(path);
    if (!in) throw InputError(path.string() + ": cannot read it: run LAMMPS in that folder first (lmp -in in.cascade)");
    Series s;
    std::vector<std::string> columns;
    std::string line;
    bool table = false;
    while (std::getline(in, line)) {
        std::istringstream fields(line);
        std::vector<std::string> f;
        for (std::string w; fields >> w;) f.push_back(w);
        if (f.size() >= 4 && f[0] == "Step" && f[1] == "Time" && f[2] == "c_ket") {
            columns = f;
            table = true;
            continue;
        }
        if (!table) continue;
        if (!f.empty() && (f[0] == "Loop" || f[0] == "WARNING:")) {
            if (f[0] == "Loop") break;
            continue;
        }
        if (f.size() != columns.size()) continue;
        try {
            s.step.push_back(std::stoll(f[0]));
            s.time.push_back(std::stod(f[1]));
            for (std::size_t k = 2; k < f.size(); ++k) {
                if (columns[k] == "c_ket") s.stock[channel_name("kinetic_translational")].push_back(std::stod(f[k]));
                if (columns[k] == "c_ker") s.stock[channel_name("kinetic_rotational")].push_back(std::stod(f[k]));
                if (columns[k] == "f_grav") s.stock[channel_name("potential_gravity")].push_back(std::stod(f[k]));
            }
        } catch (const std::exception&) {
            throw InputError(path.string() + ": cannot read the thermo row '" + line + "'");
        }
    }
    if (s.step.empty())
        throw InputError(path.string() + ": no thermo table 'Step Time c_ket c_ker ...': is it the log of in.cascade?");
    return s;
}

Series read_energy_csv(const fs::path& path) {
    std::ifstream in(path);
    if (!in) throw InputError(path.string() + ": cannot read it");
    std::string line;
    std::getline(in, line);
    std::vector<std::string> header;
    for (std::stringstream h(line); std::getline(h, line, ',');) header.push_back(line);
    Series s;
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        for (std::stringstream r(line); std::getline(r, line, ',');) f.push_back(line);
        if (f.size() != header.size()) continue;
        for (std::size_t k = 0; k < f.size(); ++k) {
            if (header[k] == "time") s.time.push_back(std::stod(f[k]));
            else if (header[k] == "step") s.step.push_back(std::stoll(f[k]));
            else if (header[k] == channel_name("kinetic_translational") ||
                     header[k] == channel_name("kinetic_rotational") || header[k] == channel_name("potential_gravity"))
                s.stock[header[k]].push_back(std::stod(f[k]));
        }
    }
    return s;
}

}  // namespace

// Long (about 80 lines) because it is one straight sequence a reader follows top to bottom: read
// LAMMPS's log, run or read Cascade's run, match the rows by step, print and plot.
int compare_lammps(const std::string& folder, const std::string& run_folder, const std::string& program) {
    try {
        const fs::path dir(folder);
        std::ifstream exported(dir / "export.json");
        if (!exported) throw InputError(folder + "/export.json: not a folder written by 'cascade export lammps'");
        const nlohmann::json e = nlohmann::json::parse(exported);
        const Series lammps = read_lammps_log(dir / "log.lammps");
        fs::path run = run_folder.empty() ? dir / "cascade" : fs::path(run_folder);
        if (!fs::exists(run / "energy.csv")) {
            if (!run_folder.empty()) throw InputError(run_folder + ": no energy.csv: give Cascade's output folder of the case");
            std::vector<std::string> args = {program, "run", e.at("case").get<std::string>()};
            for (const auto& a : e.at("arguments")) args.push_back(a.get<std::string>());
            args.insert(args.end(), {"--out", run.string(), "--quiet"});
            std::printf("running Cascade: %s", program.c_str());
            for (std::size_t k = 1; k < args.size(); ++k) std::printf(" %s", args[k].c_str());
            std::printf("\n");
            std::vector<const char*> argv;
            for (const std::string& a : args) argv.push_back(a.c_str());
            const int status = run_command_line(static_cast<int>(argv.size()), argv.data());
            if (status != 0 && status != 3) return status;
        }
        const Series mine = read_energy_csv(run / "energy.csv");
        std::vector<std::string> stocks;
        for (const char* name : {channel_name("kinetic_translational"), channel_name("kinetic_rotational"),
                                  channel_name("potential_gravity")})
            if (lammps.stock.count(name) && mine.stock.count(name)) stocks.emplace_back(name);
        // rows of both, matched by step
        std::map<long long, std::size_t> at;
        for (std::size_t k = 0; k < lammps.step.size(); ++k) at[lammps.step[k]] = k;
        std::ofstream csv(dir / "compare.csv");
        csv.precision(17);
        csv << "time,step";
        for (const auto& name : stocks) csv << ',' << name << "_cascade," << name << "_lammps," << name << "_difference";
        csv << '\n';
        std::map<std::string, double> largest_difference, largest_magnitude, last_mine, last_lammps;
        std::size_t rows = 0;
        double last_time = 0;
        for (std::size_t k = 0; k < mine.step.size(); ++k) {
            const auto found = at.find(mine.step[k]);
            if (found == at.end()) continue;
            ++rows;
            last_time = mine.time[k];
            csv << mine.time[k] << ',' << mine.step[k];
            for (const auto& name : stocks) {
                const double a = mine.stock.at(name)[k], b = lammps.stock.at(name)[found->second];
                csv << ',' << a << ',' << b << ',' << b - a;
                largest_difference[name] = std::max(largest_difference[name], std::fabs(b - a));
                largest_magnitude[name] = std::max({largest_magnitude[name], std::fabs(a), std::fabs(b)});
                last_mine[name] = a;
                last_lammps[name] = b;
            }
            csv << '\n';
        }
        csv.close();  // complete before the figure script reads it
        if (rows == 0) throw InputError("no step is in both " + (run / "energy.csv").string() + " and the LAMMPS log");
        std::printf("%zu common rows, to t = %.6g s (Cascade %zu rows, LAMMPS %zu)\n", rows, last_time, mine.step.size(),
                    lammps.step.size());
        std::printf("%-22s %18s %18s %14s %14s %12s\n", "stock [J]", "Cascade (last)", "LAMMPS (last)", "difference",
                    "largest diff.", "relative");
        for (const auto& name : stocks) {
            const double rel = largest_magnitude[name] > 0 ? largest_difference[name] / largest_magnitude[name] : 0;
            std::printf("%-22s %18.10e %18.10e %14.4e %14.4e %12.3e\n", name.c_str(), last_mine[name], last_lammps[name],
                        last_lammps[name] - last_mine[name], largest_difference[name], rel);
        }
        std::printf("relative: the largest difference over the run / the stock's largest magnitude. Only these stocks are "
                    "in both codes: LAMMPS books no contact energy, work or dissipation.\nwrote %s\n",
                    (dir / "compare.csv").string().c_str());
        // the figure, when the Debian Python with matplotlib is there
        const fs::path script = fs::path(CASCADE_SOURCE_DIR) / "paper-figures" / "compare_lammps.py";
        if (fs::exists(script) && fs::exists("/usr/bin/python3")) {
            const std::string command = "/usr/bin/python3 '" + script.string() + "' '" + dir.string() + "'";
            if (std::system(command.c_str()) != 0)
                std::printf("(no figure: %s failed; apt-get install python3-matplotlib)\n", command.c_str());
        }
        return 0;
    } catch (const InputError& e) {
        std::cerr << "cascade: error: " << e.what() << '\n';
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "cascade: error: " << folder << ": " << e.what() << '\n';
        return 2;
    }
}

}  // namespace cascade
