// Test helpers for scripts: load a script that must load, or collect the diagnostics of one that
// must not.
#pragma once

#include <df/script.hpp>

#include <catch2/catch.hpp>

#include <string>
#include <vector>

namespace df_test {

inline df::Scene load(const std::string& text) {
    try {
        return df::load_scene(text, "test.dfs");
    } catch (const df::ScriptError& error) {
        FAIL("script did not load:\n" << error.what() << "\n--- script:\n" << text);
        throw;
    }
}

// The script with the header in front.
inline df::Scene load_body(const std::string& body) {
    return load("dfs 1\n" + body);
}

// The diagnostics' text, one string each ("test.dfs:2:5: error: ...").
inline std::vector<std::string> errors_of(const std::string& text) {
    std::vector<std::string> out;
    try {
        (void)df::load_scene(text, "test.dfs");
    } catch (const df::ScriptError& error) {
        for (const df::Diagnostic& d : error.diagnostics()) {
            out.push_back(d.text());
        }
    }
    return out;
}

inline std::vector<std::string> body_errors(const std::string& body) {
    return errors_of("dfs 1\n" + body);
}

} // namespace df_test
