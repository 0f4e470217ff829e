// The one exception type of the library and the contract's error codes and messages.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace df {

enum class ErrorCode {
    SegmentStillOpen,  // create while a named segment is open
    InvalidName,       // a name outside 1 … 2^31-1
    NameExists,        // create or rename onto an existing name
    NoSegmentOpen,     // close with nothing open
    DeleteOpenSegment, // delete of the open segment
    NoSuchSegment,     // delete, rename or set_* of an unknown name
    InvalidNames,      // rename with an invalid name
    SegmentsStillOpen, // rename of an open segment
    InvalidPriority,   // priority outside [0, 1]
    InvalidCoordinate, // a coordinate or size that is not finite
    InvalidArgument,   // any other out-of-range operand (line width 0, polygon of 2 points …)
    LimitExceeded,     // a resource limit (instructions, vertices, text length) would be passed
};

// The name of the code, as written in the contract ("SegmentStillOpen").
std::string_view error_code_name(ErrorCode code);

// The nearest GKS (ISO 7942) error number, or 0 where GKS has none.
int gks_error_number(ErrorCode code);

// Misuse of the API throws this; the display file is then exactly as it was before the call.
class Error : public std::runtime_error {
public:
    Error(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
    ErrorCode code() const noexcept { return code_; }

private:
    ErrorCode code_;
};

} // namespace df
