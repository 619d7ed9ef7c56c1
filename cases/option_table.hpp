// What a table of options (a struct with for_each_option: CommonOptions, cases/case_options.hpp)
// gives: its command-line binding, its entries of summary.json's `parameters`, the command-line
// words that reproduce it, and the check of its word options against their choices.
#pragma once

#include <charconv>
#include <cstdio>
#include <string>
#include <type_traits>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cases/case_options.hpp"

namespace cascade {

// Bad input: reported as one line "cascade: error: ..." with exit status 2.
struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Bind every option of the table to its field: a bool is a flag, a word option with choices is
// checked against them; every other option shows its default in --help.
template <class Options> void bind_options(CLI::App& app, Options& options) {
    Options::for_each_option(options, [&app](const OptionSpec& spec, auto& field) {
        const std::string flag = std::string("--") + spec.name;
        if constexpr (std::is_same_v<std::decay_t<decltype(field)>, bool>) {
            app.add_flag(flag, field, spec.help);
        } else {
            CLI::Option* option = app.add_option(flag, field, spec.help)->capture_default_str();
            if (!spec.choices.empty()) option->check(CLI::IsMember(spec.choices));
        }
    });
}

// summary.json's `parameters`: every option by its long name, numbers as JSON numbers (doubles),
// flags as true or false, words as strings.
template <class Options> void add_parameters(nlohmann::json& parameters, const Options& options) {
    Options::for_each_option(options, [&parameters](const OptionSpec& spec, const auto& field) {
        using Field = std::decay_t<decltype(field)>;
        if constexpr (std::is_same_v<Field, bool> || std::is_same_v<Field, std::string>)
            parameters[spec.name] = field;
        else
            parameters[spec.name] = static_cast<double>(field);
    });
}

// A value as the command line's word: numbers in the shortest decimal form that reads back
// (through CLI11, which reads by strtold) to the same double, else in hexadecimal, exactly.
template <class Field> std::string option_word(const Field& value) {
    if constexpr (std::is_same_v<Field, std::string>) {
        return value;
    } else if constexpr (std::is_floating_point_v<Field>) {
        char text[64];
        const auto end = std::to_chars(text, text + sizeof text, value).ptr;
        std::string word(text, end);
        if (static_cast<Field>(std::strtold(word.c_str(), nullptr)) == value) return word;
        std::snprintf(text, sizeof text, "%a", value);
        return text;
    } else {
        return std::to_string(value);
    }
}

// The command-line words that give `options` where the defaults are `defaults`: "--name value"
// (or "--name" for a flag that is set) for every option whose value differs from its default.
// `skipped` names options left out (those a checkpoint does not keep).
template <class Options>
void append_option_words(std::vector<std::string>& words, const Options& options, const Options& defaults,
                         const std::vector<std::string>& skipped = {}) {
    std::vector<const void*> default_fields;
    Options::for_each_option(defaults, [&](const OptionSpec&, const auto& field) { default_fields.push_back(&field); });
    std::size_t k = 0;
    Options::for_each_option(options, [&](const OptionSpec& spec, const auto& field) {
        using Field = std::decay_t<decltype(field)>;
        const Field& default_value = *static_cast<const Field*>(default_fields[k++]);
        for (const std::string& name : skipped)
            if (name == spec.name) return;
        if (field == default_value) return;
        words.push_back(std::string("--") + spec.name);
        if constexpr (!std::is_same_v<Field, bool>) words.push_back(option_word(field));
    });
}

// A word option outside its choices is bad input (the command line's binding checks the same).
template <class Options> void check_choices(const Options& options) {
    Options::for_each_option(options, [](const OptionSpec& spec, const auto& field) {
        if constexpr (std::is_same_v<std::decay_t<decltype(field)>, std::string>) {
            if (spec.choices.empty()) return;
            for (const std::string& choice : spec.choices)
                if (field == choice) return;
            std::string list;
            for (const std::string& choice : spec.choices) list += (list.empty() ? "" : " | ") + choice;
            throw InputError(std::string("--") + spec.name + " = " + field + ": give one of " + list);
        }
    });
}

}  // namespace cascade
