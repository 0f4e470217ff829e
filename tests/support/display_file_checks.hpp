// Test helpers for the display file: "this call fails with this code and message and changes
// nothing", and a flat, comparable picture of a display file's contents.
#pragma once

#include <df/display_file.hpp>
#include <df/print.hpp>

#include <catch2/catch.hpp>

#include <string>
#include <vector>

namespace df_test {

// Each instruction as "opcode operands", in store order.
inline std::vector<std::string> flat_instructions(const df::DisplayFile& file) {
    std::vector<std::string> out;
    for (const df::Segment& row : file.segments()) {
        const df::SegmentView view = file.view(row);
        for (const df::Instruction& instruction : view.instructions) {
            out.push_back(std::string(df::opcode_name(instruction)) + " " +
                          df::format_operands(view, instruction));
        }
    }
    return out;
}

// Runs call, which must throw df::Error with code and message, and checks that the display
// file (table, instructions, open segment, current attributes) is exactly as before.
template <class Call>
void require_fails_unchanged(df::DisplayFile& file, Call&& call, df::ErrorCode code,
                             const std::string& message) {
    const df::DisplayFile before = file;
    const std::string table_before = df::format_segment_table(file);
    const df::AttributeState attributes_before = file.current_attributes();
    try {
        call(file);
        FAIL("expected df::Error " << df::error_code_name(code) << ": " << message);
    } catch (const df::Error& error) {
        CHECK(df::error_code_name(error.code()) == df::error_code_name(code));
        CHECK(std::string(error.what()) == message);
    }
    CHECK(file == before);
    CHECK(df::format_segment_table(file) == table_before);
    CHECK(file.current_attributes() == attributes_before);
}

} // namespace df_test
