// Readable views for people: the segment table printed like the seed's figure, and a listing
// (disassembly) of a segment's instructions.
#pragma once

#include <df/display_file.hpp>

#include <string>

namespace df {

// "Segment name  Segment start  Segment size  Visibility  Scale x  Scale y …", one row each.
std::string format_segment_table(const DisplayFile& display_file);

// One line per instruction: index in the store, opcode name, operands.
std::string format_listing(const DisplayFile& display_file, SegmentName name);

// One instruction's operands as the script writes them (shared by the listing and saving).
std::string format_operands(const SegmentView& view, const Instruction& instruction);

} // namespace df
