// cascade: the command line of ../shared/INTERFACE.md.
//   cascade --version | cascade cases | cascade run <case> [options]
#include <cstdio>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "cascade_version.hpp"
#include "cases/case.hpp"

int main(int argc, char** argv) {
    using namespace cascade;
    spdlog::set_pattern("[cascade %H:%M:%S] %v");
    CLI::App app{"Cascade: DEM with an exact energy audit (Hou, Kuang & Yu 2017)", "cascade"};
    app.set_version_flag("--version", std::string("cascade ") + version_string);
    app.require_subcommand(1);
    CLI::App* list = app.add_subcommand("cases", "list the cases, one per line");
    CLI::App* run = app.add_subcommand("run", "run one case; --help after the case lists its options");
    run->require_subcommand(1);

    auto cases = make_cases();
    std::vector<CommonOptions> options(cases.size());
    std::vector<CLI::App*> commands;
    for (std::size_t k = 0; k < cases.size(); ++k) {
        CLI::App* sub = run->add_subcommand(cases[k]->name(), cases[k]->description());
        cases[k]->set_defaults(options[k]);
        add_common_options(*sub, options[k]);
        cases[k]->add_options(*sub);
        sub->set_config("--config", "", "TOML file with any of the options, keys spelled as the long option names");
        sub->allow_config_extras(CLI::config_extras_mode::error);
        commands.push_back(sub);
    }

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::string what = e.what();
        for (char& ch : what)
            if (ch == '\n') ch = ' ';
        std::cerr << "cascade: error: " << what << " (see 'cascade run <case> --help')\n";
        return 2;
    }

    if (list->parsed()) {
        for (const auto& c : cases) std::printf("%-10s  %s\n", c->name().c_str(), c->description().c_str());
        return 0;
    }
    for (std::size_t k = 0; k < cases.size(); ++k)
        if (commands[k]->parsed()) {
            try {
                return run_case(*cases[k], options[k], *commands[k]);
            } catch (const InputError& e) {
                std::cerr << "cascade: error: " << e.what() << '\n';
                return 2;
            } catch (const std::exception& e) {
                std::cerr << "cascade: run failed: " << e.what() << '\n';
                return 3;
            }
        }
    return 2;
}
